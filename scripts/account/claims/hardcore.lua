-- account/claims/hardcore.lua — the claims and checks of the hard-core
-- limit, of the step and of the system's size, in the account's order:
-- data, each judged by the rule it names (account/rules/hardcore.lua). The
-- fields are listed in claims.lua.
return {
  -- a row for each (phi, Q) with both rungs
  {id = "hardcore", rule = "hard_core", rungs = "below",
   claim = "hard-core limit at φ $phi, Q = $Q: rates $fast and $slow agree", paper = "agree",
   where = "Sec. III A, Figs. 1 and 3 (open vs solid symbols)",
   words = "The observed absence of any dependence of the results on γ̇τ_e … indicates that our results are at sufficiently small γ̇τ_e to represent the hard-core limit."},
  {id = "hardcore", rule = "hard_core", rungs = "above", check = true,
   select = {Q = {"smallest", 50, "largest"}},
   claim = "hard-core limit at φ $phi, Q = $Q: rates $fast and $slow agree",
   paper = "(a premise, not a claim)",
   where = "beyond the paper (premise of Sec. II B: the rate judged is in the hard-core limit)",
   words = ""},
  {id = "dt", rule = "step_halved", check = true, select = {phi = 0.78, Q = 1},
   claim = "Δt and Δt/2 agree (φ $phi, Q $Q, dt $dt1 and $dt2)", paper = "agree",
   where = "Sec. II C",
   words = "We have tested that our heuristic formula satisfactorily gives results independent of further decreasing the time step."},
  {id = "dt", rule = "step_halved", check = true, select = {phi = 0.78, Q = 50},
   claim = "Δt and Δt/2 agree (φ $phi, Q $Q, dt $dt1 and $dt2)", paper = "agree",
   where = "Sec. II C",
   words = "We have tested that our heuristic formula satisfactorily gives results independent of further decreasing the time step."},
  {id = "dt", rule = "step_halved_judged", check = true, select = {phi = 0.78, Q = 50},
   claim = "Δt and Δt/2 agree at the rate judged (φ $phi, Q $Q, dt $dt1 and $dt2)", paper = "agree",
   where = "Sec. II C",
   words = "We have tested that our heuristic formula satisfactorily gives results independent of further decreasing the time step."},
  {id = "dt", rule = "step_halved_judged", check = true, select = {phi = 0.78, Q = 500},
   claim = "Δt and Δt/2 agree at the rate judged (φ $phi, Q $Q, dt $dt1 and $dt2)", paper = "agree",
   where = "Sec. II C",
   words = "We have tested that our heuristic formula satisfactorily gives results independent of further decreasing the time step."},
  {id = "N", rule = "finite_size", select = {phi = {0.78, 0.80}, Q = {1, 50}},
   claim = "no finite-size effect at N = 1024", paper = "N = 1024 suffices away from φ_J",
   where = "Sec. III (introduction)",
   words = "This allows us to work with the relatively small system size of N=1024 particles without incurring finite size effects"},
}
