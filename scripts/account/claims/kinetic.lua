-- account/claims/kinetic.lua — the claims of the kinetic fractions, in
-- the account's order: data, each judged by the rule it names
-- (account/rules/kinetic.lua). The fields are listed in claims.lua.
return {
  {id = "kin", rule = "kinetic_fraction", claim = "kinetic fraction of p at the smallest φ ($phi)",
   quantity = {"Bp_kin", "Bp"}, select = {phi = "smallest"}, paper = "≈ 10%", range = {0.07, 0.13},
   digits = 1, data = " ('roughly 10%' read as 7% to 13%)"},
  {id = "kin", rule = "kinetic_fraction", claim = "kinetic fraction of p near φ_J (ours $phi)",
   quantity = {"Bp_kin", "Bp"}, select = {phi = "largest"}, paper = "0.1% to 0.5% at 0.835",
   range = {0.001, 0.005}, log = true, digits = 2},
  {id = "kin", rule = "kinetic_fraction", claim = "|B_σ^kin|/B_σ near φ_J (ours $phi)",
   quantity = {"Bs_kin", "Bs"}, absolute = true, select = {phi = "largest"},
   paper = "0.05% to 0.1% at 0.835", range = {0.0005, 0.001}, log = true, digits = 3},
  {id = "kin", rule = "kinetic_eos", check = true, select = {phi = 1},
   claim = "kinetic fraction of p at large Q against the elastic binary hard-disk EOS (φ $phi)",
   allowance = 0.05, why = "5%: the EOS's accuracy, the shear's departure from equilibrium"},
  {id = "kin", rule = "kinetic_eos", check = true, select = {phi = 2},
   claim = "kinetic fraction of p at large Q against the elastic binary hard-disk EOS (φ $phi)",
   allowance = 0.05, why = "5%: the EOS's accuracy, the shear's departure from equilibrium"},
  {id = "kin", rule = "sign_in_phi", claim = "Bp_kin rises with φ at every Q (Fig. 3)",
   quantity = "Bp_kin", sign = 1, paper = "rises"},
  {id = "kin", rule = "sign_in_phi", claim = "Bs_kin falls with φ at every Q (Fig. 3)",
   quantity = "Bs_kin", sign = -1, paper = "falls"},
  {id = "kin", rule = "negative_at_top", claim = "B_σ^kin turns negative near φ_J",
   quantity = "Bs_kin", paper = "negative"},
  {id = "kin", rule = "kinetic_depends_on_Q", claim = "n T_g / p depends on Q",
   paper = "depends on Q, most at large φ"},
}
