-- test_parallel.lua — bagnold.parallel.map, run with -j 3 (and -j 1) by
-- ctest: results come back in order and exact, a failing task is named
-- without stopping the others, what cannot travel between processes says so.
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path
local check = require "check"
local bagnold = require "bagnold"
local parallel = bagnold.parallel
local E = check.check_error

local tasks = {}
for i = 1, 7 do tasks[i] = {i = i, x = i / 3} end
local r = parallel.map(tasks, function(t)
  return {i = t.i, x = t.x, sq = t.x * t.x, name = "task" .. t.i, flag = t.i % 2 == 0,
          nested = {list = {t.i, t.i + 1}}, int = math.tointeger(t.i)}
end)
check.eq(#r, 7, "every result")
for i = 1, 7 do
  check.eq(r[i].i, i, "in order")
  check.eq(r[i].sq, (i / 3) * (i / 3), "floats exactly")
  check.eq(r[i].name, "task" .. i, "strings")
  check.eq(r[i].flag, i % 2 == 0, "booleans")
  check.eq(r[i].nested.list[2], i + 1, "nested tables")
  check.eq(math.type(r[i].int), "integer", "integers stay integers")
end
-- a real system in each task
local s = parallel.map({1, 2}, function(seed)
  local sys <close> = bagnold.system{N = 64, phi = 0.8, rate = 1e-3, seed = seed}
  sys:run{strain = 0.05}
  return sys:pressure().total.xx
end)
local sys <close> = bagnold.system{N = 64, phi = 0.8, rate = 1e-3, seed = 2}
sys:run{strain = 0.05}
check.eq(s[2], sys:pressure().total.xx, "a task's numbers equal those computed here")

E("task 2: ", parallel.map, {1, 2, 3}, function(i)
  if i == 2 then error("no good") end
  return i
end)
E("1 of 3 tasks failed", parallel.map, {1, 2, 3}, function(i)
  if i == 2 then error("no good") end
  return i
end)
if parallel.jobs > 1 then
  E("cannot send a function", parallel.map, {1, 2}, function() return print end)
end
check.eq(#parallel.map({}, function() end), 0, "no tasks")
E("bagnold.parallel is read-only", function() parallel.jobs = 3 end)
E("has no field 'job'", function() return parallel.job end)
check.ok(parallel.jobs >= 1 and parallel.shards == 1 and parallel.shard == 1, "fields")
check.done()
