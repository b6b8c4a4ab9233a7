-- test_context.lua — the run context's Lua view (bagnold.resuming,
-- estimating, verbose), and the fields of a measurement that the layer
-- adding them declares: nil where a measurement lacks one, an error for
-- any other name (a typo).
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path
local check = require "check"
local bagnold = require "bagnold"

-- under bagnold run --quiet: not resuming, not estimating, not verbose
check.eq(bagnold.resuming, false, "resuming by default")
check.eq(bagnold.estimating, false, "estimating by default")
check.eq(bagnold.verbose, false, "verbose is false under --quiet")
bagnold.resuming = true
check.eq(bagnold.resuming, true, "resuming set by assignment")
check.eq(rawget(bagnold, "resuming"), nil, "resuming is the context's, not a field of the table")
bagnold.resuming = false
check.eq(bagnold.resuming, false, "and unset")
check.check_error("read-only", function() bagnold.verbose = true end)  -- "verbose cannot be set"
bagnold.my_own = 3  -- any other name is the module table's own
check.eq(rawget(bagnold, "my_own"), 3, "other fields are plain")
bagnold.my_own = nil

local sys = bagnold.system{N = 64, phi = 0.80, Q = 1, rate = 1e-3, seed = 1}
local m = sys:measure{strain = 0.02}
-- a field a C layer declares: the drive of sys:oscillate, targets' flag
check.eq(m.kind, nil, "kind (sys:oscillate's) is nil on a measurement without it")
check.eq(m.target_met, nil, "target_met is nil without targets")
check.eq(m.plan_target_Bp, nil, "a declared prefix (the store's plan_target_*)")
check.eq(m.pressure, nil, "pressure is nil at constant volume")
-- a typo is an error that names it
check.check_error("no field 'Bpp'", function() return m.Bpp end)  -- "a typo"
-- a Lua module's fields: unknown until the module that writes them loads
check.check_error("no field 'chain'", function() return m.chain end)  -- before bagnold.chain
check.check_error("no field 'tag'", function() return m.tag end)
check.check_error("no field 'continues'", function() return m.continues end)
require "bagnold.points"  -- what it reads of a measurement: tag, agree, limit
check.eq(m.tag, nil, "tag once bagnold.points declares it")
check.eq(m.limit, nil, "and limit")
local points = require("bagnold.points").of{m}  -- reads tag and agree of a measurement
check.eq(#points, 1, "a fresh measurement is a point")
check.check_error("no field 'chain'", function() return m.chain end)  -- points does not write it
require "bagnold.chain"
check.eq(m.chain, nil, "chain once bagnold.chain declares it")
check.eq(m.rung, nil, "and rung")
require "bagnold.continuation"
check.eq(m.continues, nil, "continues once bagnold.continuation declares it")
-- a script's own
check.check_error("no field 'my_rung'", function() return m.my_rung end)  -- "undeclared"
bagnold.record_fields{"my_rung"}
check.eq(m.my_rung, nil, "declared by the script")
check.check_error("no name", function() bagnold.record_fields{3} end)  -- "a declaration must be names"
check.done()
