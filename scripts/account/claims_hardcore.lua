-- account/claims_hardcore.lua — the account's rows (claims.lua) of the
-- hard-core limit (the rate judged against the rungs beside it) and of
-- the step (Delta t against Delta t / 2).
-- Called with the account's context c (claims.lua): the grid, its points
-- and what the rows are judged by; adds to c what later rows use.
return function(c)
  local K, Qs, a, analysis, bonferroni_words = c.K, c.Qs, c.a, c.analysis, c.bonferroni_words
  local bonferroni_z, cause, fast, fmt_rates = c.bonferroni_z, c.cause, c.fast, c.fmt_rates
  local need_precision, phis, pm, points, pt = c.need_precision, c.phis, c.pm, c.points, c.pt
  local reading, row, rows, sel, slope, slow = c.reading, c.row, c.rows, c.sel, c.slope, c.slow
  local steady_or, unsteady, z_of = c.steady_or, c.unsteady, c.z_of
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
  local function hardcore_row(phi, Q, r1, r2, check, k)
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
      if verdict ~= "disagree" and K * sigma > 0.1 * math.abs(p2[q]) then
        need_precision(K * sigma / (0.1 * math.abs(p2[q])))
        verdict, why[#why + 1] = "inconclusive", q .. "'s 2σ above 10%"
      end
      if verdict ~= "disagree" and #above >= 3 then
        local xs, ys, es = {}, {}, {}
        for r = 1, 3 do
          xs[r], ys[r], es[r] = math.log(above[r].rate), above[r][q], above[r].err[q]
        end
        local s, e = slope(xs, ys, es)
        local hidden = math.abs(z_of(above[1], above[2], q)) <= K
                       and math.abs(z_of(above[2], above[3], q)) <= K
        if hidden and math.abs(s) > K * e then
          verdict = "inconclusive"
          why[#why + 1] = string.format("%s drifts over rates %g, %g, %g (%.4g, %.4g, %.4g: slope "
                                        .. "in ln rate %s)", q, above[3].rate, above[2].rate,
                                        above[1].rate, ys[3], ys[2], ys[1], pm(s, e, 2))
        end
      end
    end
    local bad = unsteady({p1, p2})
    if bad then verdict, why[#why + 1] = "inconclusive", "not steady: " .. table.concat(bad, ", ") end
    row("hardcore", string.format("hard-core limit at φ %g, Q = %g: rates %g and %g agree", phi, Q,
                                  r1, r2), check and "(a premise, not a claim)" or "agree",
        table.concat(parts, ", "),
        {verdict, string.format("both steady, |z| ≤ %.2f (Bonferroni for the %s' tests at 1%%); "
                                .. "no hidden drift over three rungs by 2σ; 2σ ≤ 10%%",
                                k, check and "checks" or "rows")
                  .. (#why > 0 and ("; " .. table.concat(why, "; ")) or "")}, a.data)
    if check then rows[#rows].check = true end
  end
  do
    local claimed, checked = {}, {}
    for _, phi in ipairs(phis) do
      for _, Q in ipairs(Qs) do
        if pt(phi, Q, slow) and pt(phi, Q, slow / 10) then claimed[#claimed + 1] = {phi, Q} end
      end
      for _, Q in ipairs{Qs[1], 50, Qs[#Qs]} do
        if pt(phi, Q, fast) and pt(phi, Q, slow) then checked[#checked + 1] = {phi, Q} end
      end
    end
    reading.fresh()  -- the scan above read every point: no row's reading
    local k1 = #claimed > 0 and bonferroni_z(2 * #claimed) or K
    local k2 = #checked > 0 and bonferroni_z(2 * #checked) or K
    for _, c in ipairs(claimed) do hardcore_row(c[1], c[2], slow, slow / 10, false, k1) end
    for _, c in ipairs(checked) do hardcore_row(c[1], c[2], fast, slow, true, k2) end
  end
  local base_tag = a.tag ~= "none" and "grid-1e-4" or nil  -- the grid the Delta t check sits beside
  local function old(phi, Q, rate, tag)
    return sel({phi = phi, Q = Q, rate = rate, tag = tag or base_tag})[1]
  end
  -- Delta t against Delta t / 2: a check row, each of 4 quantities within
  -- Bonferroni's bound for 4 tests
  local function dt_row(p1, p2, claim, data)
    local parts, good = {}, true
    for _, q in ipairs{"Bp", "Bs", "Z", "tau_dur"} do
      local z = (p1[q] - p2[q]) / math.sqrt(p1.err[q] ^ 2 + p2.err[q] ^ 2)
      good = good and math.abs(z) <= bonferroni_z(4)
      parts[#parts + 1] = string.format("%s z = %+.1f", q, z)
    end
    row("dt", claim, "agree", table.concat(parts, ", "),
        steady_or({good and "agree" or "disagree", bonferroni_words(4) .. ", in each of 4 quantities"},
                  {p1, p2}), data)
    rows[#rows].check = true
  end
  for _, Q in ipairs{1, 50} do
    local phi = analysis.nearest(phis, 0.78)
    local p2 = sel({phi = phi, Q = Q, rate = 1e-4, tag = "dthalf"})[1]
    local p1 = old(phi, Q, 1e-4)
    if p1 and p2 then
      dt_row(p1, p2, string.format("Δt and Δt/2 agree (φ %g, Q %g, dt %g and %g)", phi, Q, p1.dt,
                                   p2.dt), a.data .. ", tag dthalf, rate 1e-4")
    end
  end

  -- Delta t against Delta t / 2 at the rate judged (issue 37 §5): the grid's
  -- accurate step against chains of their own at half of it (tag <tag>-dthalf)
  for _, Q in ipairs{50, 500} do
    local phi = analysis.nearest(phis, 0.78)
    local p1 = pt(phi, Q, slow)
    local p2
    for _, p in ipairs(points) do
      if p.tag == a.tag .. "-dthalf" and p.phi == phi and p.Q == Q
         and math.abs(p.rate - slow) <= 1e-9 * slow then
        p2 = p
      end
    end
    if p1 and p2 then
      dt_row(p1, p2, string.format("Δt and Δt/2 agree at the rate judged (φ %g, Q %g, dt %.3g and "
                                   .. "%.3g)", phi, Q, p1.dt, p2.dt),
             string.format("%s, tag %s-dthalf, rate %g", a.data, a.tag, slow))
    end
  end

  -- no finite-size effect at N = 1024: the part=finite points at N = 4096
  -- (tag N4096, the 1e-4 grid's protocol) against the grid's N = 1024
  do
    local parts, worst, n, loose, zs = {}, "agree", 0, false, {}
    for _, phi in ipairs{0.78, 0.80} do
      for _, Q in ipairs{1, 50} do
        local big, small = old(phi, Q, 1e-4, "N4096"), old(phi, Q, 1e-4)
        if big and small then
          n = n + 1
          for _, q in ipairs{"Bp", "Bs"} do
            local sigma = math.sqrt(big.err[q] ^ 2 + small.err[q] ^ 2)
            local z = (big[q] - small[q]) / sigma
            parts[#parts + 1] = string.format("φ %g Q %g %s z = %+.1f", phi, Q, q, z)
            zs[#zs + 1] = z
            if K * sigma > 0.1 * math.abs(small[q]) then loose = true end
          end
        end
      end
    end
    for _, z in ipairs(zs) do if math.abs(z) > bonferroni_z(#zs) then worst = "disagree" end end
    if worst == "agree" and loose then worst = "inconclusive" end
    row("N", "no finite-size effect at N = 1024", "N = 1024 suffices away from φ_J",
        n > 0 and table.concat(parts, "; ") or "no N = 4096 data (scripts/paper.lua part=finite)",
        n == 0 and {"inconclusive", "no data"}
          or {worst, bonferroni_words(#zs) .. ", in each; 2σ ≤ 10%"},
        a.data .. ", tag N4096 against N = 1024, rate 1e-4")
  end

  -- the older grid's evidence for causes A and C (1e-3, 4e-4, 1e-4: the
  -- untagged runs of part=reduced, tagged grid-1e-4 here), and its
  -- supplements at phi 0.78, Q = 500 (tag long) and near jamming (tag slow)
  local old_rates = {1e-4, 4e-4, 1e-3}
  do  -- cause C: how the kinetic fraction and mu at phi_top move with the rate
    local parts = {}
    for _, Q in ipairs{Qs[1], Qs[#Qs]} do
      local f, m = {}, {}
      for k = #old_rates, 1, -1 do
        local p = old(0.83, Q, old_rates[k])
        if p then
          f[#f + 1] = string.format("%.2f%%", 100 * p.Bp_kin / p.Bp)
          m[#m + 1] = string.format("%.3f", p.mu)
        end
      end
      if #f > 0 then
        parts[#parts + 1] = string.format("at Q = %g, B_p^kin/B_p %s and μ %s", Q,
                                          table.concat(f, " → "), table.concat(m, " → "))
      end
    end
    if #parts > 0 then
      cause("C").text = cause("C").text .. " The kinetic fraction and μ at φ 0.83 still move "
            .. "with the rate, from " .. fmt_rates(old_rates) .. ": " .. table.concat(parts, "; ")
            .. ": neither had reached its hard-core value at 1e-4."
    end
  end
  do
    local phi, Q = 0.78, 500
    local m4, l4 = old(phi, Q, 4e-4), old(phi, Q, 4e-4, "long")
    local m1, l1 = old(phi, Q, 1e-4), old(phi, Q, 1e-4, "long")
    if m4 and l4 and m1 and l1 then
      local z = (l4.Bp - l1.Bp) / math.sqrt(l4.err.Bp ^ 2 + l1.err.Bp ^ 2)
      local text = string.format(" The supplement (tag long, %d runs) sheared φ = %g, Q = %g "
        .. "for 16 strain at 4e-4 and at 1e-4, four times the 1e-4 grid's: B_p went from %s "
        .. "(grid) to %s at 4e-4 and from %s to %s at 1e-4, so the grid's runs had not "
        .. "relaxed; yet the two rates still disagree (z = %+.1f), B_p rising as the rate falls",
        l1.runs, phi, Q, pm(m4.Bp, m4.err.Bp, 4), pm(l4.Bp, l4.err.Bp, 4),
        pm(m1.Bp, m1.err.Bp, 4), pm(l1.Bp, l1.err.Bp, 4), z)
      local l3 = old(phi, Q, 3e-5, "long")
      if l3 then
        local z3 = (l1.Bp - l3.Bp) / math.sqrt(l1.err.Bp ^ 2 + l3.err.Bp ^ 2)
        text = text .. string.format("; taken on to 3e-5 (8 strain, %d runs), B_p is %s "
          .. "(z = %+.1f against 1e-4)", l3.runs, pm(l3.Bp, l3.err.Bp, 4), z3)
      end
      cause("A").text = cause("A").text .. text .. ". At Q = 500 run length is not the only "
        .. "cause: the rate 4e-4 is not in the hard-core limit there, even at φ = 0.78."
    end
    local agree, total = 0, 0
    for _, ph in ipairs{0.80, 0.82, 0.83} do
      for _, q in ipairs{0.1, 50} do
        local p1, p2 = old(ph, q, 1e-4, "slow"), old(ph, q, 3e-5, "slow")
        if p1 and p2 then
          total = total + 1
          local ok2 = true
          for _, x in ipairs{"Bp", "Bs"} do
            ok2 = ok2 and math.abs(p1[x] - p2[x]) <= K * math.sqrt(p1.err[x] ^ 2 + p2.err[x] ^ 2)
          end
          agree = agree + (ok2 and 1 or 0)
        end
      end
    end
    if total > 0 then
      cause("C").text = cause("C").text .. string.format(" The supplement (tag slow) took the "
        .. "ladder on to 3e-5 at φ ≥ 0.80, for Q = 0.1 and 50: there 1e-4 and 3e-5 agree within "
        .. "2σ in B_p and B_σ at %d of %d points.", agree, total)
    end
  end
  -- for the rows after these
  c.base_tag = base_tag
end
