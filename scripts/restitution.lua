-- restitution.lua — the contact law's check (Sec. II A of the reference):
-- coefficient of restitution e and contact duration of isolated head-on
-- collisions, simulated with bagnold's integrator and compared with the
-- exact damped-oscillator result
--   e = exp[-pi / sqrt(4 (m_ij/m0)(d_s/d_ij)^2 Q^2 - 1)].
--
--   bagnold run scripts/restitution.lua [dt=0.001]   (dt=0: the default step for each Q)
local bagnold = require "bagnold"
local a = bagnold.args{dt = 0.001}

local Qs = {0.1, 0.5, 0.564, 0.6, 1, 2, 5, 10, 20, 50, 100, 500}
io.write(string.format("%7s  %-23s  %-23s  %-23s  %s\n", "Q", "e ss (sim / exact)",
                       "e sb (sim / exact)", "e bb (sim / exact)", "tau_dur sb"))
for _, Q in ipairs(Qs) do
  local row = {string.format("%7g", Q)}
  local sb
  for _, pair in ipairs{"ss", "sb", "bb"} do
    local dt = a.dt > 0 and math.min(a.dt, 0.2 * Q) or nil
    local c = bagnold.collide{pair = pair, Q = Q, dt = dt}
    row[#row + 1] = string.format("%-23s", string.format("%.4f / %.4f", c.e, c.e_exact))
    if pair == "sb" then sb = c end
  end
  row[#row + 1] = sb.duration < math.huge
      and string.format("%.3f / %.3f", sb.duration, sb.duration_exact) or "never part"
  io.write(table.concat(row, "  "), "\n")
end
