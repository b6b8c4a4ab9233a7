-- test_judges.lua — the account's verdict rules (scripts/account/judges.lua)
-- against what is known exactly: Student's t against its closed forms, a
-- fit's scaled error judged by t at its dof (wider than 2 sigma, the same
-- as 2 sigma where many dof), Bonferroni's bound, and a value or error
-- unknown deciding nothing.
package.path = arg[0]:gsub("[^/]*$", "") .. "../lua/?.lua;" .. arg[0]:gsub("[^/]*$", "")
               .. "../../scripts/?.lua;" .. package.path
local check = require "check"
local judges = require "account.judges"

-- t with 1 dof is the Cauchy quantile tan(pi (1/2 - tail)); with 2 dof,
-- (1 - 2 tail) / sqrt(2 tail (1 - tail))
for _, tail in ipairs{0.1, 0.025, 0.005, 1e-4} do
  check.near(judges.t_quantile(tail, 1), math.tan(math.pi * (0.5 - tail)), 1e-6 * (1 / tail),
             "t, 1 dof, tail " .. tail)
  check.near(judges.t_quantile(tail, 2), (1 - 2 * tail) / math.sqrt(2 * tail * (1 - tail)), 1e-6,
             "t, 2 dof, tail " .. tail)
end
-- the multiplier: K for a known error, t for few dof, near K for many
check.ok(judges.k_for(nil) == judges.K, "k_for: a known error takes K")
check.ok(judges.k_for(3) > 3 and judges.k_for(3) < 3.5, "k_for(3): " .. judges.k_for(3))
check.near(judges.k_for(1e6), judges.K, 1e-3, "k_for: many dof is the normal's 2")
-- a fit's errors carry its dof only where its misfit scaled them
check.ok(judges.fit_dof{chi2_dof = 2.6, dof = 3} == 3, "fit_dof: scaled")
check.ok(judges.fit_dof{chi2_dof = 0.7, dof = 3} == nil, "fit_dof: not scaled")
-- the same difference agrees at 3 dof and disagrees at 2 sigma
local at_dof = judges.judge{ours = 6.69, err = 0.24, paper = 7.35, allowance = 0.05, why = "digits",
                            dof = 3}
local at_K = judges.judge{ours = 6.69, err = 0.24, paper = 7.35, allowance = 0.05, why = "digits"}
check.ok(at_dof[1] == "agree" and at_K[1] == "disagree",
         "judge: t(3) widens the tolerance: " .. at_dof[1] .. ", " .. at_K[1])
check.ok(at_dof[2]:find("t(3)", 1, true), "judge: the row says t(dof): " .. at_dof[2])
-- Bonferroni: the normal's bound without dof, t's at the same tail with
check.near(judges.bonferroni_k(1, false), judges.bonferroni_z(1), 1e-12, "bonferroni_k, normal")
check.near(judges.bonferroni_k(5, true, 2), judges.t_quantile(0.01 / 5, 2), 1e-12,
           "bonferroni_k, one-sided t")
-- unknown values decide nothing
check.ok(judges.judge{ours = 0 / 0, err = 1, paper = 1}[1] == "inconclusive", "judge: NaN")
local r = judges.judge_range({{v = 0 / 0, e = 0.1, where = "a"}, {v = 0.5, e = 0.01, where = "b"}},
                             0, 1)
check.ok(r[1] == "inconclusive", "judge_range: a NaN value is not a pass: " .. r[1])

check.done()
