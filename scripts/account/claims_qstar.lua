-- account/claims_qstar.lua — the account's rows (claims.lua) of the
-- contact law (e(Q), Q_d, the contact duration: exact) and of Q* and its
-- divergence: the crossover fits, x and Q0, the three estimates of Q*.
-- Called with the account's context c (claims.lua): the grid, its points
-- and what the rows are judged by; adds to c what later rows use.
return function(c)
  local K, Qs, a, analysis, bagnold = c.K, c.Qs, c.a, c.analysis, c.bagnold
  local bonferroni_words, bonferroni_z, grid = c.bonferroni_words, c.bonferroni_z, c.grid
  local judge, judge_range, leaving = c.judge, c.judge_range, c.leaving
  local need_precision, no_data, phi_top, phis = c.need_precision, c.no_data, c.phi_top, c.phis
  local pm, points, pt, ratio, read_fits = c.pm, c.points, c.pt, c.ratio, c.read_fits
  local read_point, row, rows, rule, sel = c.read_point, c.row, c.rows, c.rule, c.sel
  local sign_at_each_Q, slope, slow = c.sign_at_each_Q, c.slope, c.slow
  local steady_only, steady_or = c.steady_only, c.steady_or
  -- e(Q) and the contact duration: exact, from the contact law
  for _, c in ipairs{{0.5, 0}, {2, 0.3970}, {10, 0.8373}, {500, 0.9965}} do
    local e = bagnold.collide{pair = "ss", Q = c[1]}.e_exact
    row("e", string.format("e of two small disks at Q = %g", c[1]), string.format("%.4f", c[2]),
        string.format("%.4f (exact)", e),
        judge{ours = e, err = 0, paper = c[2], allowance = 5e-5, why = "the paper's 4 digits"},
        "contact law")
  end
  local Qd = 0.5 * math.sqrt(4 / math.pi)
  row("e", "e = 0 below Q_d", "Q_d = 0.564", string.format("Q_d = %.4f", Qd),
      judge{ours = Qd, err = 0, paper = 0.564, allowance = 5e-4, why = "the paper's 3 digits"},
      "contact law")
  local sb = bagnold.collide{pair = "sb", Q = 500}
  row("tau", "small-big contact duration at large Q", "3.84 τ_e",
      string.format("%.3f (exact), %.3f (simulated)", sb.duration_exact, sb.duration),
      judge{ours = sb.duration_exact, err = 0, paper = 3.84, allowance = 0.005,
            why = "the paper's 3 digits"}, "contact law, Q = 500")

  -- Q* and its divergence
  -- The crossovers are fitted to steady points only; one that did not
  -- locate its Q* (analysis.located) is left out, and named. The figures
  -- draw the same fits (analysis.crossovers).
  local fits, beyond = {}, {}
  for _, q in ipairs{"Bp_el", "Bs_el", "Bp_kin"} do
    local unlocated
    fits[q], unlocated = analysis.crossovers(points, q, {rate = slow})
    for _, f in ipairs(unlocated) do
      beyond[#beyond + 1] = string.format("%s at φ %g (Q* %s)", q, f.phi,
                                          pm(math.abs(f.p.Qstar), f.err.Qstar))
    end
  end
  local beyond_text = #beyond > 0 and ("; fits whose Q* lies outside the Q sampled or is "
                                       .. "smaller than its error, left out: "
                                       .. table.concat(beyond, ", ")) or ""
  local function fit_at(q, phi)
    for _, f in ipairs(fits[q]) do if math.abs(f.phi - phi) < 1e-9 then return f end end
  end
  local f78 = fit_at("Bp_el", analysis.nearest(phis, 0.78))
  read_fits{f78 or {phi = analysis.nearest(phis, 0.78)}}
  if f78 then
    row("Qstar", "Q* at φ = 0.78 (from B_p^el)", "≈ 7.35",
        pm(math.abs(f78.p.Qstar), f78.err.Qstar)
          .. string.format(" (χ²/dof %.2g)", f78.chi2_dof),
        judge{ours = math.abs(f78.p.Qstar), err = f78.err.Qstar, paper = 7.35,
              allowance = 0.05, why = "the paper's 3 digits", resolution = 0.25 * 7.35},
        grid .. " (steady points; error scaled by sqrt(χ²/dof); resolution: a quarter of Q*)")
  else
    no_data("Qstar", "Q* at φ = 0.78 (from B_p^el)", "≈ 7.35",
            "no crossover fit at φ 0.78 (it needs 5 steady values of Q at the rate judged)")
  end
  local ok, fixed = pcall(analysis.qstar, fits.Bp_el, {phiJ = analysis.phiJ})
  read_fits(fits.Bp_el)
  if ok then
    row("Qstar_fit", "Q*(φ) = Q0 + c(φ_J - φ)^-x, φ_J = 0.84335 fixed: x", "1.65 ± 0.02",
        pm(fixed.p.x, fixed.err.x),
        judge{ours = fixed.p.x, err = fixed.err.x, paper = 1.65, paper_err = 0.02,
              resolution = 1.65},
        grid .. string.format(", %d φ, χ²/dof %.2g (judged at 2σ of the two errors combined; a "
                              .. "resolution of a few of the paper's errors would need Q* to "
                              .. "about 1%%, which no campaign here reaches, so the resolution is "
                              .. "the value itself: a 2σ that cannot tell x from 0 decides "
                              .. "nothing)%s", #fits.Bp_el, fixed.chi2_dof, beyond_text))
    read_fits(fits.Bp_el)
    row("Qstar_fit", "the same fit: Q0", "1.89 ± 0.06", pm(fixed.p.Q0, fixed.err.Q0),
        judge{ours = fixed.p.Q0, err = fixed.err.Q0, paper = 1.89, paper_err = 0.06,
              resolution = 1.89},
        grid .. " (judged at 2σ, its resolution its value, as x's)")
    -- the paper's central claim: Q* diverges at phi_J
    read_fits(fits.Bp_el)
    row("Qstar_fit", "Q* diverges as φ → φ_J: x > 0", "x = 1.65 ± 0.02", pm(fixed.p.x, fixed.err.x),
        {fixed.p.x > K * fixed.err.x and "agree" or fixed.p.x < -K * fixed.err.x and "disagree"
           or "inconclusive", "x above zero by 2σ; below zero by 2σ: disagree"},
        grid .. string.format(", the fit above (φ_J fixed), %d φ", #fits.Bp_el))
  else
    row("Qstar_fit", "Q*(φ) fit with φ_J fixed", "x = 1.65, Q0 = 1.89", "fit failed: " .. tostring(fixed),
        {"inconclusive", "the fit failed"}, grid)
    row("Qstar_fit", "Q* diverges as φ → φ_J: x > 0", "x = 1.65 ± 0.02", "fit failed",
        {"inconclusive", "the fit failed"}, grid)
  end
  -- The free fit has four parameters, judged at 2 sigma as the fixed one is;
  -- on few values of phi its errors are wide, and the row shows them.
  local okf, free = pcall(analysis.qstar, fits.Bp_el)
  if okf then
    for _, c in ipairs{{"phiJ", "φ_J", 0.8425, 0.0010, 4}, {"x", "x", 1.59, 0.07, 3},
                       {"Q0", "Q0", 1.8, 0.1, 3}} do
      read_fits(fits.Bp_el)
      row("Qstar_fit", "the fit with φ_J free: " .. c[2], string.format("%g ± %g", c[3], c[4]),
          pm(free.p[c[1]], free.err[c[1]], c[5]),
          judge{ours = free.p[c[1]], err = free.err[c[1]], paper = c[3], paper_err = c[4],
                resolution = c[1] == "phiJ" and c[3] - phi_top or c[3]},
          grid .. string.format(", %d φ, 4 parameters, χ²/dof %.2g (judged at 2σ, as the fit "
                                .. "with φ_J fixed; resolution: for x and Q0 their values, for "
                                .. "φ_J its distance beyond our densest φ)", #fits.Bp_el,
                                free.chi2_dof))
    end
  else
    row("Qstar_fit", "the fit with φ_J free", "φ_J = 0.8425, x = 1.59", "fit failed: " .. tostring(free),
        {"inconclusive", "the fit failed"}, grid)
  end
  -- the free fit as the phi window shrinks from below
  do
    local parts = {}
    for drop = 0, 2 do
      local list = {}
      for k, f in ipairs(fits.Bp_el) do if k > drop then list[#list + 1] = f end end
      local okw, w = pcall(analysis.qstar, list)
      if okw and #list >= 5 then
        parts[#parts + 1] = string.format("φ ≥ %g: φ_J %s, x %s", list[1].phi,
                                          pm(w.p.phiJ, w.err.phiJ, 4), pm(w.p.x, w.err.x))
      end
    end
    row("Qstar_fit", "the free fit as the φ window shrinks", "stable (φ_J 0.8425 ± 0.0010)",
        #parts > 0 and table.concat(parts, "; ") or "no fit",
        {"inconclusive", string.format("four parameters on %d points or fewer: the free fit "
                                       .. "cannot decide (above)", #fits.Bp_el)},
        grid)
  end
  -- The three estimates of Q*, phi by phi: at how many of the phi with all
  -- three they agree pairwise within 2 sigma, with each fit's errors (scaled
  -- by sqrt(chi2/dof) where the fit is worse than its errors, by the fit).
  -- The crossover form misfits (chi2/dof up to 20), so a Q* moves with the
  -- points that enter by more than its error says (cause E). Its systematic
  -- allowance: how far Q* moves when the largest steady Q at that phi is left
  -- out of the fit (0 where that fit does not locate its Q*).
  local misfit = {}
  local function misfit_of(q, phi)
    local key = q .. "|" .. phi
    if misfit[key] == nil then
      local f = fit_at(q, phi)
      local steady_pts = analysis.steady(sel({phi = phi, rate = slow}, "Q"))
      local fewer = {}
      for k = 1, #steady_pts - 1 do fewer[k] = steady_pts[k] end
      local g = analysis.crossover(fewer, q, {phi = phi, rate = slow})[1]
      misfit[key] = (f and g and analysis.located(g, fewer))
                    and math.abs(math.abs(f.p.Qstar) - math.abs(g.p.Qstar)) or 0
    end
    return misfit[key]
  end
  -- A pair whose tolerance exceeds a quarter of the smaller Q* (the Q* row's
  -- resolution) could not have failed: it counts as loose.
  local function three_agree()
    local parts, agree, n, loose = {}, 0, 0, 0
    local tested = 0  -- phi with all three fits: 3 pairwise tests each, Bonferroni over them all
    for _, phi in ipairs(phis) do
      if fit_at("Bp_el", phi) and fit_at("Bs_el", phi) and fit_at("Bp_kin", phi) then
        tested = tested + 1
      end
    end
    local k = tested > 0 and bonferroni_z(3 * tested) or K
    for _, phi in ipairs(phis) do
      local e = {}
      for _, q in ipairs{"Bp_el", "Bs_el", "Bp_kin"} do
        local f = fit_at(q, phi)
        e[#e + 1] = f and {math.abs(f.p.Qstar), f.err.Qstar, misfit_of(q, phi)} or nil
      end
      if #e == 3 then
        n = n + 1
        local good, wide = true, false
        for i = 1, 3 do
          for j = i + 1, 3 do
            local tol = k * math.sqrt(e[i][2] ^ 2 + e[j][2] ^ 2) + math.sqrt(e[i][3] ^ 2 + e[j][3] ^ 2)
            good = good and math.abs(e[i][1] - e[j][1]) <= tol
            wide = wide or tol > 0.25 * math.min(e[i][1], e[j][1])
          end
        end
        agree = agree + (good and 1 or 0)
        if good and wide then loose = loose + 1 end
        parts[#parts + 1] = string.format("φ %g: %.3g, %.3g, %.3g ± %.2g, %.2g, %.2g (misfit %.2g, "
                                          .. "%.2g, %.2g)%s", phi, e[1][1], e[2][1], e[3][1],
                                          e[1][2], e[2][2], e[3][2], e[1][3], e[2][3], e[3][3],
                                          good and (wide and ", too wide to fail" or "")
                                            or ", apart")
      end
    end
    return agree, n, parts, k, loose
  end
  do
    local agree, n, parts, k, loose = three_agree()
    for _, q in ipairs{"Bp_el", "Bs_el", "Bp_kin"} do read_fits(fits[q]) end
    row("Qstar_three", "Q* from B_p^el, B_σ^el and B_p^kin agree", "agree",
        n == 0 and "no φ with all three fits"
               or string.format("within %.2fσ at %d of %d φ (%s)", k, agree, n, table.concat(parts, "; ")),
        n == 0 and {"inconclusive", "no data"}
          or {agree < n and "disagree" or loose > 0 and "inconclusive" or "agree",
              string.format("each pair within %.2fσ at every φ (Bonferroni for %d tests at 1%%), "
                            .. "errors scaled by sqrt(χ²/dof), + the form's misfit: how far each Q* "
                            .. "moves when its largest steady Q is left out, in quadrature; a "
                            .. "tolerance above a quarter of the smaller Q* could not have failed",
                            k, 3 * n)},
        grid .. beyond_text)
  end
  do  -- q, the large-Q exponent: the claim is a trend, q rising as phi nears
    -- phi_J from 1.1 to 1.5 for the pressure's parts and from 0.6 to 1.0 for
    -- B_sigma^el over 0.60 to 0.835. Judged three ways, each of which can
    -- fail: q at the smallest and at the largest phi fitted against the
    -- paper's value there, within 2 sigma + Q_RES (its one decimal read as
    -- +- 0.1), and the line through each phi's q rising by 2 sigma. All three
    -- agree: agree; any disagrees (an end off, or the slope below zero by
    -- 2 sigma): disagree; else inconclusive.
    local Q_RES = 0.1
    for _, c in ipairs{{"Bp_el", 1.1, 1.5}, {"Bp_kin", 1.1, 1.5}, {"Bs_el", 0.6, 1.0}} do
      local xs, ys, es, list = {}, {}, {}, {}
      for _, f in ipairs(fits[c[1]]) do
        xs[#xs + 1], ys[#ys + 1], es[#es + 1] = f.phi, f.p.q, f.err.q
        list[#list + 1] = string.format("%.2f ± %.2g at φ %g", f.p.q, f.err.q, f.phi)
      end
      local claim = "q of " .. c[1] .. " rises as φ → φ_J"
      read_fits(fits[c[1]])
      local paper = string.format("%.1f to %.1f over φ 0.60 to 0.835", c[2], c[3])
      if #xs >= 3 then
        local s, e = slope(xs, ys, es)
        -- the ends: the paper's value at our smallest and largest phi, on its
        -- line from 0.60 to 0.835
        local function paper_at(phi) return c[2] + (c[3] - c[2]) * (phi - 0.60) / (0.835 - 0.60) end
        local lo = judge{ours = ys[1], err = es[1], paper = paper_at(xs[1]), allowance = Q_RES,
                         why = "the paper's one decimal"}
        local hi = judge{ours = ys[#ys], err = es[#es], paper = paper_at(xs[#xs]),
                         allowance = Q_RES, why = "the paper's one decimal"}
        local rising = s > K * e and "agree" or s < -K * e and "disagree" or "inconclusive"
        if rising == "inconclusive" and s ~= 0 then need_precision(K * e / math.abs(s)) end
        local parts = {lo[1], hi[1], rising}
        local verdict = "agree"
        for _, v in ipairs(parts) do
          if v == "disagree" then verdict = "disagree"
          elseif v == "inconclusive" and verdict == "agree" then verdict = "inconclusive" end
        end
        row("q", claim, paper, string.format("%s; slope %s", table.concat(list, ", "), pm(s, e)),
            {verdict, string.format("q at φ %g against %.2f: %s (%s); at φ %g against %.2f: %s "
                                    .. "(%s); the slope above zero by 2σ: %s", xs[1],
                                    paper_at(xs[1]), lo[2], lo[1], xs[#xs], paper_at(xs[#xs]),
                                    hi[2], hi[1], rising)},
            grid .. " (each φ's q; the paper's value at a φ read off its line from 0.60 to 0.835)"
                  .. beyond_text)
      else
        no_data("q", claim, paper, "fewer than three φ with a crossover fit")
      end
    end
    -- q of B_sigma^el clearly below the pressure's (the paper: 0.6-1.0 against
    -- 1.1-1.5): at every phi with both fits, below by Bonferroni's one-sided z
    local below, above, n, parts = 0, 0, 0, {}
    for _, f in ipairs(fits.Bs_el) do
      local g = fit_at("Bp_el", f.phi)
      if g then n = n + 1 end
    end
    local k = n > 0 and bonferroni_z(n, true) or K
    for _, f in ipairs(fits.Bs_el) do
      local g = fit_at("Bp_el", f.phi)
      if g then
        local z = (g.p.q - f.p.q) / math.sqrt(g.err.q ^ 2 + f.err.q ^ 2)
        if z > k then below = below + 1 elseif z < -k then above = above + 1 end
        parts[#parts + 1] = string.format("φ %g: %.2f against %.2f (z %+.1f)", f.phi, f.p.q, g.p.q, z)
      end
    end
    read_fits(fits.Bs_el)
    read_fits(fits.Bp_el)
    row("q", "q of B_σ^el clearly smaller than q of the pressure's parts", "0.6-1.0 against 1.1-1.5",
        n > 0 and table.concat(parts, "; ") or "no φ with both fits",
        n == 0 and {"inconclusive", "no data"}
          or {above > 0 and "disagree" or below == n and "agree" or "inconclusive",
              string.format("below q of B_p^el at every φ by %.2fσ (Bonferroni for %d one-sided "
                            .. "tests at 1%%); above it by as much at any φ: disagree", k, n)},
        grid .. beyond_text)
  end

  -- "Negligible": each item {part, err, whole, where}, |part| against 5% of
  -- |whole|: above it by k sigma somewhere, disagree; under it by k sigma
  -- everywhere, agree; else inconclusive (k Bonferroni's for the items).
  local function negligible(items, words)
    if #items == 0 then return {"inconclusive", "no data"} end
    local k = bonferroni_z(#items)
    local over, loose = {}, {}
    for _, x in ipairs(items) do
      local d, limit = math.abs(x.part), 0.05 * math.abs(x.whole)
      if d - k * x.err > limit then over[#over + 1] = x.where
      elseif d + k * x.err > limit then
        loose[#loose + 1] = x.where
        need_precision(k * x.err / math.max(limit - d, 1e-300))
      end
    end
    words = string.format("%s, by %.2fσ (Bonferroni for %d at 1%%)", words, k, #items)
    if #over > 0 then return {"disagree", words .. "; above it at " .. table.concat(over, ", ")} end
    if #loose > 0 then
      return {"inconclusive", words .. "; the errors reach 5% at " .. #loose .. " of " .. #items}
    end
    return {"agree", words}
  end

  -- the dissipative parts, negligible beside the elastic ones but at the
  -- smallest Q and largest phi: at each steady point, negligible when
  -- |B^dis| + 2 sigma stays under 5% of B^el, not when |B^dis| - 2 sigma
  -- exceeds it; a point between could not decide.
  for _, c in ipairs{{"Bp_dis", "Bp_el", "B_p"}, {"Bs_dis", "Bs_el", "B_σ"}} do
    local kept, left = steady_only(sel({rate = slow}))
    local items, worst, where = {}, 0, ""
    for _, p in ipairs(kept) do
      if not (p.Q == Qs[1] and p.phi == phi_top) then
        local at = string.format("φ %g Q %g", p.phi, p.Q)
        items[#items + 1] = {part = p[c[1]], err = p.err[c[1]], whole = p[c[2]], where = at}
        local r = math.abs(p[c[1]] / p[c[2]])
        if r > worst then worst, where = r, at end
      end
    end
    local e = pt(phi_top, Qs[1])
    row("dis", c[3] .. "^dis negligible against " .. c[3] .. "^el (the smallest Q at the largest "
               .. "φ, the exception, shown, not judged)",
        "negligible", string.format("largest |%s^dis/%s^el| %.2g (%s), over %d points; at φ %g, "
                                    .. "Q %g: %s^dis = %s", c[3], c[3], worst, where, #items, phi_top,
                                    Qs[1], c[3], e and pm(e[c[1]], e.err[c[1]]) or "no data"),
        leaving(negligible(items, "each |" .. c[3] .. "^dis| under 5% of " .. c[3] .. "^el "
                                  .. "('completely negligible' read as under 5%)"), left), grid)
  end
  do  -- Fig. 2's exception: at the smallest Q and largest phi, B^dis is not
    -- negligible, and B_sigma^dis "decreases substantially" from 1e-5 to 1e-6
    -- (the paper's words; its "suggest B ~ rate" from rates it does not show
    -- cannot be judged from two)
    local p1 = pt(phi_top, Qs[1], slow)
    local where = string.format("Q %g, φ %g", Qs[1], phi_top)
    if p1 then
      local r, e = ratio(math.abs(p1.Bs_dis), p1.err.Bs_dis, p1.Bs_el, p1.err.Bs_el)
      row("dis", "B^dis not negligible at the smallest Q and largest φ (" .. where .. ")",
          "not negligible", string.format("|B_σ^dis/B_σ^el| = %s", pm(r, e)),
          steady_or({r - K * e > 0.05 and "agree" or r + K * e < 0.05 and "disagree"
                       or "inconclusive", "above 5% (the 'negligible' of the row above) by 2σ; "
                       .. "below it by 2σ: disagree"}, {p1}), grid)
    else
      no_data("dis", "B^dis not negligible at the smallest Q and largest φ", "not negligible",
              "no point at " .. where)
    end
    local claim = string.format("B_σ^dis decreases substantially from %g to %g (%s)", slow,
                                slow / 10, where)
    read_point(p1)
    local p2 = pt(phi_top, Qs[1], slow / 10)
    if p1 and p2 then
      local d, e = p1.Bs_dis - p2.Bs_dis, math.sqrt(p1.err.Bs_dis ^ 2 + p2.err.Bs_dis ^ 2)
      if math.abs(d) <= K * e then need_precision(K * e / math.max(math.abs(d), 1e-300)) end
      row("dis", claim, "decreases substantially",
          string.format("B_σ^dis %s at %g, %s at %g: fall %s", pm(p1.Bs_dis, p1.err.Bs_dis), slow,
                        pm(p2.Bs_dis, p2.err.Bs_dis), slow / 10, pm(d, e)),
          steady_or({(d > K * e and d >= 0.25 * p1.Bs_dis) and "agree" or d < -K * e and "disagree"
                       or "inconclusive", "the fall above zero by 2σ and a quarter of the faster's "
                       .. "value or more ('substantially'); a rise by 2σ: disagree"}, {p1, p2}),
          string.format("%s, rates %g and %g", a.data, slow, slow / 10))
    else
      no_data("dis", claim, "decreases substantially", "needs the rates " .. slow .. " and "
              .. slow / 10 .. " at " .. where)
    end
  end

  -- 1/Z of the elastic binary hard-disk fluid (sizes 1 and 1.4, equal
  -- numbers) at packing fraction eta: Santos, López de Haro and Yuste, J.
  -- Chem. Phys. 103, 4622 (1995), Z = 1/(1-eta) + (<s>^2/<s^2>) [Z_s - 1/(1-eta)],
  -- with Henderson's Z_s = (1 + eta^2/8)/(1-eta)^2 (Mol. Phys. 30, 971, 1975)
  local function eos_fraction(eta)
    local r = 1.2 ^ 2 / ((1 + 1.4 ^ 2) / 2)
    local zs = (1 + eta * eta / 8) / (1 - eta) ^ 2
    return 1 / (1 / (1 - eta) + r * (zs - 1 / (1 - eta)))
  end
  assert(math.abs(eos_fraction(0.60) - 0.1557) < 5e-4, "eos_fraction is off")

  -- kinetic fractions; the paper's B_p^kin/B_p at 0.835 (cause G reads it too)
  -- read off Fig. 3's log axis: a reading good to a tenth of a decade, so
  -- the range widened by the factor LOG_READ at each end (the same wherever
  -- a range is read off a log axis)
  local LOG_READ = 10 ^ 0.1
  local KIN_TOP = {0.001 / LOG_READ, 0.005 * LOG_READ}
  local SIG_TOP = {0.0005 / LOG_READ, 0.001 * LOG_READ}
  local LOG_WORDS = " (read off the paper's log axis: a tenth of a decade, ×1.26, at each end)"
  local function fractions(phi, num, den, absolute)
    local list = {}
    local kept, left = steady_only(sel({phi = phi, rate = slow}, "Q"))
    for _, p in ipairs(kept) do
      local r, e = ratio(p[num], p.err[num], p[den], p.err[den])
      list[#list + 1] = {v = absolute and math.abs(r) or r, e = e, where = string.format("Q %g", p.Q), p = p}
    end
    return list, left
  end
  local function span_text(list, scale, digits)
    local lo, hi = math.huge, -math.huge
    for _, x in ipairs(list) do lo, hi = math.min(lo, x.v), math.max(hi, x.v) end
    local f = "%." .. digits .. "f%%"
    return string.format(f .. " to " .. f, scale * lo, scale * hi)
  end
  do
    local list, left = fractions(phis[1], "Bp_kin", "Bp")
    row("kin", string.format("kinetic fraction of p at the smallest φ (%g)", phis[1]), "≈ 10%",
        span_text(list, 100, 1),
        leaving(judge_range(list, 0.07, 0.13, 0, nil), left),
        grid .. " ('roughly 10%' read as 7% to 13%)")
    list, left = fractions(phi_top, "Bp_kin", "Bp")
    row("kin", string.format("kinetic fraction of p near φ_J (ours %g)", phi_top),
        "0.1% to 0.5% at 0.835", span_text(list, 100, 2),
        leaving(judge_range(list, KIN_TOP[1], KIN_TOP[2], 0, nil), left), grid .. LOG_WORDS)
    list, left = fractions(phi_top, "Bs_kin", "Bs", true)
    row("kin", string.format("|B_σ^kin|/B_σ near φ_J (ours %g)", phi_top), "0.05% to 0.1% at 0.835",
        span_text(list, 100, 3), leaving(judge_range(list, SIG_TOP[1], SIG_TOP[2], 0, nil), left),
        grid .. LOG_WORDS)
    -- Beyond the paper's words: at large Q, collisions nearly elastic, the
    -- kinetic fraction n T_g / p is 1/Z of the elastic hard-disk fluid at the
    -- same phi (eos_fraction: 15.6% at 0.60, 8.6% at 0.70). The allowance, 5% of the value: the EOS's
    -- own accuracy near 0.70 (a few percent against simulations there) and a
    -- sheared state's departure from equilibrium, which nobody has estimated.
    for _, phi in ipairs{phis[1], phis[2]} do
      local kept = (steady_only(sel({phi = phi, rate = slow}, "Q")))
      local p = kept[#kept]
      if p and p.Q >= 100 then
        local r, e = ratio(p.Bp_kin, p.err.Bp_kin, p.Bp, p.err.Bp)
        local f = eos_fraction(phi)
        row("kin", string.format("kinetic fraction of p at large Q against the elastic binary "
                                 .. "hard-disk EOS (φ %g)", phi),
            string.format("1/Z = %.2f%% (SHY 1995, Henderson)", 100 * f),
            string.format("%s%% at Q %g", pm(100 * r, 100 * e), p.Q),
            judge{ours = r, err = e, paper = f, allowance = 0.05 * f,
                  why = "5%: the EOS's accuracy, the shear's departure from equilibrium"}, grid)
        rows[#rows].check = true  -- physics beyond the paper's words, beside its 'roughly 10%'
      end
    end
    -- Fig. 3's order: B_p^kin rises and B_sigma^kin falls with phi, at each Q,
    -- each Q's slope of the claimed sign by 2 sigma, so that a flat series
    -- cannot pass
    sign_at_each_Q("kin", "Bp_kin rises with φ at every Q (Fig. 3)", "rises", 1,
                   function(p) return p.Bp_kin, p.err.Bp_kin end)
    sign_at_each_Q("kin", "Bs_kin falls with φ at every Q (Fig. 3)", "falls", -1,
                   function(p) return p.Bs_kin, p.err.Bs_kin end)
    local negative, positive = {}, 0
    local top_points, top_left = steady_only(sel({phi = phi_top, rate = slow}, "Q"))
    for _, p in ipairs(top_points) do
      if p.Bs_kin + K * p.err.Bs_kin < 0 then negative[#negative + 1] = string.format("%g", p.Q) end
      if p.Bs_kin - K * p.err.Bs_kin > 0 then positive = positive + 1 end
    end
    row("kin", "B_σ^kin turns negative near φ_J", "negative",
        #negative > 0 and ("below zero by 2σ at φ " .. phi_top .. ", Q = " .. table.concat(negative, ", "))
                      or ("never below zero by 2σ at φ " .. phi_top),
        leaving({#top_points == 0 and "inconclusive" or #negative > 0 and "agree"
                   or positive == #top_points and "disagree" or "inconclusive",
                 "below zero by 2σ at some Q; above zero by 2σ at every Q: disagree"}, top_left), grid)
    -- n T_g / p depends on Q (the fraction is not a function of phi alone)
    local parts, n_dep = {}, 0
    for _, phi in ipairs(phis) do
      local l = fractions(phi, "Bp_kin", "Bp")  -- steady points
      if #l >= 2 then
        local lo, hi = l[1], l[1]
        for _, x in ipairs(l) do
          if x.v < lo.v then lo = x end
          if x.v > hi.v then hi = x end
        end
        parts[#parts + 1] = {phi = phi, lo = lo, hi = hi,
                             z = (hi.v - lo.v) / math.sqrt(hi.e ^ 2 + lo.e ^ 2)}
      end
    end
    local zmax, text = #parts > 0 and bonferroni_z(#parts, true) or 0, {}
    for _, x in ipairs(parts) do
      if x.z > zmax then n_dep = n_dep + 1 end
      text[#text + 1] = string.format("φ %g: %.3g to %.3g", x.phi, x.lo.v, x.hi.v)
    end
    row("kin", "n T_g / p depends on Q", "depends on Q, most at large φ",
        string.format("largest and smallest over Q apart by %.2fσ at %d of %d φ (%s)", zmax, n_dep,
                      #parts, table.concat(text, "; ")),
        #parts == 0 and {"inconclusive", "no data"}
          or rule(n_dep > 0 and 2 * n_dep >= #parts, "apart at half the φ or more, "
                  .. bonferroni_words(#parts, true) .. " (where it is largest is not judged)"), grid)
  end
  -- for the rows after these
  c.fit_at, c.span_text, c.beyond_text, c.fits = fit_at, span_text, beyond_text, fits
  c.negligible, c.fractions, c.KIN_TOP = negligible, fractions, KIN_TOP
  c.three_agree, c.eos_fraction = three_agree, eos_fraction
end
