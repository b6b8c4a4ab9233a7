-- account/claims/bagnold.lua — the claims of B independent of Q below Q*,
-- the curves of all Q closing in on a common one, beta_eff, mu_J, the
-- collision angles, and the durations, rates and contacts, in the
-- account's order: data, each judged by the rule it names
-- (account/rules/bagnold.lua). The fields are listed in claims.lua.
return {
  {id = "flat", rule = "flat_below_Qstar", claim = "B_p and B_σ independent of Q below Q*",
   quantity = {"Bp", "Bs"}, paper = "flat in Q for Q < Q*"},
  {id = "flat", rule = "overlap_smallest_Q", quantity = "Bp", paper = "overlap",
   claim = "$quantity at the two smallest Q ($Q1, $Q2) overlap at every φ"},
  {id = "flat", rule = "overlap_smallest_Q", quantity = "Bs", paper = "overlap",
   claim = "$quantity at the two smallest Q ($Q1, $Q2) overlap at every φ"},
  {id = "flat", rule = "overlap_smallest_Q", quantity = "mu", paper = "overlap",
   claim = "$quantity at the two smallest Q ($Q1, $Q2) overlap at every φ"},
  {id = "flat", rule = "common_curve", quantity = "Bp", label = "B_p",
   claim = "B_p of all Q approaches a common curve as φ → φ_J (Fig. 6)"},
  {id = "flat", rule = "common_curve", quantity = "Bs", label = "B_σ",
   claim = "B_σ of all Q approaches a common curve as φ → φ_J (Fig. 6)"},

  -- beta_eff over the largest phi; the resolution: the paper's two exponents
  -- at that Q (B_p's and B_sigma's) differ by that much
  {id = "beta", rule = "beta_eff", claim = "β_eff of $quantity at Q = $Q", quantity = "Bp",
   select = {Q = "smallest"}, value = 3.3, allowance = 0.05, why = "the paper's 2 digits",
   resolution = 0.3},
  {id = "beta", rule = "beta_eff", claim = "β_eff of $quantity at Q = $Q", quantity = "Bs",
   select = {Q = "smallest"}, value = 3.0, allowance = 0.05, why = "the paper's 2 digits",
   resolution = 0.3},
  {id = "beta", rule = "beta_eff", claim = "β_eff of $quantity at Q = $Q", quantity = "Bp",
   select = {Q = "largest"}, value = 1.3, allowance = 0.05, why = "the paper's 2 digits",
   resolution = 0.1},
  {id = "beta", rule = "beta_eff", claim = "β_eff of $quantity at Q = $Q", quantity = "Bs",
   select = {Q = "largest"}, value = 1.4, allowance = 0.05, why = "the paper's 2 digits",
   resolution = 0.1},

  -- mu_J
  {id = "mu", rule = "mu_closes_in", claim = "μ over Q closes in on a common μ_J as φ → φ_J",
   paper = "μ → μ_J ≈ 0.093 at every Q"},
  {id = "mu", rule = "mu_J_input", check = true, claim = "the limit μ_J itself",
   paper = "0.093 (the paper's Ref. 15, at φ_J)"},
  {id = "mu", rule = "mu_below_mu_J", claim = "at large Q, μ falls below μ_J", paper = "below 0.093",
   value = 0.093},
  {id = "mu", rule = "mu_rises", claim = "μ rises as φ falls (Q = $Q)", paper = "rises"},

  -- collision angles
  {id = "theta", rule = "angles_cos", claim = "P(θ) ∝ |cos θ| at Q = $Q (φ $phi)",
   select = {phi = 0.78}, paper = "C|cos θ|"},
  {id = "theta", rule = "angles_peak", claim = "peaks of P(θ) at ±90° at Q = $Q",
   select = {phi = 0.78}, paper = "±90°"},

  -- durations, rates, contacts at phi 0.78
  {id = "tau", rule = "duration_range", claim = "τ_dur ≈ 4 τ_e for Q > Q* (φ $phi)",
   quantity = "tau_dur", select = {phi = 0.78, Q_min = 20}, paper = "≈ 4, a little above 3.84",
   range = {3.84, 4.5}, data = " ('≈ 4, slightly bigger than 3.84' read as 3.84 to 4.5)"},
  {id = "tau", rule = "duration_rise", claim = "τ_dur rises by two orders of magnitude at small Q",
   quantity = "tau_dur", select = {phi = 0.78}, paper = "× 100 or more", value = 100},
  {id = "tau", rule = "duration_rate", claim = "τ_dur varies little with the rate (φ $phi, rates $rates)",
   quantity = "tau_dur", select = {phi = 0.78}, paper = "little", allowance = 0.2},
  {id = "nu", rule = "rate_linear", claim = "$label ∝ rate for Q > Q* (φ $phi, Q $Q)",
   quantity = "nu_coll", label = "ν_coll", select = {phi = 0.78}, paper = "slope 1"},
  {id = "nu", rule = "rate_sublinear", claim = "$label slower than linear in rate for Q < Q* (φ $phi, Q $Q)",
   quantity = "nu_coll", label = "ν_coll", select = {phi = 0.78}, paper = "slope below 1"},
  {id = "Z", rule = "rate_linear", claim = "$label ∝ rate for Q > Q* (φ $phi, Q $Q)",
   quantity = "Z", label = "⟨Z⟩", select = {phi = 0.78}, paper = "slope 1"},
  {id = "Z", rule = "rate_sublinear", claim = "$label slower than linear in rate for Q < Q* (φ $phi, Q $Q)",
   quantity = "Z", label = "⟨Z⟩", select = {phi = 0.78}, paper = "slope below 1"},
  {id = "Z", rule = "little", check = true, claim = "⟨Z⟩ = 2 τ_dur ν_coll", paper = "equal"},
  {id = "Z", rule = "Z_rate_above",
   claim = "⟨Z⟩/rate independent of the rate for Q > Q* at several φ (Fig. 12b)",
   paper = "independent"},
  {id = "Z", rule = "Z_minimum", claim = "⟨Z⟩ non-monotonic in Q at several φ (Fig. 13b)",
   paper = "a minimum inside the Q range"},
  {id = "Z", rule = "Z_vanishes", claim = "⟨Z⟩ → 0 as the rate → 0, below and above Q*",
   paper = "falls with the rate in every region"},
  {id = "Z", rule = "Z_rate_below",
   claim = "⟨Z⟩/rate at 1e-6 above 1e-5 for Q < Q*, at several φ (Fig. 13b)", paper = "above"},
}
