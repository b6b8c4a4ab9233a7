-- dt.lua — the accurate step (dt = "accurate", core/engine/timestep.c) validated
-- across the reduced grid against the committed paper-rule campaign.
--
--   nice bagnold run -j 2 scripts/dt.lua           run what is missing, then the table
--   bagnold run scripts/dt.lua estimate=true       the cost only
--   bagnold run scripts/dt.lua table=true          the comparison only (no runs)
--
-- At every (phi, Q) of scripts/paper.lua's reduced grid it shears one chain
-- with dt = "accurate" through the paper's protocol (a random start, the
-- ladder 1e-3 -> 4e-4 -> 1e-4, the same strains per rung, the first half of
-- each rung discarded, N = 1024), writes it compact to data/dt/, and
-- compares its rung at 1e-4 with the three paper-rule runs of data/paper:
-- B_p, B_sigma, mu, Z and tau_dur, z = difference / combined error. Where
-- the accurate step equals the paper's (Q <= 0.5: the rule keeps 0.2 Q
-- there), the runs would be the paper's protocol at the paper's step, so
-- they are not run: identical by construction. The table goes to doc/DT.md
-- (generated: regenerate, never edit), linked from doc/REPRODUCTION.md and doc/REPRODUCTION_1e-4.md.
--
-- The bound on |z|: 5 quantities at each point compared, 255 z in
-- all (49 points of the reduced grid, and Q = 100, 200 at phi = 0.78),
-- which are not independent (a point's five share its runs). At |z| <= 3
-- a Gaussian gives 0.27% beyond by chance, about 0.7 of 255: one such z
-- would be as likely chance as not. The bound is therefore Bonferroni's
-- for a family-wise 5%: |z| <= 3.7 (two-sided p = 2e-4 each, 0.05 / 255).
-- The table also counts |z| > 2 and > 3 against what chance gives. The paper-rule point's error is that of three runs combined; the
-- accurate point's, its single run's block error.
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"

local a = bagnold.args{out = "data/dt", paper = "data/paper", doc = "doc/DT.md",
                       estimate = false, table = false}
local N = 1024
local PHI = {0.60, 0.70, 0.75, 0.78, 0.80, 0.82, 0.83}
local QS = {0.1, 0.5, 1, 2, 5, 10, 20, 50, 500}
local RATES = {1e-3, 4e-4, 1e-4}
local SLOW = RATES[#RATES]
local KEYS = {"Bp", "Bs", "mu", "Z", "tau_dur"}
-- the paper's other Q (issue 37 §3), validated at phi = 0.78 alone: the
-- only phi with paper-rule runs there (data/paper's supplement denseQ)
local DENSE = {phi = 0.78, Q = {100, 200}, tag = "denseQ"}
local Z_BOUND = 3.7

-- scripts/paper.lua's strain per rung
local function strain(rate, Q)
  if rate > 2e-4 then return 4 end
  return Q >= 50 and 4 or 8
end

local differ, same = {}, {}
for _, Q in ipairs(QS) do
  if bagnold.accurate_dt(Q) ~= bagnold.default_dt(Q) then differ[#differ + 1] = Q
  else same[#same + 1] = Q end
end
local sweep = {N = N, phi = PHI, Q = differ, rates = RATES, runs = 1, strain = strain,
               seed = 500, dt = "accurate", tag = "accurate"}
-- three runs, as the paper-rule point has: at 4 strain a run keeps 10
-- samples, too few for its own error, and the point's comes from their scatter
local dense = {N = N, phi = DENSE.phi, Q = DENSE.Q, rates = RATES, runs = 3, strain = strain,
               seed = 501, dt = "accurate", tag = "accurate"}

if not a.table then
  if not bagnold.estimating then
    local estimate = require "bagnold.estimate"
    protocol.estimate(sweep, a.out, true)
    protocol.estimate(dense, a.out, true)
    io.write("dt campaign (dt = \"accurate\"):\n")
    io.stdout:flush()
    estimate.report(math.max(bagnold.parallel.jobs, bagnold.parallel.ranks, 2))
    estimate.reset()
    if a.estimate then return end
  end
  protocol.campaign({sweep, dense}, {out = a.out, compact = true, checkpoint = {wall = 120}})
end
if bagnold.estimating or bagnold.parallel.rank > 0 then return end

-- the comparison
local function find(points, phi, Q, rate, tag)
  for _, p in ipairs(points) do
    if p.phi == phi and p.Q == Q and p.rate == rate and p.tag == tag then return p end
  end
end
local paper = protocol.points(bagnold.open(a.paper):runs())
local mine = protocol.points(bagnold.open(a.out):runs())

local function fmt(x)
  return string.format("%.4g", x)
end
local rows, count, worst = {}, {n = 0, over2 = 0, over3 = 0, over = 0, unknown = 0}, {z = 0}
-- the energy balance, <W> = <D> in a steady state: (W - D) over its error
-- (W and D taken as independent, which overstates it where they correlate),
-- apart at Q = 500, whose runs were still relaxing (doc/REPRODUCTION_1e-4.md, A)
local balance = {}
for _, k in ipairs{"paper", "accurate", "paper500", "accurate500"} do balance[k] = {z = 0} end
local function balance_of(which, pt)
  local z = (pt.W - pt.D) / math.sqrt(pt.err.W ^ 2 + pt.err.D ^ 2)
  if pt.Q >= 500 then which = which .. "500" end
  if math.abs(z) > math.abs(balance[which].z) then
    balance[which] = {z = z, phi = pt.phi, Q = pt.Q, ratio = pt.W / pt.D}
  end
end
local function balance_text(b)
  return string.format("%.2f (φ %g, Q %g, W/D = %.3g)", math.abs(b.z), b.phi or 0, b.Q or 0,
                       b.ratio or 0)
end
local compared = {}
for _, phi in ipairs(PHI) do
  for _, Q in ipairs(differ) do compared[#compared + 1] = {phi = phi, Q = Q} end
end
for _, Q in ipairs(DENSE.Q) do compared[#compared + 1] = {phi = DENSE.phi, Q = Q, tag = DENSE.tag} end
for _, c in ipairs(compared) do
  local phi, Q = c.phi, c.Q
  do
    local p, m = find(paper, phi, Q, SLOW, c.tag), find(mine, phi, Q, SLOW, "accurate")
    if p and m then
      balance_of("paper", p)
      balance_of("accurate", m)
      local cells, bad, unknown = {}, false, false
      for _, k in ipairs(KEYS) do
        local z = (m[k] - p[k]) / math.sqrt(m.err[k] ^ 2 + p.err[k] ^ 2)
        count.n = count.n + 1
        if math.abs(z) > 2 then count.over2 = count.over2 + 1 end
        if math.abs(z) > 3 then
          count.over3 = count.over3 + 1
          count[#count + 1] = string.format("%s at φ %g, Q %g (z = %+.1f)", k, phi, Q, z)
        end
        if z ~= z then count.unknown = count.unknown + 1; unknown = true
        elseif math.abs(z) > Z_BOUND then count.over = count.over + 1; bad = true end
        if math.abs(z) > math.abs(worst.z) then worst = {z = z, phi = phi, Q = Q, k = k} end
        cells[#cells + 1] = string.format("%s / %s (%+.1f)", fmt(p[k]), fmt(m[k]), z)
      end
      rows[#rows + 1] = string.format("| %g | %g | %g | %g | %s | %s |", phi, Q, p.dt, m.dt,
                                      table.concat(cells, " | "),
                                      bad and "**disagree**" or unknown and "error unknown"
                                        or "agree")
    else
      rows[#rows + 1] = string.format("| %g | %g | | | %s | not run |", phi, Q,
                                      string.rep(" |", #KEYS - 1))
    end
  end
end

-- the cost: particle-steps of the 1e-4 rung and of a 1e-5 rung (paper.lua's
-- strains), per Q and over the grid, under each rule
local function steps(Q, rate, dt) return math.ceil(strain(rate, Q) / (rate * dt)) * N end
local cost = {}
local total = {paper = {[1e-4] = 0, [1e-5] = 0}, accurate = {[1e-4] = 0, [1e-5] = 0}}
local every_Q = {table.unpack(QS)}
for _, Q in ipairs(DENSE.Q) do every_Q[#every_Q + 1] = Q end
table.sort(every_Q)
for _, Q in ipairs(every_Q) do
  local dp, da = bagnold.default_dt(Q), bagnold.accurate_dt(Q)
  cost[#cost + 1] = string.format("| %g | %g | %g | %.2f |", Q, dp, da, da / dp)
end
for _, Q in ipairs(QS) do
  local dp, da = bagnold.default_dt(Q), bagnold.accurate_dt(Q)
  for _, rate in ipairs{1e-4, 1e-5} do
    total.paper[rate] = total.paper[rate] + #PHI * steps(Q, rate, dp)
    total.accurate[rate] = total.accurate[rate] + #PHI * steps(Q, rate, da)
  end
end

local out = assert(io.open(a.doc, "w"))
out:write("# The accurate step, validated\n\n",
          "Generated by `bagnold run scripts/dt.lua` from `", a.out, "` and `", a.paper,
          "`: regenerate, never edit. The rule and its derivation are in `core/engine/timestep.c`; ",
          "its two-body test in `tests/unit/test_timestep.c`.\n\n",
          "`dt = \"accurate\"` takes the largest step at which a head-on collision of each ",
          "pair type (small-small, small-big, big-big) has its mean 1 − e within 1% and its ",
          "contact duration within 0.5% of the exact damped oscillator's, never above the ",
          "safe step nor the paper's 0.2 Q. The runs record it: `dt_rule` = \"accurate\" ",
          "(\"paper\" for the default, \"given\" for a step set by hand; empty in runs written ",
          "before the attribute existed, such as data/paper).\n\n",
          "## The step and the speed-up per Q\n\n",
          "Where only the step differs, the speed-up is the ratio of the steps (the ",
          "particle-steps of a run).\n\n",
          "| Q | paper's Δt | accurate Δt | speed-up |\n|---|---|---|---|\n",
          table.concat(cost, "\n"), "\n\n",
          string.format("Over the reduced grid (%d φ × %d Q), the rung at 1e-4 takes %.3g ",
                        #PHI, #QS, total.paper[1e-4]),
          string.format("particle-steps under the paper's rule and %.3g under the accurate ",
                        total.accurate[1e-4]),
          string.format("one (%.2f× cheaper); a rung at 1e-5 with the same strains, %.3g ",
                        total.paper[1e-4] / total.accurate[1e-4], total.paper[1e-5]),
          string.format("against %.3g (%.2f× cheaper). ", total.accurate[1e-5],
                        total.paper[1e-5] / total.accurate[1e-5]),
          "`bench/dt.lua` prints the same in CPU-hours from `--estimate`.\n\n",
          "## Validation: the rung at 1e-4 under both rules\n\n",
          string.format("One run per point with the accurate step (seed 500, tag accurate) "
                        .. "against the three paper-rule runs of `%s`; each cell is paper / "
                        .. "accurate (z). Q = %s: the accurate step is the paper's, so those "
                        .. "points are identical by construction and were not run. Q = %s "
                        .. "(the paper's, beyond the reduced grid) are validated at φ %g "
                        .. "alone, against the paper-rule runs of its supplement %s.\n\n",
                        a.paper, table.concat(same, ", "), table.concat(DENSE.Q, ", "),
                        DENSE.phi, DENSE.tag),
          string.format("%d z over %d points: %d beyond |z| = 2 (chance: %.1f), %d beyond 3 "
                        .. "(chance: %.1f), %d beyond the bound %.1f (Bonferroni's for a "
                        .. "family-wise 5%%: see `scripts/dt.lua`), %d whose error is unknown "
                        .. "(a point's runs too short for it). The largest |z| is %.2f "
                        .. "(%s at φ %g, Q %g).\n\n",
                        count.n, count.n // #KEYS, count.over2, count.n * 0.0455, count.over3,
                        count.n * 0.0027, count.over, Z_BOUND, count.unknown, math.abs(worst.z),
                        worst.k or "-", worst.phi or 0, worst.Q or 0),
          #count > 0 and "Beyond |z| = 3: " .. table.concat(count, "; ") .. ". A point's five "
              .. "quantities come from the same runs, so they are correlated and a row's z "
              .. "tend to share their sign: the " .. count.n .. " are not independent tests.\n\n" or "",
          "The energy balance, the shear's work W against the dissipation D (equal in a ",
          "steady state), z = (W − D) / combined error over the same points: at Q ≤ 50 the ",
          "largest |z| is ", balance_text(balance.accurate), " under the accurate step and ",
          balance_text(balance.paper), " under the paper's; at Q = 500, whose runs were still ",
          "relaxing when they ended (`doc/REPRODUCTION_1e-4.md`, cause A: D above W), ",
          balance_text(balance.accurate500), " and ", balance_text(balance.paper500), ".\n\n",
          "| φ | Q | Δt paper | Δt accurate | B_p | B_σ | μ | Z | τ_dur | verdict |\n",
          "|---|---|---|---|---|---|---|---|---|---|\n",
          table.concat(rows, "\n"), "\n")
out:close()
io.write(string.format("%d z, %d beyond %.1f, largest %.2f: %s\n", count.n, count.over,
                       Z_BOUND, math.abs(worst.z), a.doc))
