# manpage.cmake — the man page from one source: the command's own help.
# `bagnold --help`, `bagnold plot --help` and `bagnold table --help` (the
# usage, every option, every subcommand, every figure name) fill the
# @HELP@, @PLOT_HELP@ and @TABLE_HELP@ places of doc/bagnold.1.in, whose
# prose holds only what no help text says (units, files, exit status).
# Invoked as: cmake -DBAGNOLD=... -DTEMPLATE=... -DOUT=... -DVERSION=... -P manpage.cmake
function(help_of var)
  execute_process(COMMAND ${BAGNOLD} ${ARGN} OUTPUT_VARIABLE text RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "manpage: '${BAGNOLD} ${ARGN}' failed (${rc})")
  endif()
  string(REPLACE "${BAGNOLD}" "bagnold" text "${text}")
  string(REPLACE "\\" "\\e" text "${text}")          # roff's backslash
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")  # no line starts a request
  set(${var} ".nf\n${text}.fi" PARENT_SCOPE)
endfunction()
help_of(HELP --help)
help_of(PLOT_HELP plot --help)
help_of(TABLE_HELP table --help)
set(PROJECT_VERSION ${VERSION})
configure_file(${TEMPLATE} ${OUT} @ONLY)
