-- The account's claims as data (scripts/account/claims/*.lua): every entry
-- has its claim, the paper's words and where they are, and names a rule
-- that scripts/account/rules/*.lua defines once; no rule goes unused.
local root = arg[0]:gsub("[^/]*$", "") .. "../../scripts/account/"
local TOPICS = dofile(root .. "topics.lua")
local failures = 0
local function check(ok, fmt, ...)
  if not ok then
    failures = failures + 1
    io.stderr:write("FAIL: ", string.format(fmt, ...), "\n")
  end
end

local defined = {}
for _, topic in ipairs(TOPICS) do
  local f = assert(io.open(root .. "rules/" .. topic .. ".lua"))
  for name in f:read("a"):gmatch("\n%s*function R%.([%w_]+)%(") do
    check(not defined[name], "rule %s defined in rules/%s.lua and rules/%s.lua", name, topic,
          tostring(defined[name]))
    defined[name] = topic
  end
  f:close()
end

local used, n = {}, 0
for _, topic in ipairs(TOPICS) do
  local entries = dofile(root .. "claims/" .. topic .. ".lua")
  check(type(entries) == "table" and #entries > 0, "claims/%s.lua holds no entries", topic)
  for k, e in ipairs(entries) do
    n = n + 1
    local at = string.format("claims/%s.lua entry %d", topic, k)
    check(type(e.id) == "string" and e.id ~= "", "%s: no id", at)
    check(type(e.claim) == "string" and e.claim ~= "", "%s: no claim", at)
    check(type(e.where) == "string" and e.where ~= "", "%s (%s): no where", at, tostring(e.claim))
    check(type(e.words) == "string", "%s (%s): no words", at, tostring(e.claim))
    check(e.words ~= "" or e.where:find("beyond the paper", 1, true),
          "%s (%s): no words, and not marked beyond the paper", at, tostring(e.claim))
    check(defined[e.rule] ~= nil, "%s (%s): rule '%s' is defined nowhere", at, tostring(e.claim),
          tostring(e.rule))
    used[e.rule or ""] = true
  end
end
for name, topic in pairs(defined) do
  check(used[name], "rule %s (rules/%s.lua) judges no claim", name, topic)
end
check(n >= 80, "only %d entries", n)
if failures > 0 then error(failures .. " failures", 0) end
print(string.format("%d entries, %d rules: ok", n, (function()
  local c = 0
  for _ in pairs(defined) do c = c + 1 end
  return c
end)()))
