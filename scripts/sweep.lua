-- sweep.lua — a Q sweep with a strain-rate ladder, as in the paper:
-- for each Q, independent runs start from random positions at the
-- largest rate and step down the ladder, each rate seeded from the steady
-- state of the one above; the first half of each rate's run is discarded.
-- Each run is written to the results directory `out` as it ends and
-- checkpointed while it runs; if the sweep is stopped (Ctrl-C, a crash, a
-- cluster's time limit), the same command with --resume carries on.
--
--   bagnold run scripts/sweep.lua phi=0.78 N=1024 runs=5 strain=10 \
--       Q=0.1,1,10,100 rates=1e-3,1e-4,1e-5 out=sweep-results
--   bagnold run --resume scripts/sweep.lua ... (the same arguments)
--   ... overwrite=true recomputes this sweep's runs over those of the same names
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"

local a = bagnold.args{N = 1024, phi = 0.78, runs = 5, strain = 10, seed = 1,
                       Q = "0.1,0.5,1,2,5,10,20,50,100,500", rates = "1e-3,1e-4,1e-5",
                       out = "sweep-results", overwrite = false}

local function numbers(text)
  local list = {}
  for item in text:gmatch("[^,]+") do
    list[#list + 1] = assert(tonumber(item), "not a number: " .. item)
  end
  return list
end

local result = protocol.sweep{N = a.N, phi = a.phi, Q = numbers(a.Q), rates = numbers(a.rates),
                              runs = a.runs, strain = a.strain, seed = a.seed, out = a.out,
                              overwrite = a.overwrite or nil}
local shards = bagnold.parallel.shards
if shards > 1 then  -- a shard's points combine only the runs it made
  io.write(string.format("# shard %d of %d: these points combine this shard's runs only; "
                         .. "the whole sweep: bagnold run --resume %s out=%s\n",
                         bagnold.parallel.shard, shards, arg[0], a.out))
end

local cols = {"Bp", "Bs", "mu", "Bp_el", "Bs_el", "Bp_kin", "Bs_kin", "Bp_dis", "Bs_dis", "Z",
              "tau_dur", "nu_coll", "I"}
local head = {"phi", "Q", "rate"}
for _, c in ipairs(cols) do head[#head + 1] = c; head[#head + 1] = "err_" .. c end
io.write(table.concat(head, "\t"), "\n")
for _, p in ipairs(result.points) do
  local row = {p.phi, p.Q, p.rate}
  for _, c in ipairs(cols) do row[#row + 1] = p[c]; row[#row + 1] = p.err[c] end
  for i, v in ipairs(row) do row[i] = string.format("%.6g", v) end
  io.write(table.concat(row, "\t"), "\n")
end
