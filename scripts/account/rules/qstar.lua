-- account/rules/qstar.lua — the rules of the claims (account/claims/qstar.lua)
-- of the contact law (e(Q), Q_d, the contact duration: exact), of Q* and its
-- divergence (the crossover fits, x and Q0, the three estimates of Q*), of
-- q and of the dissipative parts.
-- Called with the account's context c (claims.lua); returns the rules by
-- name, each a function of a claim's entry that adds its row (c.row), and
-- adds to c what later rules use.
return function(c)
  local K, Qs, a, analysis, bagnold = c.K, c.Qs, c.a, c.analysis, c.bagnold
  local bonferroni_z, fill, grid, judge = c.bonferroni_z, c.fill, c.grid, c.judge
  local leaving, need_precision, no_data = c.leaving, c.need_precision, c.no_data
  local phi_top, phis, pm, points, pt, ratio = c.phi_top, c.phis, c.pm, c.points, c.pt, c.ratio
  local read_fits, read_point, row, rows, sel = c.read_fits, c.read_point, c.row, c.rows, c.sel
  local slope, slow, steady_only, steady_or = c.slope, c.slow, c.steady_only, c.steady_or
  local bonferroni_k, fewer_dof, fit_dof, k_for = c.bonferroni_k, c.fewer_dof, c.fit_dof, c.k_for
  local R = {}

  -- e(Q) and the contact duration: exact, from the contact law
  function R.restitution(e)
    local v = bagnold.collide{pair = e.pair, Q = e.Q}.e_exact
    row(e.id, fill(e.claim, {Q = e.Q}), e.paper, string.format("%.4f (exact)", v),
        judge{ours = v, err = 0, paper = e.value, allowance = e.allowance, why = e.why}, e.data)
  end
  function R.dissipative_limit(e)
    local Qd = 0.5 * math.sqrt(4 / math.pi)
    row(e.id, e.claim, e.paper, string.format("Q_d = %.4f", Qd),
        judge{ours = Qd, err = 0, paper = e.value, allowance = e.allowance, why = e.why}, e.data)
  end
  function R.duration_exact(e)
    local d = bagnold.collide{pair = e.pair, Q = e.Q}
    row(e.id, e.claim, e.paper,
        string.format("%.3f (exact), %.3f (simulated)", d.duration_exact, d.duration),
        judge{ours = d.duration_exact, err = 0, paper = e.value, allowance = e.allowance,
              why = e.why}, e.data)
  end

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
  function R.crossover_Qstar(e)
    local phi = analysis.nearest(phis, e.select.phi)
    local f = fit_at(e.quantity, phi)
    read_fits{f or {phi = phi}}
    if f then
      row(e.id, e.claim, e.paper,
          pm(math.abs(f.p.Qstar), f.err.Qstar) .. string.format(" (χ²/dof %.2g)", f.chi2_dof),
          judge{ours = math.abs(f.p.Qstar), err = f.err.Qstar, paper = e.value, dof = fit_dof(f),
                allowance = e.allowance, why = e.why, resolution = e.resolution * e.value},
          grid .. e.data)
    else
      no_data(e.id, e.claim, e.paper, e.no_data)
    end
  end
  -- Q*(phi) = Q0 + c (phi_J - phi)^-x through the crossovers of B_p^el,
  -- phi_J fixed at the paper's or free: each made once, ok and the fit (or
  -- why not)
  local qstar_fit = {}
  local function qstar_of(free)
    if not qstar_fit[free] then
      qstar_fit[free] = {pcall(analysis.qstar, fits.Bp_el, not free and {phiJ = analysis.phiJ} or nil)}
    end
    return table.unpack(qstar_fit[free])
  end
  -- the free fit on the windows without the smallest one and two phi (5 phi
  -- or more): {from = the window's smallest phi, fit = or failed = why}
  local windows_fit
  local function free_windows()
    if not windows_fit then
      windows_fit = {}
      for drop = 1, 2 do
        local list = {}
        for k, f in ipairs(fits.Bp_el) do if k > drop then list[#list + 1] = f end end
        if #list >= 5 then
          local ok, w = pcall(analysis.qstar, list)
          windows_fit[#windows_fit + 1] = {from = list[1].phi, fit = ok and w or nil,
                                           failed = not ok and tostring(w) or nil}
        end
      end
    end
    return windows_fit
  end
  -- a failed Q*(phi) fit's row: inconclusive, and what would decide it
  -- (the needs table's words where it has no points to price)
  local function failed(why)
    local unbounded = tostring(why):find("do not bound phi_J", 1, true)
    return {"inconclusive", "the fit failed",
            decide = unbounded and "Q* known better at the largest φ, from Q above it there, so "
                                   .. "that the data bound φ_J" or "a fit that converges"}
  end
  -- a parameter of the fit with phi_J fixed, judged at 2 sigma against the
  -- paper's value and error, its resolution the value itself
  function R.qstar_fixed(e)
    local ok, fixed = qstar_of(false)
    read_fits(fits.Bp_el)
    if not ok then
      row(e.id, e.claim, e.paper, "fit failed: " .. tostring(fixed), failed(fixed),
          grid)
      return
    end
    row(e.id, e.claim, e.paper, pm(fixed.p[e.param], fixed.err[e.param]),
        judge{ours = fixed.p[e.param], err = fixed.err[e.param], paper = e.value,
              paper_err = e.paper_err, resolution = e.value, dof = fit_dof(fixed)},
        grid .. fill(e.data, {n = #fits.Bp_el, chi2 = string.format("%.2g", fixed.chi2_dof),
                              beyond = beyond_text}))
  end
  -- the paper's central claim: Q* diverges at phi_J, x above zero by 2 sigma
  function R.qstar_diverges(e)
    local ok, fixed = qstar_of(false)
    read_fits(fits.Bp_el)
    if not ok then
      row(e.id, e.claim, e.paper, "fit failed", failed(fixed), grid)
      return
    end
    local dof = fit_dof(fixed)
    local k = k_for(dof)
    row(e.id, e.claim, e.paper, pm(fixed.p.x, fixed.err.x),
        {fixed.p.x > k * fixed.err.x and "agree" or fixed.p.x < -k * fixed.err.x and "disagree"
           or "inconclusive", string.format("x above zero by %s; below zero by as much: disagree",
                                            c.k_words(dof))},
        grid .. string.format(", the fit above (φ_J fixed), %d φ", #fits.Bp_el))
  end
  -- The free fit has four parameters, judged at 2 sigma as the fixed one is;
  -- on few values of phi its errors are wide, and the row shows them.
  function R.qstar_free(e)
    local okf, free = qstar_of(true)
    if not okf then  -- no points to price: what it needs is a fit that converges
      row(e.id, e.claim, e.paper, "fit failed: " .. tostring(free), failed(free),
          grid)
      return
    end
    read_fits(fits.Bp_el)
    row(e.id, e.claim, e.paper, pm(free.p[e.param], free.err[e.param], e.digits),
        judge{ours = free.p[e.param], err = free.err[e.param], paper = e.value,
              paper_err = e.paper_err, dof = fit_dof(free),
              resolution = e.param == "phiJ" and e.value - phi_top or e.value},
        grid .. string.format(", %d φ, 4 parameters, χ²/dof %.2g (judged at 2σ, as the fit "
                              .. "with φ_J fixed; resolution: for x and Q0 their values, for "
                              .. "φ_J its distance beyond our densest φ)", #fits.Bp_el,
                              free.chi2_dof))
  end
  -- The free fit as the phi window shrinks from below (the paper: "the
  -- fitted values do not change significantly"). A window's fit stands on a
  -- subset of the whole's points, so their difference has the variance of a
  -- nested fit's difference, var(window) - var(whole) (Hausman's), taken on
  -- the fits' unscaled errors and scaled by the larger of their misfits
  -- sqrt(chi2/dof), then judged by Student's t at the window's dof, Bonferroni
  -- over the tests. A change that matters is one the paper's own errors
  -- would have seen: the resolution is 2 of them. Agree: every change within
  -- t, and 2 sigma of each within its resolution; disagree: one beyond; a
  -- window whose fit fails decides nothing.
  function R.qstar_window(e)
    local okf, whole = qstar_of(true)
    read_fits(fits.Bp_el)
    if not okf then
      row(e.id, e.claim, e.paper, "fit failed: " .. tostring(whole), failed(whole), grid)
      return
    end
    local function scale(f) return math.max(1, math.sqrt(f.chi2_dof)) end
    local windows, failures = {}, {}
    for _, w in ipairs(free_windows()) do
      if w.fit then windows[#windows + 1] = w
      else failures[#failures + 1] = string.format("φ ≥ %g: fit failed (%s)", w.from, w.failed) end
    end
    local params = {"phiJ", "x", "Q0"}
    local tests = #windows * #params
    local parts = {string.format("φ ≥ %g: φ_J %s, x %s, Q0 %s (χ²/dof %.2g)", fits.Bp_el[1].phi,
                                 pm(whole.p.phiJ, whole.err.phiJ, 4), pm(whole.p.x, whole.err.x),
                                 pm(whole.p.Q0, whole.err.Q0), whole.chi2_dof)}
    local moved, loose = 0, false
    for _, w in ipairs(windows) do
      local s2 = math.max(scale(w.fit), scale(whole)) ^ 2
      local dof = fewer_dof(w.fit, whole)  -- the window's, the fewer
      local kt, k2 = bonferroni_k(tests, false, dof), k_for(dof)
      local zs = {}
      for _, q in ipairs(params) do
        local vw = (w.fit.err[q] / scale(w.fit)) ^ 2
        local vv = (whole.err[q] / scale(whole)) ^ 2
        -- a window no tighter than the whole (it should not be): its own error
        local sigma = math.sqrt(s2 * (vw > vv and vw - vv or vw))
        local d = w.fit.p[q] - whole.p[q]
        local resolution = K * e.paper_errs[q]
        if math.abs(d) > kt * sigma then moved = moved + 1
        elseif k2 * sigma > resolution then
          loose = true
          need_precision(k2 * sigma / resolution)
        end
        zs[#zs + 1] = string.format("%s %s (t %+.1f)", q == "phiJ" and "φ_J" or q,
                                    pm(w.fit.p[q], w.fit.err[q], q == "phiJ" and 4 or nil),
                                    d / sigma)
      end
      parts[#parts + 1] = string.format("φ ≥ %g: %s (χ²/dof %.2g)", w.from, table.concat(zs, ", "),
                                        w.fit.chi2_dof)
    end
    for _, f in ipairs(failures) do parts[#parts + 1] = f end
    local verdict = moved > 0 and "disagree"
                    or (loose or #failures > 0 or #windows == 0) and "inconclusive" or "agree"
    row(e.id, e.claim, e.paper, table.concat(parts, "; "),
        {verdict, string.format("each window's φ_J, x and Q0 against the whole's, by the error of "
                                .. "a nested fit's difference, sqrt(σ_window² − σ_whole²) on the "
                                .. "unscaled errors (σ_window where that is not positive) times "
                                .. "the larger misfit: within Bonferroni "
                                .. "for %d tests at 1%% (Student's t at the window's dof where a "
                                .. "misfit scales them); 2σ within twice the paper's errors "
                                .. "(%g, %g, %g), the change it would have seen; a failed "
                                .. "window's fit decides nothing", tests, e.paper_errs.phiJ,
                                e.paper_errs.x, e.paper_errs.Q0),
         decide = #windows == 0 and "windows of 5 φ or more whose free fit converges" or nil},
        grid .. string.format(", the free fit on %d φ and on the windows without the "
                              .. "smallest one and two", #fits.Bp_el))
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
        e[#e + 1] = f and {math.abs(f.p.Qstar), f.err.Qstar, misfit_of(q, phi), fit = f} or nil
      end
      if #e == 3 then
        n = n + 1
        local good, wide = true, false
        for i = 1, 3 do
          for j = i + 1, 3 do
            -- Student's t at the same tail where a fit's misfit scaled its error
            local dof = fewer_dof(e[i].fit, e[j].fit)
            local kp = dof and bonferroni_k(3 * tested, false, dof) or k
            local tol = kp * math.sqrt(e[i][2] ^ 2 + e[j][2] ^ 2) + math.sqrt(e[i][3] ^ 2 + e[j][3] ^ 2)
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
  function R.three_Qstar(e)
    local agree, n, parts, k, loose = three_agree()
    for _, q in ipairs{"Bp_el", "Bs_el", "Bp_kin"} do read_fits(fits[q]) end
    row(e.id, e.claim, e.paper,
        n == 0 and "no φ with all three fits"
               or string.format("within %.2fσ at %d of %d φ (%s)", k, agree, n, table.concat(parts, "; ")),
        n == 0 and {"inconclusive", "no data"}
          or {agree < n and "disagree" or loose > 0 and "inconclusive" or "agree",
              string.format("each pair within %.2fσ at every φ (Bonferroni for %d tests at 1%%; "
                            .. "Student's t at the same tail, the fewer dof of the two, where a fit's "
                            .. "misfit scaled its errors by sqrt(χ²/dof)), + the form's misfit: how far each Q* "
                            .. "moves when its largest steady Q is left out, in quadrature; a "
                            .. "tolerance above a quarter of the smaller Q* could not have failed",
                            k, 3 * n)},
        grid .. beyond_text)
  end
  -- q, the large-Q exponent: the claim is a trend, q rising as phi nears
  -- phi_J over the paper's range (e.range, over phi 0.60 to 0.835). Judged
  -- three ways, each of which can fail: q at the smallest and at the
  -- largest phi fitted against the paper's value there, within 2 sigma +
  -- e.allowance (its one decimal), and the line through each phi's q rising
  -- by 2 sigma. All three agree: agree; any disagrees (an end off, or the
  -- slope below zero by 2 sigma): disagree; else inconclusive.
  function R.q_trend(e)
    local lo_q, hi_q = e.range[1], e.range[2]
    local xs, ys, es, dofs, list = {}, {}, {}, {}, {}
    for _, f in ipairs(fits[e.quantity]) do
      xs[#xs + 1], ys[#ys + 1], es[#es + 1] = f.phi, f.p.q, f.err.q
      dofs[#xs] = fit_dof(f) or false
      list[#list + 1] = string.format("%.2f ± %.2g at φ %g", f.p.q, f.err.q, f.phi)
    end
    local claim = fill(e.claim, {quantity = e.quantity})
    read_fits(fits[e.quantity])
    local paper = string.format("%.1f to %.1f over φ 0.60 to 0.835", lo_q, hi_q)
    if #xs >= 3 then
      local s, err = slope(xs, ys, es)
      -- the ends: the paper's value at our smallest and largest phi, on its
      -- line from 0.60 to 0.835
      local function paper_at(phi) return lo_q + (hi_q - lo_q) * (phi - 0.60) / (0.835 - 0.60) end
      -- an end whose 2 sigma spans the paper's whole range cannot tell its
      -- start from its end: the range is the ends' resolution
      local lo = judge{ours = ys[1], err = es[1], paper = paper_at(xs[1]), allowance = e.allowance,
                       why = e.why, dof = dofs[1] or nil, resolution = hi_q - lo_q}
      local hi = judge{ours = ys[#ys], err = es[#es], paper = paper_at(xs[#xs]),
                       allowance = e.allowance, why = e.why, dof = dofs[#ys] or nil,
                       resolution = hi_q - lo_q}
      local rising = s > K * err and "agree" or s < -K * err and "disagree" or "inconclusive"
      if rising == "inconclusive" and s ~= 0 then need_precision(K * err / math.abs(s)) end
      local parts = {lo[1], hi[1], rising}
      local verdict = "agree"
      for _, v in ipairs(parts) do
        if v == "disagree" then verdict = "disagree"
        elseif v == "inconclusive" and verdict == "agree" then verdict = "inconclusive" end
      end
      row(e.id, claim, paper, string.format("%s; slope %s", table.concat(list, ", "), pm(s, err)),
          {verdict, string.format("q at φ %g against %.2f: %s (%s); at φ %g against %.2f: %s "
                                  .. "(%s); the slope above zero by 2σ: %s", xs[1],
                                  paper_at(xs[1]), lo[2], lo[1], xs[#xs], paper_at(xs[#xs]),
                                  hi[2], hi[1], rising)},
          grid .. " (each φ's q; the paper's value at a φ read off its line from 0.60 to 0.835)"
                .. beyond_text)
    else
      no_data(e.id, claim, paper, "fewer than three φ with a crossover fit")
    end
  end
  -- q of B_sigma^el clearly below the pressure's (e.against: which part's,
  -- B_p^el's by default; e.label its name): at every phi with both fits,
  -- below by Bonferroni's one-sided bound (Student's t where a misfit scaled
  -- the fits' errors)
  function R.q_below(e)
    local against, label = e.against or "Bp_el", e.label or "B_p^el"
    local below, above, n, parts = 0, 0, 0, {}
    for _, f in ipairs(fits.Bs_el) do
      local g = fit_at(against, f.phi)
      if g then n = n + 1 end
    end
    for _, f in ipairs(fits.Bs_el) do
      local g = fit_at(against, f.phi)
      if g then
        local z = (g.p.q - f.p.q) / math.sqrt(g.err.q ^ 2 + f.err.q ^ 2)
        local k = bonferroni_k(n, true, fewer_dof(f, g))  -- t where a misfit scaled the errors
        if z > k then below = below + 1 elseif z < -k then above = above + 1
        else need_precision(k / math.max(math.abs(z), 1e-300)) end
        parts[#parts + 1] = string.format("φ %g: %.2f against %.2f (z %+.1f)", f.phi, f.p.q, g.p.q, z)
      end
    end
    read_fits(fits.Bs_el)
    read_fits(fits[against])
    row(e.id, e.claim, e.paper,
        n > 0 and table.concat(parts, "; ") or "no φ with both fits",
        n == 0 and {"inconclusive", "no data"}
          or {above > 0 and "disagree" or below == n and "agree" or "inconclusive",
              string.format("below q of %s at every φ beyond Bonferroni for %d one-sided tests "
                            .. "at 1%% (z %.2f, or Student's t at the fits' dof where a misfit "
                            .. "scaled their errors); above it by as much at any φ: disagree",
                            label, n, bonferroni_z(math.max(n, 1), true))},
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
      if not (d == d and limit == limit and x.err == x.err) then loose[#loose + 1] = x.where  -- unknown
      elseif d - k * x.err > limit then over[#over + 1] = x.where
      elseif d + k * x.err > limit then
        loose[#loose + 1] = x.where
        need_precision(k * x.err / math.max(math.abs(limit - d), 1e-300))
      end
    end
    words = string.format("%s, by %.2fσ (Bonferroni for %d at 1%%)", words, k, #items)
    if #over > 0 then return {"disagree", words .. "; above it at " .. table.concat(over, ", ")} end
    if #loose > 0 then
      return {"inconclusive", words .. "; the errors reach 5% at " .. #loose .. " of " .. #items}
    end
    return {"agree", words}
  end

  -- the dissipative part e.quantity = {part, whole} of e.label, negligible
  -- beside the elastic one but at the smallest Q and largest phi: at each
  -- steady point, negligible when |B^dis| + 2 sigma stays under 5% of B^el,
  -- not when |B^dis| - 2 sigma exceeds it; a point between could not decide.
  function R.dissipation_negligible(e)
    local part, whole, label = e.quantity[1], e.quantity[2], e.label
    local kept, left = steady_only(sel({rate = slow}))
    local items, worst, where = {}, 0, ""
    for _, p in ipairs(kept) do
      if not (p.Q == Qs[1] and p.phi == phi_top) then
        local at = string.format("φ %g Q %g", p.phi, p.Q)
        items[#items + 1] = {part = p[part], err = p.err[part], whole = p[whole], where = at}
        local r = math.abs(p[part] / p[whole])
        if r > worst then worst, where = r, at end
      end
    end
    local x = pt(phi_top, Qs[1])
    row(e.id, fill(e.claim, {label = label}), e.paper,
        string.format("largest |%s^dis/%s^el| %.2g (%s), over %d points; at φ %g, Q %g: %s^dis = %s",
                      label, label, worst, where, #items, phi_top, Qs[1], label,
                      x and pm(x[part], x.err[part]) or "no data"),
        leaving(negligible(items, fill(e.rule_words, {label = label})), left), grid)
  end
  -- Fig. 2's exception: at the smallest Q and largest phi, B^dis is not zero
  local function exception_where() return string.format("Q %g, φ %g", Qs[1], phi_top) end
  function R.dissipation_exception(e)
    local p1 = pt(phi_top, Qs[1], slow)
    local where = exception_where()
    if p1 then
      -- the paper: "essentially zero, except" here, and yet "completely
      -- negligible compared to B^el" everywhere: the exception is B^dis
      -- unlike zero, not above 5% of B^el. Both parts nonzero by 2 sigma
      -- agree; the paper gives no size, so one within 2 sigma of zero
      -- decides nothing, and more precision is what would decide it.
      local parts, nonzero = {}, 0
      for _, x in ipairs{{q = "Bp_dis", el = "Bp_el", label = "B_p"},
                         {q = "Bs_dis", el = "Bs_el", label = "B_σ"}} do
        local v, err = p1[x.q], p1.err[x.q]
        if math.abs(v) > K * err then nonzero = nonzero + 1
        else need_precision(K * err / math.max(math.abs(v), 1e-300)) end
        parts[#parts + 1] = string.format("%s^dis = %s (%.2g of %s^el)", x.label, pm(v, err),
                                          v / p1[x.el], x.label)
      end
      row(e.id, fill(e.claim, {where = where}), e.paper, table.concat(parts, ", "),
          steady_or({nonzero == 2 and "agree" or "inconclusive",
                     "B_p^dis and B_σ^dis each unlike zero by 2σ (the paper's 'essentially zero, "
                     .. "except'; it also finds them negligible beside B^el everywhere, the rows "
                     .. "above, and gives no size here, so no result can disagree)"}, {p1}), grid)
    else
      no_data(e.id, fill(e.claim, {where = where}), e.paper, "no point at " .. where)
    end
  end
  -- ... and B_sigma^dis "decreases substantially" from the rate judged to a
  -- decade below (the paper's words; its "suggest B ~ rate" from rates it
  -- does not show cannot be judged from two)
  function R.dissipation_falls(e)
    local where = exception_where()
    local p1 = pt(phi_top, Qs[1], slow)
    local claim = fill(e.claim, {fast = slow, slow = slow / 10, where = where})
    read_point(p1)
    local p2 = pt(phi_top, Qs[1], slow / 10)
    if p1 and p2 then
      local d, err = p1.Bs_dis - p2.Bs_dis, math.sqrt(p1.err.Bs_dis ^ 2 + p2.err.Bs_dis ^ 2)
      if math.abs(d) <= K * err then need_precision(K * err / math.max(math.abs(d), 1e-300)) end
      row(e.id, claim, e.paper,
          string.format("B_σ^dis %s at %g, %s at %g: fall %s", pm(p1.Bs_dis, p1.err.Bs_dis), slow,
                        pm(p2.Bs_dis, p2.err.Bs_dis), slow / 10, pm(d, err)),
          steady_or({(d > K * err and d >= 0.25 * p1.Bs_dis) and "agree" or d < -K * err and "disagree"
                       or "inconclusive", "the fall above zero by 2σ and a quarter of the faster's "
                       .. "value or more ('substantially'); a rise by 2σ: disagree"}, {p1, p2}),
          string.format("%s, rates %g and %g", a.data, slow, slow / 10))
    else
      no_data(e.id, claim, e.paper, "needs the rates " .. slow .. " and " .. slow / 10 .. " at " .. where)
    end
  end

  -- for the rules after these
  c.fit_at, c.beyond_text, c.fits = fit_at, beyond_text, fits
  c.qstar_of, c.free_windows = qstar_of, free_windows
  c.negligible, c.three_agree = negligible, three_agree
  return R
end
