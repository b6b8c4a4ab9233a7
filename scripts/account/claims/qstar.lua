-- account/claims/qstar.lua — the claims of the contact law, of Q* and its
-- divergence, of q and of the dissipative parts, in the account's order: data, each judged by the rule it names
-- (account/rules/qstar.lua). The fields are listed in claims.lua.
return {
  -- the contact law: exact
  {id = "e", rule = "restitution", claim = "e of two small disks at Q = $Q", pair = "ss", Q = 0.5,
   paper = "0.0000", value = 0, allowance = 5e-5, why = "the paper's 4 digits", data = "contact law"},
  {id = "e", rule = "restitution", claim = "e of two small disks at Q = $Q", pair = "ss", Q = 2,
   paper = "0.3970", value = 0.3970, allowance = 5e-5, why = "the paper's 4 digits",
   data = "contact law"},
  {id = "e", rule = "restitution", claim = "e of two small disks at Q = $Q", pair = "ss", Q = 10,
   paper = "0.8373", value = 0.8373, allowance = 5e-5, why = "the paper's 4 digits",
   data = "contact law"},
  {id = "e", rule = "restitution", claim = "e of two small disks at Q = $Q", pair = "ss", Q = 500,
   paper = "0.9965", value = 0.9965, allowance = 5e-5, why = "the paper's 4 digits",
   data = "contact law"},
  {id = "e", rule = "dissipative_limit", claim = "e = 0 below Q_d", paper = "Q_d = 0.564",
   value = 0.564, allowance = 5e-4, why = "the paper's 3 digits", data = "contact law"},
  {id = "tau", rule = "duration_exact", claim = "small-big contact duration at large Q",
   pair = "sb", Q = 500, paper = "3.84 τ_e", value = 3.84, allowance = 0.005,
   why = "the paper's 3 digits", data = "contact law, Q = 500"},

  -- Q* and its divergence
  {id = "Qstar", rule = "crossover_Qstar", claim = "Q* at φ = 0.78 (from B_p^el)",
   quantity = "Bp_el", select = {phi = 0.78}, paper = "≈ 7.35", value = 7.35, allowance = 0.05,
   why = "the paper's 3 digits", resolution = 0.25,
   data = " (steady points; error scaled by sqrt(χ²/dof); resolution: a quarter of Q*)",
   no_data = "no crossover fit at φ 0.78 (it needs 5 steady values of Q at the rate judged)"},
  {id = "Qstar_fit", rule = "qstar_fixed", param = "x",
   claim = "Q*(φ) = Q0 + c(φ_J - φ)^-x, φ_J = 0.84335 fixed: x", paper = "1.65 ± 0.02",
   value = 1.65, paper_err = 0.02,
   data = ", $n φ, χ²/dof $chi2 (judged at 2σ of the two errors combined; a resolution of a "
          .. "few of the paper's errors would need Q* to about 1%, which no campaign here "
          .. "reaches, so the resolution is the value itself: a 2σ that cannot tell x from 0 "
          .. "decides nothing)$beyond"},
  {id = "Qstar_fit", rule = "qstar_fixed", param = "Q0", claim = "the same fit: Q0",
   paper = "1.89 ± 0.06", value = 1.89, paper_err = 0.06,
   data = " (judged at 2σ, its resolution its value, as x's)"},
  {id = "Qstar_fit", rule = "qstar_diverges", claim = "Q* diverges as φ → φ_J: x > 0",
   paper = "x = 1.65 ± 0.02"},
  {id = "Qstar_fit", rule = "qstar_free", param = "phiJ", claim = "the fit with φ_J free: φ_J",
   paper = "0.8425 ± 0.001", value = 0.8425, paper_err = 0.0010, digits = 4},
  {id = "Qstar_fit", rule = "qstar_free", param = "x", claim = "the fit with φ_J free: x",
   paper = "1.59 ± 0.07", value = 1.59, paper_err = 0.07, digits = 3},
  {id = "Qstar_fit", rule = "qstar_free", param = "Q0", claim = "the fit with φ_J free: Q0",
   paper = "1.8 ± 0.1", value = 1.8, paper_err = 0.1, digits = 3},
  {id = "Qstar_fit", rule = "qstar_window", claim = "the free fit as the φ window shrinks",
   paper = "stable (φ_J 0.8425 ± 0.0010)"},
  {id = "Qstar_three", rule = "three_Qstar", claim = "Q* from B_p^el, B_σ^el and B_p^kin agree",
   paper = "agree"},

  -- q, the large-Q exponent, rising toward phi_J over the paper's range
  {id = "q", rule = "q_trend", claim = "q of $quantity rises as φ → φ_J", quantity = "Bp_el",
   range = {1.1, 1.5}, allowance = 0.1, why = "the paper's one decimal"},
  {id = "q", rule = "q_trend", claim = "q of $quantity rises as φ → φ_J", quantity = "Bp_kin",
   range = {1.1, 1.5}, allowance = 0.1, why = "the paper's one decimal"},
  {id = "q", rule = "q_trend", claim = "q of $quantity rises as φ → φ_J", quantity = "Bs_el",
   range = {0.6, 1.0}, allowance = 0.1, why = "the paper's one decimal"},
  {id = "q", rule = "q_below", claim = "q of B_σ^el clearly smaller than q of the pressure's parts",
   paper = "0.6-1.0 against 1.1-1.5"},

  -- the dissipative parts
  {id = "dis", rule = "dissipation_negligible", quantity = {"Bp_dis", "Bp_el"}, label = "B_p",
   claim = "$label^dis negligible against $label^el (the smallest Q at the largest φ, the "
           .. "exception, shown, not judged)", paper = "negligible",
   rule_words = "each |$label^dis| under 5% of $label^el ('completely negligible' read as under 5%)"},
  {id = "dis", rule = "dissipation_negligible", quantity = {"Bs_dis", "Bs_el"}, label = "B_σ",
   claim = "$label^dis negligible against $label^el (the smallest Q at the largest φ, the "
           .. "exception, shown, not judged)", paper = "negligible",
   rule_words = "each |$label^dis| under 5% of $label^el ('completely negligible' read as under 5%)"},
  {id = "dis", rule = "dissipation_exception",
   claim = "B^dis not negligible at the smallest Q and largest φ ($where)", paper = "not negligible"},
  {id = "dis", rule = "dissipation_falls",
   claim = "B_σ^dis decreases substantially from $fast to $slow ($where)",
   paper = "decreases substantially"},
}
