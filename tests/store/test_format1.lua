-- test_format1.lua — the store's promise: files of format 1 (bagnold 0.1.0,
-- written by make_format1.lua into format1/, and data/paper) still read,
-- to the last digit, beside those written now.
package.path = arg[0]:gsub("[^/]*$", "") .. "../lua/?.lua;" .. package.path
local check = require "check"
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"
local here = arg[0]:gsub("[^/]*$", "")
local fixture = here .. "format1"

-- every average and error, as the version that wrote them read them back
local expected = {}
for line in io.lines(fixture .. "/expected.txt") do
  local name, q, mean, err = line:match("^(%S+) (%S+) (%S+) ?(%S*)$")
  expected[name] = expected[name] or {}
  expected[name][q] = {tonumber(mean), tonumber(err)}
end
local function same(a, b) return a == b or (a ~= a and b ~= b) end

local store = bagnold.open(fixture, "r")
local runs = store:runs()
check.eq(#runs, 2, "the fixture's runs")
for _, r in ipairs(runs) do
  local want = expected[r.name]
  check.ok(want, "an expected run: " .. r.name)
  for _, q in ipairs(bagnold.quantities) do
    if q == "phi" then  -- a quantity since, but at constant volume the run's parameter
      check.eq(r.phi, 0.8, r.name .. ": phi, the parameter")
    elseif want[q] then
      check.ok(same(r[q], want[q][1]) and same(r.err[q], want[q][2]),
               string.format("%s %s = %.17g ± %.17g, written %.17g ± %.17g", r.name, q, r[q],
                             r.err[q], want[q][1], want[q][2]))
    else  -- measured only since (the clusters): not there, so NaN (a flag: nil)
      check.ok(r[q] ~= r[q] or (r[q] == nil and (q == "steady" or q == "target_met")),
               r.name .. ": " .. q .. " is newer than format 1, so NaN")
    end
  end
  check.eq(#r.series.strain, want.samples[1], r.name .. ": its series")
  check.eq(math.type(r.N), "integer", "N of format 1 (a double there) reads as an integer")
  check.eq(r.N, 32, "N")
end

-- their states continue, and a format-2 run joins them in one directory
local dir = os.tmpname()
os.remove(dir)
assert(os.execute(string.format("cp -r '%s' '%s'", fixture, dir)))
do
  local copy = bagnold.open(dir, "append")
  local sys <close> = copy:state("whole")
  check.eq(sys.N, 32, "the whole run's state")
  local later = sys:measure{strain = 0.1, store = copy, name = "later", info = {run = 2}}
  -- 0.1 strain is too short for its error: g unknown (NaN), and n_eff with it
  check.ok(type(later.g) == "number" and (later.g >= 1 or later.g ~= later.g)
           and (later.n_eff > 0 or later.n_eff ~= later.n_eff),
           "a run written now has its window's g and n_eff")
  local compact <close> = copy:state("N32_phi0.8_Q2_rate0.01_run1")
  check.eq(compact.Q, 2, "the compact run's state, in states/")
  local names = {}
  for _, r in ipairs(copy:runs()) do names[#names + 1] = r.name end
  check.eq(table.concat(names, " "), "N32_phi0.8_Q2_rate0.01_run1 later whole",
           "format 1 and 2 runs listed together")
end
-- resuming the fixture's sweep finds its run finished: nothing is recomputed
do
  local runs_before = #bagnold.open(dir):runs()
  check.ok(bagnold.resuming, "run under --resume")
  local result = protocol.sweep{N = 32, phi = 0.8, Q = 2, rates = {1e-2}, runs = 1,
                                strain = 0.2, out = dir, compact = true, seed = 3}
  local want = expected["N32_phi0.8_Q2_rate0.01_run1"]
  check.eq(result.points[1].Bp, want.Bp[1], "the finished run of format 1, read back")
  check.eq(#bagnold.open(dir):runs(), runs_before, "no run added")
end
os.execute("rm -rf '" .. dir .. "'")

-- the committed campaign, all of format 1: every run reads
local paper = here .. "../../data/paper"
local f = io.open(paper .. "/runs.csv")
if f then
  f:close()
  local all = bagnold.open(paper, "r"):runs()
  -- the first campaign's runs record no dt_rule: they are older than it
  -- and than the window's numbers (issue 25), which read as NaN there;
  -- the runs of paper.lua's part rates (dt_rule "accurate") have them
  local old, new = {}, {}
  for _, r in ipairs(all) do
    local list = (r.dt_rule or "") == "" and old or new
    list[#list + 1] = r
  end
  check.ok(#old >= 585, "data/paper: " .. #old .. " runs of the first campaign read")
  local window = {"discarded", "g", "n_eff", "steady", "target_met", "measured"}
  local nan, numbers = 0, 0
  -- unknown: NaN, or nil for a flag (steady, target_met: Lua booleans)
  for _, r in ipairs(old) do
    for _, q in ipairs(window) do nan = nan + ((r[q] == nil or r[q] ~= r[q]) and 1 or 0) end
  end
  for _, r in ipairs(new) do
    for _, q in ipairs{"discarded", "g", "n_eff"} do
      numbers = numbers + (r[q] == r[q] and 1 or 0)
    end
    numbers = numbers + (type(r.steady) == "boolean" and 1 or 0)
  end
  check.eq(nan, #old * #window, "data/paper: the window's numbers read as unknown in old runs")
  check.eq(numbers, #new * 4, "data/paper: and as numbers and a boolean in new ones")
end
check.done()
