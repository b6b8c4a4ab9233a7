-- account/rules/hardcore.lua — the rules of the claims (account/claims/
-- hardcore.lua) of the hard-core limit (the rate judged against the rungs
-- beside it), of the step (Delta t against Delta t / 2) and of the system's
-- size.
-- Called with the account's context c (claims.lua); returns the rules by
-- name, each a function of a claim's entry that adds its row (c.row), and
-- adds to c what later rules use.
return function(c)
  local K, Qs, a, analysis, bonferroni_words = c.K, c.Qs, c.a, c.analysis, c.bonferroni_words
  local bonferroni_z, fast, fill = c.bonferroni_z, c.fast, c.fill
  local no_data, phis, pm, points, pt = c.no_data, c.phis, c.pm, c.points, c.pt
  local reading, row, sel, slope, slow = c.reading, c.row, c.sel, c.slope, c.slow
  local steady_or, unsteady, z_of = c.steady_or, c.unsteady, c.z_of
  local too_wide = c.too_wide
  local R = {}
  -- The hard-core limit. The paper's claim is that its 1e-5 results do not
  -- move at 1e-6 (it shows both at phi = 0.60 and 0.835, Figs. 1-4, and says
  -- rates down to 1e-6 are hard-core): those rows are claims, at every phi
  -- and Q with both rungs (0.78 too). The rung above against the rate judged
  -- (1e-4 against 1e-5) is no claim of the paper but the premise of
  -- comparing with it at our rate: a check of the campaign, kept apart from
  -- the tally, at a small, a middle and the largest Q. protocol.hardcore's
  -- rule is the judge (both rungs steady, |z| <= 2 in B_p and B_sigma), and
  -- two things it only warns about make a row inconclusive: a hidden drift,
  -- the last three rungs each within 2 sigma of the next yet together a
  -- slope in ln(rate) beyond 2 sigma (near phi_J the soft-core side of
  -- Bagnold scaling; a first step beyond its errors is a ladder still
  -- converging, and the rows' own z judges its last step), and a combined
  -- error above 10% of the value, too wide to see a soft-core gap of that size.
  -- Each row makes two tests (B_p, B_sigma) and a family of rows (the
  -- claims, the checks) some 40 or more: each |z| is judged against
  -- Bonferroni's bound for the family's tests together at 1% (|z| <= 2 in
  -- each would fail about two rows by chance), k.
  local function hardcore_row(e, phi, Q, r1, r2, check, k)
    local p1, p2 = pt(phi, Q, r1), pt(phi, Q, r2)
    if not (p1 and p2) then return end
    local ladder = sel({phi = phi, Q = Q}, "rate")  -- slowest first
    local above = {}
    for _, p in ipairs(ladder) do if p.rate >= r2 * (1 - 1e-9) then above[#above + 1] = p end end
    local parts, verdict, why = {}, "agree", {}
    for _, q in ipairs{"Bp", "Bs"} do
      local sigma = math.sqrt(p1.err[q] ^ 2 + p2.err[q] ^ 2)
      local z = z_of(p1, p2, q)
      parts[#parts + 1] = string.format("%s %.4g / %.4g (z = %+.1f)", q, p1[q], p2[q], z)
      if math.abs(z) > k then verdict = "disagree" end
      if verdict ~= "disagree" and too_wide(sigma, p2[q]) then
        verdict, why[#why + 1] = "inconclusive", q .. "'s 2σ above 10%"
      end
      if verdict ~= "disagree" and #above >= 3 then
        local xs, ys, es = {}, {}, {}
        for r = 1, 3 do
          xs[r], ys[r], es[r] = math.log(above[r].rate), above[r][q], above[r].err[q]
        end
        local s, se = slope(xs, ys, es)
        local hidden = math.abs(z_of(above[1], above[2], q)) <= K
                       and math.abs(z_of(above[2], above[3], q)) <= K
        if hidden and math.abs(s) > K * se then
          verdict = "inconclusive"
          why[#why + 1] = string.format("%s drifts over rates %g, %g, %g (%.4g, %.4g, %.4g: slope "
                                        .. "in ln rate %s)", q, above[3].rate, above[2].rate,
                                        above[1].rate, ys[3], ys[2], ys[1], pm(s, se, 2))
        end
      end
    end
    local bad = unsteady({p1, p2})
    if bad then verdict, why[#why + 1] = "inconclusive", "not steady: " .. table.concat(bad, ", ") end
    row(e.id, fill(e.claim, {phi = phi, Q = Q, fast = r1, slow = r2}), e.paper,
        table.concat(parts, ", "),
        {verdict, string.format("both steady, |z| ≤ %.2f (Bonferroni for the %s' tests at 1%%); "
                                .. "no hidden drift over three rungs by 2σ; %s",
                                k, check and "checks" or "rows", c.same_words)
                  .. (#why > 0 and ("; " .. table.concat(why, "; ")) or "")}, a.data)
  end
  -- one row a (phi, Q) with both rungs: the rate judged against a decade
  -- below (e.rungs "below", the paper's claims) or the rung above against
  -- the rate judged (e.rungs "above", checks), at every Q or those of
  -- e.select.Q (a value, "smallest" or "largest"), the family's tests
  -- together at 1%
  function R.hard_core(e)
    local r1, r2 = slow, slow / 10
    if e.rungs == "above" then r1, r2 = fast, slow end
    local at = Qs
    if e.select and e.select.Q then
      at = {}
      for k, v in ipairs(e.select.Q) do
        at[k] = v == "smallest" and Qs[1] or v == "largest" and Qs[#Qs] or v
      end
    end
    local list = {}
    for _, phi in ipairs(phis) do
      for _, Q in ipairs(at) do
        if pt(phi, Q, r1) and pt(phi, Q, r2) then list[#list + 1] = {phi, Q} end
      end
    end
    reading.fresh()  -- the scan above read every point: no row's reading
    local k = #list > 0 and bonferroni_z(2 * #list) or K
    for _, x in ipairs(list) do hardcore_row(e, x[1], x[2], r1, r2, e.check, k) end
  end
  local base_tag = a.tag ~= "none" and "grid-1e-4" or nil  -- the grid the Delta t check sits beside
  local function old(phi, Q, rate, tag)
    return sel({phi = phi, Q = Q, rate = rate, tag = tag or base_tag})[1]
  end
  -- Delta t against Delta t / 2: a check row, each of 4 quantities within
  -- Bonferroni's bound for 4 tests
  local function dt_row(e, p1, p2, claim, data)
    local parts, good = {}, true
    for _, q in ipairs{"Bp", "Bs", "Z", "tau_dur"} do
      local z = (p1[q] - p2[q]) / math.sqrt(p1.err[q] ^ 2 + p2.err[q] ^ 2)
      good = good and math.abs(z) <= bonferroni_z(4)
      parts[#parts + 1] = string.format("%s z = %+.1f", q, z)
    end
    row(e.id, claim, e.paper, table.concat(parts, ", "),
        steady_or({good and "agree" or "disagree", bonferroni_words(4) .. ", in each of 4 quantities"},
                  {p1, p2}), data)
  end
  -- at 1e-4, the older grid against runs at half its step (tag dthalf)
  function R.step_halved(e)
    local phi = analysis.nearest(phis, e.select.phi)
    local p2 = sel({phi = phi, Q = e.select.Q, rate = 1e-4, tag = "dthalf"})[1]
    local p1 = old(phi, e.select.Q, 1e-4)
    if p1 and p2 then
      dt_row(e, p1, p2, fill(e.claim, {phi = phi, Q = e.select.Q, dt1 = p1.dt, dt2 = p2.dt}),
             a.data .. ", tag dthalf, rate 1e-4")
    else
      no_data(e.id, fill(e.claim, {phi = phi, Q = e.select.Q, dt1 = "…", dt2 = "…"}), e.paper,
              "needs the runs at rate 1e-4 of the older grid and of tag dthalf")
    end
  end

  -- Delta t against Delta t / 2 at the rate judged (issue 37 §5): the grid's
  -- accurate step against chains of their own at half of it (tag <tag>-dthalf)
  function R.step_halved_judged(e)
    if a.tag == "none" then return end  -- the untagged grid's check is step_halved's, above
    local phi, Q = analysis.nearest(phis, e.select.phi), e.select.Q
    local p1 = pt(phi, Q, slow)
    local p2
    for _, p in ipairs(points) do
      if p.tag == a.tag .. "-dthalf" and p.phi == phi and p.Q == Q
         and math.abs(p.rate - slow) <= 1e-9 * slow then
        p2 = p
      end
    end
    if p1 and p2 then
      dt_row(e, p1, p2, fill(e.claim, {phi = phi, Q = Q, dt1 = string.format("%.3g", p1.dt),
                                       dt2 = string.format("%.3g", p2.dt)}),
             string.format("%s, tag %s-dthalf, rate %g", a.data, a.tag, slow))
    else
      no_data(e.id, fill(e.claim, {phi = phi, Q = Q, dt1 = "…", dt2 = "…"}), e.paper,
              string.format("needs the grid's runs and tag %s-dthalf's at rate %g", a.tag, slow))
    end
  end

  -- no finite-size effect at N = 1024: the part=finite points at N = 4096
  -- (tag N4096, the 1e-4 grid's protocol) against the grid's N = 1024
  function R.finite_size(e)
    local parts, worst, n, loose, zs = {}, "agree", 0, false, {}
    for _, phi in ipairs(e.select.phi) do
      for _, Q in ipairs(e.select.Q) do
        local big, small = old(phi, Q, 1e-4, "N4096"), old(phi, Q, 1e-4)
        if big and small then
          n = n + 1
          for _, q in ipairs{"Bp", "Bs"} do
            local sigma = math.sqrt(big.err[q] ^ 2 + small.err[q] ^ 2)
            local z = (big[q] - small[q]) / sigma
            parts[#parts + 1] = string.format("φ %g Q %g %s z = %+.1f", phi, Q, q, z)
            zs[#zs + 1] = z
            if too_wide(sigma, small[q]) then loose = true end
          end
        end
      end
    end
    for _, z in ipairs(zs) do if math.abs(z) > bonferroni_z(#zs) then worst = "disagree" end end
    if worst == "agree" and loose then worst = "inconclusive" end
    row(e.id, e.claim, e.paper,
        n > 0 and table.concat(parts, "; ") or "no N = 4096 data (scripts/paper.lua part=finite)",
        n == 0 and {"inconclusive", "no data"}
          or {worst, bonferroni_words(#zs) .. ", in each; " .. c.same_words},
        a.data .. ", tag N4096 against N = 1024, rate 1e-4")
  end

  -- for the rules after these, and the causes (account/experiments.lua)
  c.base_tag, c.old = base_tag, old
  return R
end
