-- test_continuation.lua — finished runs continued from their final states
-- (bagnold.continuation): a continuation is the original's final state
-- sheared on, bit for bit as a script continuing it by hand; it joins the
-- original's point; round 2 continues round 1; a rerun reuses what is
-- finished and refuses a different strain; bad requests name the problem.
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path
local check = require "check"
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"
local E = check.check_error

local dir = check.tmpdir() .. "/runs"
protocol.sweep{N = 64, phi = 0.8, Q = 1, rates = {1e-3}, runs = 2, strain = 0.5, seed = 3,
               out = dir, compact = true}
local originals = {}
for _, r in ipairs(bagnold.open(dir):runs()) do originals[#originals + 1] = r end
check.eq(#originals, 2, "the sweep's runs")

-- what a continuation must equal: the final state measured by hand
local by_hand = {}
do
  local store = bagnold.open(dir)
  for i, r in ipairs(originals) do
    local sys <close> = store:state(r.name)
    by_hand[i] = sys:measure{strain = 0.3, discard = "auto"}
  end
  store:close()
end

local wanted = {}
for i, r in ipairs(originals) do wanted[i] = {name = r.name, strain = 0.3} end
local out = protocol.continue_runs{out = dir, runs = wanted, measure = {discard = "auto"}}
check.eq(#out, 2, "one continuation a run")
for i = 1, 2 do
  check.eq(out[i].Bp, by_hand[i].Bp, "continuation " .. i .. ": B_p as by hand, to the bit")
  check.eq(out[i].Z, by_hand[i].Z, "continuation " .. i .. ": Z as by hand, to the bit")
end

-- the records: named, linked, and in the original's point
local seen = {}
for _, r in ipairs(bagnold.open(dir):runs()) do seen[r.name] = r end
for _, r in ipairs(originals) do
  local c = seen[r.name .. "_more1"]
  check.ok(c ~= nil, "the continuation of " .. r.name .. " is written")
  check.eq(rawget(c, "continues"), r.name, "it names the run it continues")
  check.eq(c.run, r.run, "it keeps the run's number")
  check.ok(rawget(r, "continues") == nil, "an original continues nothing")
end
local pts = protocol.points(bagnold.open(dir):runs())
check.eq(#pts, 1, "continuations join their originals' point")
check.eq(pts[1].runs + pts[1].left_out, 4, "the point has the originals and the continuations")

-- round 2 continues round 1's continuation, from its final state
do
  local store = bagnold.open(dir)
  local sys <close> = store:state(originals[1].name .. "_more1")
  local m = sys:measure{strain = 0.2, discard = "auto"}
  store:close()
  local two = protocol.continue_runs{out = dir, runs = {{name = originals[1].name, strain = 0.2}},
                                     round = 2, measure = {discard = "auto"}}
  check.eq(two[1].Bp, m.Bp, "round 2 goes on from round 1's final state")
  local r2
  for _, r in ipairs(bagnold.open(dir):runs()) do
    if r.name == originals[1].name .. "_more2" then r2 = r end
  end
  check.eq(r2 and rawget(r2, "continues"), originals[1].name .. "_more1",
           "round 2 names round 1's run")
end

-- a rerun reuses what is finished, read back (its originals' states gone,
-- it could not be recomputed); a different strain is refused
for _, r in ipairs(originals) do
  check.ok(os.remove(dir .. "/states/" .. r.name .. ".h5"), "the original's state removed")
end
local again = protocol.continue_runs{out = dir, runs = wanted, measure = {discard = "auto"}}
check.eq(again[1].Bp, out[1].Bp, "a finished continuation is read back")
E("has strain 0.3, not the 0.4 asked", protocol.continue_runs,
  {out = dir, runs = {{name = originals[1].name, strain = 0.4}}, measure = {discard = "auto"}})
E('has discard "auto", not the 0.5 asked', protocol.continue_runs,
  {out = dir, runs = {{name = originals[1].name, strain = 0.3}}})
E("is not a finished run of", protocol.continue_runs,
  {out = dir, runs = {{name = "N64_nothing", strain = 0.3}}})
E("strain must be a number above 0", protocol.continue_runs,
  {out = dir, runs = {{name = originals[1].name, strain = -1}}})
E("round 3 continues", protocol.continue_runs,
  {out = dir, runs = {{name = originals[2].name, strain = 0.3}}, round = 3})
E("unknown option 'rounds'", protocol.continue_runs, {out = dir, runs = {}, rounds = 2})
E("measure.target and measure.max_strain go together", protocol.continue_runs,
  {out = dir, runs = {}, measure = {target = {Bp = 0.1}}})

check.done()
