-- account/causes.lua — the causes of the account's disagreements that
-- experiments found (claims.lua): A, B and C here, in words; the others
-- (D to J) the account adds from the data it reads, and A and C grow
-- there with the supplements' numbers.
local M = {}

-- Causes of disagreements, found by experiment: each names the experiment
-- (a committed script and its arguments) and what it measured.
local steady500 = "At Q = 500 the runs were still relaxing when they ended. Continuing "
  .. "a finished run's state at its own rate for two more windows of 2 strain "
  .. "(`bagnold run scripts/steady.lua phi=0.6 Q=500 rate=R runs=1,2`): at φ = 0.60 and rate "
  .. "1e-4, B_p went 1184 ± 24 (committed) → 921 ± 11 → 803 ± 8 and T_g fell 22% and "
  .. "13%; at rate 4e-4, 2441 ± 100 → 1348 ± 27 → 1026 ± 10. The same experiment at Q = 50 "
  .. "(φ = 0.60, three runs) holds B_p within 2σ (68.4 → 68.9 → 69.9). Nearly elastic disks "
  .. "(e = 0.9965) lose 0.7% of their energy per collision, each rung starts from the hotter "
  .. "state of the rung above, and the reduced grid gave Q ≥ 50 the shortest runs (4 strain "
  .. "at 1e-4) because they cost most per strain: the cause is run length. Near jamming the "
  .. "runs are steady (φ = 0.83: B_p 48554 → 46645 → 46853 at 1e-4, 21232 → 20311 → 20380 "
  .. "at 4e-4), and there the two rates disagree by a factor 2.3: at Q = 500 and φ = 0.83 "
  .. "the rate 4e-4 is not in the hard-core limit (B_p rises as the rate falls); whether 1e-4 "
  .. "is needs a slower rung. Q = 500 runs of some 30 strain at every φ (about 9 CPU-hours "
  .. "at N = 1024) were beyond this campaign; the supplement below tests one φ."
local bands = "At φ = 0.60 the flow forms density bands, and the runs at the faster rate "
  .. "were still changing. `bagnold run scripts/banding.lua phi=0.6 Q=1 strain=2` "
  .. "continues each run's final state at 1e-4 and bins the disks into 8 layers: the "
  .. "layers' area fractions differ by 18%, 25% and 19% of their mean (the same script at "
  .. "φ = 0.80: 3.6%, 3.3%, 2.4%), their mean velocity leaves the linear profile by 2.3%, "
  .. "2.1% and 5.2% of rate L/2 (φ = 0.80: 0.7-1.1%), and B_p^kin differs from seed to seed, "
  .. "0.67, 0.78 and 1.16 (φ = 0.80: 2.47, 2.49, 2.34), as the reference warns. "
  .. "`bagnold run scripts/steady.lua phi=0.6 Q=1 rate=4e-4 runs=1,2,3 strain=4` continues "
  .. "the 4e-4 rung: B_p falls from 5.9, 4.8 and 5.0 (committed) to 3.4, 3.2 and 3.7 after 8 "
  .. "more strain, so the rung above the slowest was not yet steady, and the rates' "
  .. "disagreement at φ = 0.60 and small Q is run length in a banding flow, not the rate. "
  .. "The kinetic fraction and δp/p at φ = 0.60 inherit the bands' seed-to-seed spread."
local jam = "Near jamming, φ = 0.83, the rate 4e-4 is not in the hard-core limit: "
  .. "the ratio of B_p at 4e-4 to B_p at 1e-4 is 0.55 to 0.67 at every Q (figure "
  .. "hardcore_p_Q), and B rises as the rate falls, the soft-core side of Bagnold scaling. "
  .. "The 1e-4 runs there are steady (cause A's experiment at Q = 500). The reference itself "
  .. "needed 1e-6 at φ = 0.835; whether 1e-4 is hard-core at φ = 0.83 needs a slower rung."
local anisotropy = "(σ_dev - σ)/σ follows from δp/p and μ by the reference's own identity "
  .. "(its Appendix), sqrt[((δp/p)/μ)^2 + 1] - 1: in every run below the two agree to 4 "
  .. "digits, so the row is about δp/p. `bagnold run -j 2 scripts/anisotropy.lua phi=0.6 "
  .. "Q=2` shears three fresh chains with the campaign's protocol, continues the 1e-4 rung "
  .. "8 strain more, then runs a rung at 3e-5. One seed's δp/p stays at 0.21-0.24 through "
  .. "all three stages, the others' at 0.09-0.17 (errors 0.015-0.03), so (σ_dev - σ)/σ is "
  .. "9-15% for one seed and 1.7-4.8% for the two others: neither run "
  .. "length nor the rate moves a seed's value beyond its error. The three seeds' layers "
  .. "have the same density contrast (0.14 of 8 layers, 2 strain at 3e-5). At φ = 0.80 the "
  .. "same script gives (σ_dev - σ)/σ at most 0.25% and a contrast of 0.02-0.04 for every "
  .. "seed. At φ = 0.60 the anisotropy thus differs from state to state by more than its "
  .. "error (the committed runs above, and one of the experiment's three chains, lie well "
  .. "above the paper's 2%; two of its chains near it), in a flow that bands (B); what "
  .. "selects a state's anisotropy is not established (not the bands' contrast along the "
  .. "gradient)."
-- Each cause holds at the rates its experiment measured (at: nil for any
-- rate); a row judged at another rate gets no cause from it.
local causes = {{label = "A", text = steady500, at = {1e-4, 4e-4}},
                {label = "B", text = bands, at = {1e-4, 4e-4}}, {label = "C", text = jam, at = {1e-4}}}
-- which cause a row's claim is about, by the claim's words
function M.label_of(r)
  if r.claim:find("∝ rate", 1, true) then return "H" end
  if r.claim:find("^q of %S+ rises") then return "I" end
  if r.claim:find("the free fit as the φ window shrinks", 1, true) then return "J" end
  if r.claim:find("Q = 500", 1, true) or r.claim:find("at large Q", 1, true) then
    return "A"
  end
  if r.claim:find("kinetic fraction of p at the smallest φ", 1, true) then return "G" end
  if r.claim:find("φ 0.6,", 1, true) or r.claim:find("smallest φ (0.6)", 1, true)
     or r.claim:find("small φ (0.6)", 1, true) then
    return "B"
  end
  if r.claim:find("φ 0.83,", 1, true) or r.claim:find("near φ_J", 1, true) then
    return "C"
  end
  if r.claim:find("τ_dur rises", 1, true) then
    return "D"
  end
  if r.claim:find("Q* at φ = 0.78", 1, true) or r.claim:find("Q* from B_p^el", 1, true) then
    return "E"
  end
  if r.claim:find("(σ_dev - σ)/σ", 1, true) then return "F" end
end
function M.cause(label)
  for _, c in ipairs(causes) do if c.label == label then return c end end
end
function M.of(r, slow)
  local label = M.label_of(r)
  for _, c in ipairs(causes) do
    if c.label == label then
      if not c.at then return label end
      for _, rate in ipairs(c.at) do if math.abs(rate - slow) <= 1e-9 * slow then return label end end
    end
  end
end

M.list, M.anisotropy = causes, anisotropy
return M
