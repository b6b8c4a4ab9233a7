-- account/rules/orders.lua — the rules of the claims (account/claims/
-- orders.lua) that a reading of the paper once more found without a row
-- (issue 37 §2): how the curves are ordered in Q, the parts' independence
-- of the rate, nu_coll and tau_dur across Q*, and beta_eff across Q (the
-- P(theta) rules of its claims are in rules/angles.lua).
-- Called with the account's context c (claims.lua); returns the rules by
-- name, each a function of a claim's entry that adds its row (c.row).
return function(c)
  local K, Qs, a, analysis, bonferroni_z = c.K, c.Qs, c.a, c.analysis, c.bonferroni_z
  local fit_at, grid, judge_signs, leaving = c.fit_at, c.grid, c.judge_signs, c.leaving
  local need_precision, no_data, peek, phis, pm = c.need_precision, c.no_data, c.peek, c.phis, c.pm
  local points, ratio, read_point, row, sel = c.points, c.ratio, c.read_point, c.row, c.sel
  local slow, steady_only, fill, steady_or = c.slow, c.steady_only, c.fill, c.steady_or
  local unsteady = c.unsteady
  local too_wide = c.too_wide
  local R = {}

  -- a point's value of e.quantity and its error: a field, or {part, whole}
  -- for a ratio (e.absolute: its size)
  local function value_of(e)
    local q = e.quantity
    if type(q) ~= "table" then return function(p) return p[q], p.err[q] end end
    return function(p)
      local r, err = ratio(p[q[1]], p.err[q[1]], p[q[2]], p.err[q[2]])
      return e.absolute and math.abs(r) or r, err
    end
  end
  -- (v2 - v1) / its error, signed by the claim; NaN where either value or
  -- error is not a finite number, which judge_signs then counts as weak
  local function signed_z(value, lo, hi, sign)
    local v1, e1 = value(lo)
    local v2, e2 = value(hi)
    local sigma = math.sqrt(e1 ^ 2 + e2 ^ 2)
    if not (sigma > 0 and sigma < math.huge and v1 - v2 == v1 - v2) then return 0 / 0 end
    return sign * (v2 - v1) / sigma
  end

  -- At each phi with a crossover fit (B_p^el), the points pick(kept, Q*)
  -- chooses of its steady points (Q ascending): where it chose two or more,
  -- the change from the first to the last signed by the claim (zs) and
  -- each step between neighbours (steps); the phi it could not judge
  -- (short) and the points left out as not steady (left: at the phi with a
  -- fit, or with every_phi at every phi)
  local function ends_at_each_phi(value, sign, pick, every_phi)
    local r = {zs = {}, steps = {}, left = {}, short = {}}
    for _, phi in ipairs(phis) do
      local f = fit_at("Bp_el", phi)
      local chosen = {}
      if f or every_phi then
        local kept, left = steady_only(sel({phi = phi, rate = slow}, "Q"))
        if f then chosen = pick(kept, math.abs(f.p.Qstar)) end
        for _, x in ipairs(left) do r.left[#r.left + 1] = x end
      end
      if #chosen >= 2 then
        r.zs[#r.zs + 1] = {where = string.format("φ %g (Q %g→%g)", phi, chosen[1].Q, chosen[#chosen].Q),
                           z = signed_z(value, chosen[1], chosen[#chosen], sign)}
        for k = 2, #chosen do
          r.steps[#r.steps + 1] = {where = string.format("φ %g Q %g→%g", phi, chosen[k - 1].Q,
                                                         chosen[k].Q),
                                   z = signed_z(value, chosen[k - 1], chosen[k], sign)}
        end
      else
        r.short[#r.short + 1] = string.format("%g", phi)
      end
    end
    return r
  end

  -- The order of the curves in Q at every phi (e.sign +1: rising with Q,
  -- -1: falling), where the steady Q reach above 2 Q*(phi) (below Q* the
  -- paper has them flat): from the smallest to the largest steady Q, the
  -- change of the claimed sign by 2 sigma; any step between neighbouring
  -- steady Q the other way beyond Bonferroni's one-sided z over all the
  -- steps: disagree
  function R.sign_in_Q(e)
    local r = ends_at_each_phi(value_of(e), e.sign, function(kept, Qstar)
      return kept[#kept] and kept[#kept].Q > 2 * Qstar and kept or {}
    end, true)
    local v, text = judge_signs(r.zs, "each φ's change from its smallest to its largest steady Q "
                                      .. "of the claimed sign by 2σ", "φ")
    local ks, against = #r.steps > 0 and bonferroni_z(#r.steps, true) or K, {}
    for _, x in ipairs(r.steps) do
      if x.z < -ks then against[#against + 1] = string.format("%s (z %+.1f)", x.where, x.z) end
    end
    if #against > 0 then v = {"disagree", v[2]} end
    v[2] = v[2] .. string.format("; a step between neighbouring steady Q the other way beyond %.2fσ "
                                 .. "(Bonferroni for %d one-sided steps): disagree%s", ks, #r.steps,
                                 #against > 0 and "; at " .. table.concat(against, ", ") or "")
           .. (#r.short > 0 and "; φ whose steady Q do not reach 2 Q* (or without a crossover fit), "
                                .. "not judged: " .. table.concat(r.short, ", ") or "")
    row(e.id, e.claim, e.paper,
        #r.zs > 0 and "the change over its error, signed by the claim: " .. text
                  or "no φ with steady Q above 2 Q*",
        #r.zs == 0 and {"inconclusive", "no data"} or leaving(v, r.left), grid)
  end

  -- nu_coll (e.quantity) rising with Q above Q*: at each phi with a
  -- crossover fit (B_p^el), from its smallest to its largest steady Q above
  -- 2 Q*, upward by 2 sigma
  function R.rises_above_Qstar(e)
    local r = ends_at_each_phi(value_of(e), 1, function(kept, Qstar)
      local above = {}
      for _, p in ipairs(kept) do if p.Q > 2 * Qstar then above[#above + 1] = p end end
      return above
    end)
    local v, text = judge_signs(r.zs, "each φ's change from its smallest to its largest steady Q "
                                      .. "above 2 Q* upward by 2σ", "φ")
    if #r.zs < 2 and v[1] == "agree" then v[1] = "inconclusive" end
    v[2] = v[2] .. "; two φ or more to agree"
           .. (#r.short > 0 and "; φ without two steady Q above 2 Q* (or a crossover fit), not "
                                .. "judged: " .. table.concat(r.short, ", ") or "")
    row(e.id, e.claim, e.paper,
        #r.zs > 0 and "the change over its error: " .. text
                  or "no φ with two steady Q above 2 Q*",
        #r.zs == 0 and {"inconclusive", "no data"} or leaving(v, r.left), grid)
  end

  -- e.quantity (tau_dur) rising steadily as Q falls below Q* at e.select.phi:
  -- each step down in Q among the steady Q below Q* (B_p^el) upward by 2 sigma
  function R.rises_below_Qstar(e)
    local phi = analysis.nearest(phis, e.select.phi)
    local value, zs, left = value_of(e), {}, {}
    local f = fit_at("Bp_el", phi)
    local claim = fill(e.claim, {phi = phi})
    if not f then
      no_data(e.id, claim, e.paper, string.format("no crossover fit at φ %g", phi))
      return
    end
    do
      local below, unsteady_below = {}, {}
      for _, p in ipairs(sel({phi = phi, rate = slow}, "Q")) do
        if p.Q < math.abs(f.p.Qstar) then
          if unsteady({p}) then unsteady_below[#unsteady_below + 1] = p else below[#below + 1] = p end
        end
      end
      left = select(2, steady_only(unsteady_below))
      for k = 2, #below do  -- Q ascending: the smaller Q's value the larger
        zs[#zs + 1] = {where = string.format("Q %g→%g", below[k].Q, below[k - 1].Q),
                       z = signed_z(value, below[k], below[k - 1], 1)}
      end
    end
    if #zs == 0 then
      no_data(e.id, claim, e.paper, string.format("fewer than two steady Q below Q* at φ %g", phi))
      return
    end
    local v, text = judge_signs(zs, "each step down in Q below Q* upward by 2σ", "step")
    row(e.id, claim, e.paper, string.format("below Q* = %.3g, the change over its error: %s",
                                            math.abs(f.p.Qstar), text), leaving(v, left), grid)
  end

  -- The rate judged and a decade below agree in e.quantity at every (phi,
  -- Q) with both steady: |z| within Bonferroni's bound for them all at 1%,
  -- as the hard-core rows judge B_p and B_sigma; a combined 2 sigma above
  -- 10% of the value could not have seen a gap of that size
  function R.rates_agree(e)
    local value, tests, left = value_of(e), {}, {}
    for _, p1 in ipairs(analysis.select(points, {rate = slow})) do
      local p2 = peek(p1.phi, p1.Q, slow / 10)
      if p2 then
        read_point(p1)
        read_point(p2)
        if unsteady({p1, p2}) then left[#left + 1] = string.format("φ %g Q %g", p1.phi, p1.Q)
        else tests[#tests + 1] = {p1, p2} end
      end
    end
    if #tests == 0 then
      no_data(e.id, e.claim, e.paper, string.format("no point %sat both %g and %g",
                                                    #left > 0 and "steady " or "", slow, slow / 10))
      return
    end
    local k = bonferroni_z(#tests)
    local off, loose, worst = {}, {}, {z = 0}
    for _, t in ipairs(tests) do
      local v1, e1 = value(t[1])
      local v2, e2 = value(t[2])
      local sigma = math.sqrt(e1 ^ 2 + e2 ^ 2)
      local z, where = (v1 - v2) / sigma, string.format("φ %g Q %g", t[1].phi, t[1].Q)
      if math.abs(z) > math.abs(worst.z) then worst = {z = z, where = where} end
      if not (sigma > 0 and z == z) then  -- a value or error unknown: it cannot decide
        loose[#loose + 1] = where
      elseif math.abs(z) > k then off[#off + 1] = string.format("%s (z %+.1f)", where, z)
      elseif too_wide(sigma, v2) then loose[#loose + 1] = where end
    end
    row(e.id, e.claim, e.paper,
        string.format("at %d (φ, Q) with both rates steady, the largest |z| %.1f (%s)%s", #tests,
                      math.abs(worst.z), worst.where or "-",
                      #off > 0 and "; apart at " .. table.concat(off, ", ") or ""),
        leaving({#off > 0 and "disagree" or #loose > 0 and "inconclusive" or "agree",
                 string.format("|z| ≤ %.2f at each (Bonferroni for %d tests at 1%%); %s%s", k, #tests,
                               c.same_words, #loose > 0 and "; 2σ above 10% (or "
                               .. "unknown) at " .. #loose .. " of " .. #tests or "")}, left),
        string.format("%s, rates %g and %g", a.data, slow, slow / 10))
  end


  -- beta_eff of e.quantity at the smallest Q above that at the largest, over
  -- the same window (the three largest phi): the fall at least half the
  -- smaller exponent ("substantially") by 2 sigma; below that by 2 sigma:
  -- disagree; the points fitted steady
  function R.beta_falls(e)
    local q, lo = e.quantity, phis[math.max(1, #phis - 2)]
    local function beta(Q)
      local ok, fit = pcall(analysis.power_law, points, q, {Q = Q, lo = lo, rate = slow})
      if ok and #phis >= 3 then return fit.p.beta, fit.err.beta end
    end
    local b1, e1 = beta(Qs[1])
    local b2, e2 = beta(Qs[#Qs])
    if not (b1 and b2) then
      no_data(e.id, e.claim, e.paper, "no power-law fit over the largest φ at both ends of Q")
      return
    end
    local fitted = {}
    for _, p in ipairs(analysis.select(points, {rate = slow})) do
      if p.phi >= lo - 1e-9 and (p.Q == Qs[1] or p.Q == Qs[#Qs]) then
        read_point(p)
        fitted[#fitted + 1] = p
      end
    end
    local d, err = b1 - b2, math.sqrt(e1 ^ 2 + e2 ^ 2)
    local bound = 0.5 * math.min(b1, b2)
    if math.abs(d - bound) <= K * err then
      need_precision(K * err / math.max(math.abs(d - bound), 1e-300))
    end
    row(e.id, e.claim, e.paper,
        string.format("β_eff %s at Q %g, %s at Q %g, over φ ≥ %g: fall %s", pm(b1, e1), Qs[1],
                      pm(b2, e2), Qs[#Qs], lo, pm(d, err)),
        steady_or({d - K * err >= bound and "agree" or d + K * err < bound and "disagree"
                     or "inconclusive", string.format("the fall at least half the smaller exponent "
                     .. "('substantially'), %.2g, by 2σ; below it by 2σ: disagree (errors scaled "
                     .. "by sqrt(χ²/dof))", bound)}, fitted), grid)
  end
  return R
end
