-- account/claims/constitutive.lua — the claims of the constitutive fits,
-- a_eff and phi(I), the appendix, and those that had no row before issue
-- 37, in the account's order: data, each judged by the rule it names
-- (account/rules/constitutive.lua, or another file of account/rules). The
-- fields are listed in claims.lua.
return {
  -- the constitutive exponents (phi_J and mu_J fixed); a_eff's resolution is
  -- half its distance from 1 (the claim is that a_eff is not 1)
  {id = "I", rule = "constitutive_exponent", claim = "a_eff at Q = $Q", param = "a",
   select = {Q = "smallest"}, value = 0.6, why = "the paper's 2 digits, read off its figure"},
  {id = "I", rule = "constitutive_exponent", claim = "a_eff at Q = $Q", param = "a",
   select = {Q = "largest"}, value = 1.5, why = "the paper's 2 digits, read off its figure"},
  {id = "I", rule = "constitutive_exponent", claim = "b_eff at Q = $Q", param = "b",
   select = {Q = "smallest"}, value = 0.46, paper_err = 0.02,
   why = "the paper's 2 digits, read off its figure"},
  {id = "I", rule = "lines_miss",
   claim = "straight lines fit φ(I), but miss as I → 0: φ_J - φ ∝ I^{a_eff}, a_eff ≠ 1 (Fig. 14)",
   paper = "linear over a wide range of I; a_eff 0.6 and 1.5", value = {0.6, 1.5}},
  {id = "I", rule = "common_curve", quantity = "I", label = "I",
   claim = "φ(I) of all Q approaches a common curve as I → 0 (Fig. 14b)"},

  -- the appendix
  {id = "dp", rule = "anisotropy_range", claim = "δp/p at small φ ($phi) for Q ≤ 10",
   select = {Q_max = 10}, paper = "5% to 12%", range = {0.05, 0.12}},
  {id = "dp", rule = "deviator_small", claim = "(σ_dev - σ)/σ at most about 2%", paper = "≤ ~2%",
   range = {0, 0.02}, allowance = 0.01, why = "'about 2%' read to its first digit"},
  {id = "dp", rule = "deviator_dissipation", claim = "the dissipative part of δp is always negligible",
   paper = "negligible"},
  {id = "dp", rule = "deviator_parts",
   claim = "the elastic part of δp about twice the kinetic at low φ ($phi, Q ≤ 10)",
   select = {Q_max = 10}, paper = "δp^el/δp^kin ≈ 2", range = {1.5, 2.5},
   data = " ('roughly twice' read as 1.5 to 2.5)"},

  -- claims with no row before issue 37 (§2)
  {id = "Qstar", rule = "Qstar_rises", claim = "Q* increases with φ at each step of φ",
   paper = "increases"},
  {id = "mu", rule = "sign_in_phi", claim = "at large Q ($Q), μ decreases as φ decreases (Fig. 9)",
   quantity = "mu", sign = 1, select = {Q = "largest"}, paper = "decreases"},
  {id = "kin", rule = "sign_in_phi", claim = "B_p^kin/B_p falls as φ rises at every Q (Fig. 4)",
   quantity = {"Bp_kin", "Bp"}, sign = -1, paper = "falls"},
  {id = "dp", rule = "sign_in_phi", claim = "δp/p falls as φ rises at each Q ≤ 10 (Fig. 16)",
   quantity = {"dp", "Bp"}, sign = -1, select = {Q = "at most", at_most = 10}, paper = "falls"},
  {id = "dp", rule = "sign_in_phi", claim = "the kinetic part's share of δp rises as φ falls, at Q ≤ 10",
   quantity = {"dp_kin", "dp"}, sign = -1, select = {Q = "at most", at_most = 10},
   paper = "rises as φ falls"},
  -- "very small" read as under 1%, beside the 5-12% at small Q
  {id = "dp", rule = "deviator_vanishes", claim = "δp/p very small at high Q (Q $Q), at every φ",
   paper = "very small", value = 0.01},
  -- "Q ≲ 1" read to the grid's next Q, 2
  {id = "dp", rule = "deviator_largest", claim = "(σ_dev - σ)/σ largest at the smallest φ ($phi), Q ≲ 1",
   select = {Q_max = 2}, paper = "φ 0.60, Q ≲ 1"},
  {id = "theta", rule = "angles_everywhere",
   claim = "P(θ) similar at other φ: |cos θ| at the largest Q, peaks at ±90° at the smallest",
   paper = "similar"},
  -- "essentially all" binary read as nine in ten
  {id = "cl", rule = "clusters_binary",
   claim = "collisions binary for Q > Q*: few touching disks in clusters of three or more",
   paper = "essentially all binary", value = 0.1},
  {id = "cl", rule = "clusters_below", claim = "multi-particle clusters below Q*: more than above it",
   paper = "many collisions multi-particle"},
  {id = "cl", rule = "clusters_grow", claim = "the clusters below Q* grow as φ increases",
   paper = "grows with φ"},
  {id = "I", rule = "peel_off",
   claim = "μ of each Q follows a common curve near jamming and peels off at an I*(Q) that "
           .. "falls as Q rises (Figs. 9, 15)", paper = "I* falls as Q rises"},
}
