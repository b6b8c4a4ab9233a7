-- friction_kinetic.lua — why B_sigma^kin turns negative with friction (issue
-- 39 §2), from the committed data/friction (scripts/friction.lua: N 1024,
-- Q 1, mu_s 0, 0.1 and 1, a ladder 1e-3 -> 1e-4): at each mu_s, the phi
-- where B_sigma^kin = -<m dv_x dv_y> / (L^2 m_0 rate^2) changes sign, beside
-- the apparent jamming point (analysis.jamming). The paper finds the sign
-- change near phi_J for frictionless disks (Fig. 3, its claim "B_sigma^kin
-- turns negative near phi_J"); friction moves phi_J down, and the sign
-- change with it. Prints the table and draws
-- doc/beyond/friction_Bs_kin.png:
--   bagnold run scripts/friction_kinetic.lua [data=data/friction] [out=doc/beyond]
local bagnold = require "bagnold"
local analysis = require "bagnold.analysis"
local plot = require "bagnold.plot"
local points_of = require "bagnold.points"
local a = bagnold.args{data = "data/friction", out = "doc/beyond"}

local store = bagnold.open(a.data)
local points = points_of.of(store:runs())
store:close()
local K = 2  -- standard errors: a sign is decided where the value lies 2 errors from 0

local function model(mu) return mu > 0 and string.format("mu%g", mu) or nil end
local function sign(p)
  if p.Bs_kin - K * p.err.Bs_kin > 0 then return "+" end
  if p.Bs_kin + K * p.err.Bs_kin < 0 then return "-" end
  return "0"
end

io.write(string.format("%-5s %-8s %-30s %-26s\n", "mu_s", "rate", "B_sigma^kin < 0 by 2 errors",
                       "apparent jamming (1e-4 / 1e-3)"))
local series, k = {}, 0
for _, mu in ipairs{0, 0.1, 1} do
  local j = analysis.jamming(points, {model = model(mu), slow = 1e-4, fast = 1e-3})
  local jam = j.below and j.above and string.format("between %g and %g", j.below, j.above)
              or "not bracketed"
  for _, rate in ipairs{1e-3, 1e-4} do
    local pts = analysis.select(points, {rate = rate, model = model(mu)}, "phi")
    local last_plus, first_minus
    for _, p in ipairs(pts) do
      local s = sign(p)
      if s == "+" then last_plus = p.phi end
      if s == "-" and not first_minus then first_minus = p.phi end
    end
    local change = first_minus and string.format("from %g (positive up to %s)", first_minus,
                                                  last_plus and string.format("%g", last_plus) or "none")
                   or "never"
    io.write(string.format("%-5g %-8g %-30s %-26s\n", mu, rate, change, rate == 1e-4 and jam or ""))
    if rate == 1e-4 then
      k = k + 1
      local s = plot.series(pts, "phi", plot.get("Bs_kin"), "μ_s = " .. plot.fmt(mu))
      s.color = k
      series[#series + 1] = s
    end
  end
end

bagnold.make_dir(a.out)
local drawn, why = plot.figure(a.out, {
  name = "friction_Bs_kin", zero = true, yrange = {-2, 0.6},
  title = "B_σ^{kin} with grain friction (rate 1e-4, N 1024, Q 1; off the axis: to -3.7 at μ_s 0, -29 at 1)",
  xlabel = "φ", ylabel = "B_σ^{kin}", series = series})
io.write(drawn and ("drew " .. a.out .. "/friction_Bs_kin.png\n") or ("no figure: " .. tostring(why) .. "\n"))
