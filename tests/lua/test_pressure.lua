-- test_pressure.lua — shear at constant pressure (core/engine/barostat.h):
--   the mean pressure is the one asked for, within its error;
--   at P = the constant-volume pressure of a state point, the barostat
--   returns that point's phi and mu, within errors;
--   it holds at low pressure and near jamming without blowing up;
--   a saved state continues bit for bit, between the barostat's updates
--   too; a sweep over pressures stores and resumes; misuse is refused.
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path
local check = require "check"
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"
local E = check.check_error

local base = check.tmpdir()

local function z(a, ea, b, eb) return (a - b) / math.sqrt(ea ^ 2 + eb ^ 2) end

-- the state point at constant volume, then at its pressure from elsewhere
do
  local cv <close> = bagnold.system{N = 256, phi = 0.78, Q = 1, rate = 1e-3, seed = 5}
  cv:run{strain = 2}
  local ref = cv:measure{strain = 8}
  -- P = ref.p is known to its error only, and so is the phi it implies:
  -- err(phi) = err(ln p) / (d ln p / d phi), the slope from a second point
  local cv2 <close> = bagnold.system{N = 256, phi = 0.79, Q = 1, rate = 1e-3, seed = 5}
  cv2:run{strain = 2}
  local slope = math.log(cv2:measure{strain = 8}.p / ref.p) / 0.01
  local err_phi_ref = ref.err.p / ref.p / slope
  local cp <close> = bagnold.system{N = 256, phi = 0.70, Q = 1, rate = 1e-3, seed = 6,
                                    pressure = ref.p}
  check.eq(cp.P, ref.p, "sys.P")
  check.eq(cv.P, nil, "constant volume has no imposed pressure")
  cp:run{strain = 4}  -- from 0.70 the box shrinks; relaxed within a strain or two
  check.ok(math.abs(cp.phi - 0.78) < 0.02, "sys.phi follows the box: " .. cp.phi)
  -- the barostat's time, 10 strain at this rate, correlates phi for tens
  -- of strain: a window of 120 strain, or its error is unknown (NaN)
  local m = cp:measure{strain = 240}
  local zp = z(m.p, m.err.p, ref.p, 0)
  check.ok(math.abs(zp) < 3, string.format("mean p %.5g ± %.2g against P %.5g (z %.1f)",
                                           m.p, m.err.p, ref.p, zp))
  local zphi = z(m.phi, m.err.phi, 0.78, err_phi_ref)
  check.ok(m.err.phi > 0 and math.abs(zphi) < 3,
           string.format("phi %.5f ± %.2g against 0.78 ± %.2g (z %.1f)", m.phi, m.err.phi,
                         err_phi_ref, zphi))
  local zmu = z(m.mu, m.err.mu, ref.mu, ref.err.mu)
  check.ok(math.abs(zmu) < 3, string.format("mu %.4f ± %.3f against %.4f ± %.3f (z %.1f)",
                                            m.mu, m.err.mu, ref.mu, ref.err.mu, zmu))
  check.eq(m.pressure, ref.p, "the measurement names its pressure")
  check.eq(ref.err.phi, 0, "at constant volume phi has no error")
  check.eq(ref.phi, 0.78, "and is the parameter")
  -- the energy balances with the barostat's work counted (barostat.h):
  -- d(E_el + E_kin)/dt = W - D + dW_box/dt over the window
  -- from the first sample to the last, each of one instant (observe.h)
  local mb = cp:measure{strain = 4, discard = 0}
  local e = mb.series
  local n = #e.E_el
  local T = e.time[n] - e.time[1]
  local dEdt = (e.E_el[n] + e.E_kin[n] - e.E_el[1] - e.E_kin[1]) / T
  local box = (e.W_box[n] - e.W_box[1]) / T
  local off = mb.W - mb.D + box - dEdt
  check.ok(box ~= 0 and math.abs(off) < 3 * math.sqrt(mb.err.W ^ 2 + mb.err.D ^ 2),
           string.format("energy: W %.4g ± %.2g, D %.4g ± %.2g, barostat %.3g, dE/dt %.3g",
                         mb.W, mb.err.W, mb.D, mb.err.D, box, dEdt))

  -- saved between two updates of the barostat (every 20 steps), continued
  cp:run{strain = 0.0171}
  check.ok(cp.steps % 20 ~= 0, "saved between updates")
  cp:save(base .. "/cp.h5", "s")
  local copy <close> = bagnold.load(base .. "/cp.h5")
  check.eq(copy.P, ref.p, "loaded pressure")
  cp:run{strain = 0.5}
  copy:run{strain = 0.5}
  check.eq(check.state_bits(copy), check.state_bits(cp), "continued bit for bit")
end

-- the barostat switched on in a steady state at constant volume, and off:
-- the box moves only while it is on, and its work is kept
do
  local sys <close> = bagnold.system{N = 256, phi = 0.78, Q = 1, rate = 1e-3, seed = 8}
  sys:run{strain = 2}
  local L0 = sys.L
  sys:run{strain = 0.5}
  check.eq(sys.L, L0, "constant volume: the box stays")
  sys.P = 2 * sys:measure{strain = 1}.p  -- twice the pressure: the box shrinks
  sys:run{strain = 3}
  check.ok(sys.L < L0 and sys.phi > 0.785, "switched on: squeezed to phi " .. sys.phi)
  check.ok(sys.box_work > 0, "the squeeze did work on the disks")
  sys:run{strain = 0.0037}  -- off between two readings: the open interval booked
  sys.P = nil
  local L1, work = sys.L, sys.box_work
  check.eq(sys.P, nil, "switched off")
  sys:run{strain = 1}
  check.eq(sys.L, L1, "switched off: the box stays as it was")
  check.eq(sys.box_work, work, "and no more work")
end

-- low pressure (inertial number rate / sqrt(P) = 0.3, the dilute end of
-- dense flow) and near jamming (B_p = 10^4): steady, in the expected range
for _, c in ipairs{{P = 1.1e-5, lo = 0.6, hi = 0.74}, {P = 1e-2, lo = 0.82, hi = 0.90}} do
  local sys <close> = bagnold.system{N = 256, phi = 0.8, Q = 1, rate = 1e-3, seed = 7,
                                     pressure = c.P}
  sys:run{strain = 6}
  local m = sys:measure{strain = 4}
  check.ok(m.phi > c.lo and m.phi < c.hi, string.format("P %g: phi %.4f in (%g, %g)", c.P,
                                                       m.phi, c.lo, c.hi))
  check.ok(math.abs(z(m.p, m.err.p, c.P, 0)) < 4,
           string.format("P %g: mean p %.4g ± %.2g", c.P, m.p, m.err.p))
end

-- a sweep over pressures: names, points with the measured phi, resumed
do
  local out = base .. "/sweep"
  local o = {N = 64, pressure = {1e-4, 4e-4}, Q = 1, rates = {1e-3}, strain = 0.5, runs = 2,
             out = out}
  local first = protocol.sweep(o)
  check.ok(bagnold.open(out):has("N64_P0.0001_Q1_rate0.001_run1"), "a run named by its P")
  check.eq(#first.points, 2, "a point per pressure")
  for _, p in ipairs(first.points) do
    check.ok(p.pressure and p.err.phi > 0 and p.phi > 0.6 and p.phi < 0.9,
             "a point's phi is the measured mean")
  end
  local stored = protocol.points(bagnold.open(out):runs())
  check.eq(stored[1].phi, first.points[1].phi, "the stored point's phi")
  bagnold.resuming = true
  check.eq(protocol.sweep(o).points[2].Bp, first.points[2].Bp, "resumed: read back")
  bagnold.resuming = false
end

-- a pressure too low for its rate: no dense steady state, and a clear error
E("the flow has no dense steady state", function()
  local sys <close> = bagnold.system{N = 64, phi = 0.8, Q = 1, rate = 1e-3, pressure = 2e-7}
  sys:run{strain = 20}
end)

-- misuse
E("pressure = -1: the imposed pressure must be > 0", bagnold.system, {N = 16, phi = 0.5, pressure = -1})
do  -- a relaxation time is kept for a barostat switched on later, at rate 0 too
  local sys <close> = bagnold.system{N = 16, phi = 0.5, pressure_time = 10}
  check.eq(sys.pressure_time, 10, "pressure_time kept without a pressure")
  sys.P = 1e-3
  check.eq(sys.P, 1e-3, "the barostat switched on at rate 0")
end
E("give pressure_time", bagnold.system, {N = 16, phi = 0.5, pressure = 1e-4})
E("with 'pressure', phi is where each chain starts", protocol.sweep,
  {N = 16, phi = {0.5, 0.6}, pressure = {1e-4}, rates = {1e-3}, strain = 0.1})
E("setting P = -1: must be > 0", function()
  local sys <close> = bagnold.system{N = 16, phi = 0.5}
  sys.P = -1
end)
E("setting P: pressure = 0.001 at rate 0: give pressure_time", function()
  local sys <close> = bagnold.system{N = 16, phi = 0.5}
  sys.P = 1e-3
end)
E("setting rate: pressure = 0.001 at rate 0: give pressure_time", function()
  local sys <close> = bagnold.system{N = 16, phi = 0.5, rate = 1e-3, pressure = 1e-3}
  sys.rate = 0
end)

os.execute("rm -rf '" .. base .. "'")
check.done()
