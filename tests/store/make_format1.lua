-- make_format1.lua — wrote the fixture format1/: a results directory in
-- the store's format 1 (bagnold 0.1.0, commit 7507840), kept so that every
-- later bagnold is tested to read what earlier versions wrote
-- (test_format1.lua). Run with that version's binary, never again:
--   bagnold run tests/store/make_format1.lua
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"
local dir = "tests/store/format1"
-- a whole run (series and state) and a compact one (state beside it)
local sys = bagnold.system{N = 32, phi = 0.8, Q = 2, rate = 1e-2, seed = 7}
local store = bagnold.open(dir, "new")
local m = sys:measure{strain = 0.2, every = 0.01, store = store, name = "whole",
                      info = {run = 1, label = "format 1"}}
protocol.sweep{N = 32, phi = 0.8, Q = 2, rates = {1e-2}, runs = 1, strain = 0.2,
               out = dir, overwrite = true, compact = true, seed = 3}
-- what it read back when it was written, every digit
local out = assert(io.open(dir .. "/expected.txt", "w"))
for _, r in ipairs(bagnold.open(dir):runs()) do
  for _, q in ipairs(bagnold.quantities) do
    out:write(string.format("%s %s %.17g %.17g\n", r.name, q, r[q], r.err[q]))
  end
  out:write(string.format("%s samples %d\n", r.name, #r.series.strain))
end
out:close()
