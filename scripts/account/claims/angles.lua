-- account/claims/angles.lua — the claims of the collision angles P(theta)
-- at phi 0.78, the paper's two limits (Fig. 10a, f), in the account's
-- order: data, each judged by the rule it names (account/rules/angles.lua).
-- The fields are listed in claims.lua.
return {
  -- collision angles
  {id = "theta", rule = "angles_cos", claim = "P(θ) ∝ |cos θ| at Q = $Q (φ $phi)",
   select = {phi = 0.78}, paper = "C|cos θ|",
   where = "Sec. III C, Fig. 10a",
   words = "For the weakly inelastic case of Q=500≫Q* in Fig. 10a, we see that P(θ)∼|cos θ|"},
  {id = "theta", rule = "angles_peak", claim = "peaks of P(θ) at ±90° at Q = $Q",
   select = {phi = 0.78}, paper = "±90°",
   where = "Sec. III C, Fig. 10f",
   words = "for the strongly inelastic case of Q=0.1≪Q* in Fig. 10f, we see that P(θ) has sharp peaks at θ=±90°"},
}
