# exports.cmake — libbagnold's version script, made from the public headers
# (include/bagnold/*.h): every bg_ function or array they declare is
# exported, nothing else, so the list cannot fall behind the API.
#   include(exports.cmake); bagnold_write_exports(OUT HEADER...)
# (static inline functions are not in the library: they are left out)
function(bagnold_write_exports out)
  set(names "")
  foreach(h ${ARGN})
    file(READ ${h} text)
    string(REGEX MATCHALL "bg_[A-Za-z0-9_]+ *\\(" functions "${text}")
    string(REGEX MATCHALL "bg_[A-Za-z0-9_]+\\[" arrays "${text}")
    string(REPLACE "[" "" arrays "${arrays}")  # an open bracket would join the list
    foreach(f ${functions} ${arrays})
      string(REGEX REPLACE " *\\($" "" f "${f}")
      list(APPEND names ${f})
    endforeach()
  endforeach()
  foreach(h ${ARGN})
    file(READ ${h} text)
    string(REGEX MATCHALL "static inline [^(]*bg_[A-Za-z0-9_]+\\(" inline "${text}")
    foreach(f ${inline})
      string(REGEX MATCH "bg_[A-Za-z0-9_]+\\($" f "${f}")
      string(REGEX REPLACE "\\($" "" f "${f}")
      list(REMOVE_ITEM names ${f})
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES names)
  list(SORT names)
  string(REPLACE ";" ";\n          " body "${names}")
  file(WRITE ${out} "/* libbagnold.so exports its public C API and nothing else: generated\n"
                    " * from include/bagnold/*.h by cmake/exports.cmake. */\n"
                    "{\n  global: ${body};\n  local: *;\n};\n")
endfunction()
