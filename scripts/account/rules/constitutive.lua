-- account/rules/constitutive.lua — the rules of the claims (account/claims/
-- constitutive.lua) of the constitutive fits (phi_J and mu_J fixed), a_eff
-- and phi(I) (Fig. 14), the appendix, and the claims that had no row before
-- issue 37; with them peel_off, where each Q's curve leaves the common one
-- (mu in I, Fig. 15; B_p and B_sigma in phi, Fig. 6).
-- Called with the account's context c (claims.lua); returns the rules by
-- name, each a function of a claim's entry that adds its row (c.row), and
-- adds to c what later rules use.
return function(c)
  local K, Qs, a, analysis, beyond_text = c.K, c.Qs, c.a, c.analysis, c.beyond_text
  local bonferroni_z, fit_at, fits, grid, judge = c.bonferroni_z, c.fit_at, c.fits, c.grid, c.judge
  local judge_range, leaving, negligible = c.judge_range, c.leaving, c.negligible
  local no_data, phis, pm, pt, ratio = c.no_data, c.phis, c.pm, c.pt, c.ratio
  local read_fits, read_point, row, runs, sel = c.read_fits, c.read_point, c.row, c.runs, c.sel
  local slope_in_phi, slow, span_text = c.slope_in_phi, c.slow, c.span_text
  local steady_only, steady_or, unsteady, z_of = c.steady_only, c.steady_or, c.unsteady, c.z_of
  local fill, need_precision = c.fill, c.need_precision
  local bonferroni_k, fewer_dof, fit_dof, k_for = c.bonferroni_k, c.fewer_dof, c.fit_dof, c.k_for
  local R = {}
  -- the constitutive fits at one Q (phi_J and mu_J fixed), each made once:
  -- ok, the fit (or why not), and the points at the rate judged
  local constitutive = {}
  local function constitutive_at(Q)
    if not constitutive[Q] then
      local pts = sel({Q = Q, rate = slow}, "I")
      local ok, fit = pcall(analysis.constitutive, pts, {phiJ = analysis.phiJ, muJ = analysis.muJ})
      constitutive[Q] = {ok, fit, pts}
    end
    return table.unpack(constitutive[Q])
  end

  -- a_eff over the analysis.a_window points of least I at that Q (see
  -- there; chi2/dof 21-31 over the whole range on the paper-rates grid)
  local A_WINDOW = analysis.a_window
  local windowed = {}
  local function constitutive_small(Q)
    if not windowed[Q] then
      local all = sel({Q = Q, rate = slow}, "I")
      local ok, fit = pcall(analysis.constitutive, all, {phiJ = analysis.phiJ, muJ = analysis.muJ,
                                                         least = A_WINDOW})
      local pts = ok and fit.points or all  -- the points fitted, or those there were
      if ok and #pts < A_WINDOW then ok, fit = false, "fewer than " .. A_WINDOW .. " points" end
      windowed[Q] = {ok, fit, pts}
    end
    return table.unpack(windowed[Q])
  end

  -- the constitutive exponents; a_eff's resolution is half its distance
  -- from 1 (the claim is that a_eff is not 1: a 2 sigma wider cannot say)
  -- (e.param "a" of phi(I), at the smallest or the largest Q; "b" of mu(I))
  function R.constitutive_exponent(e)
    local Q, param, value, paper_err = e.select.Q == "smallest" and Qs[1] or Qs[#Qs], e.param,
                                       e.value, e.paper_err
    local claim = fill(e.claim, {Q = Q})
    local paper = paper_err and pm(value, paper_err) or string.format("≈ %.2g", value)
    local okc, fit, pts
    if param == "a" then okc, fit, pts = constitutive_small(Q)
    else okc, fit, pts = constitutive_at(Q) end
    if okc then
      local f = param == "a" and fit.phi or fit.mu
      local v = judge{ours = f.p[param], err = f.err[param], paper = value, paper_err = paper_err,
                      dof = fit_dof(f),
                      allowance = paper_err and 0 or e.allowance * value, why = e.why,
                      resolution = param == "a" and math.abs(value - 1) / 2 or nil}
      row(e.id, claim, paper, pm(f.p[param], f.err[param]),
          steady_or(v, pts), grid .. " (φ_J = 0.84335 and μ_J = 0.093 fixed; error scaled by "
                                     .. "sqrt(χ²/dof)"
                                     .. (param == "a" and string.format("; the %d points of least I; "
                                         .. "resolution %g, half of |a - 1|)", A_WINDOW,
                                         math.abs(value - 1) / 2) or "; over every I)"))
    else
      no_data(e.id, claim, paper,
              string.format("no constitutive fit (%d points at Q %g): %s", #pts, Q, tostring(fit)))
    end
  end

  -- Fig. 14a: straight lines fit phi(I) over the wide range of I, but miss
  -- near I -> 0; the paper's evidence is Fig. 14b, whose slopes at small I
  -- (a_eff) are not 1. The row judges that: agree when a_eff at the
  -- smallest and the largest Q are each away from 1 by more than 2 sigma;
  -- disagree when one is within 2 sigma of 1 and further than 2 sigma from
  -- the paper's (0.6, 1.5); inconclusive when 2 sigma spans both. The lines'
  -- rms residuals are given beside it (the paper gives no measure of "well").
  function R.lines_miss(e)
    local parts, aeff = {}, {}
    for k, Q in ipairs(Qs) do
      local pts = sel({Q = Q, rate = slow}, "I")
      if #pts >= 4 then
        local line = analysis.linear_phi(pts)
        parts[#parts + 1] = string.format("Q %g: %.1f%%", Q,
                                          100 * line.rms / math.abs(pts[#pts].phi - pts[1].phi))
        if k == 1 or k == #Qs then
          local okc, fit, used = constitutive_small(Q)
          if okc then
            aeff[#aeff + 1] = {Q = Q, v = fit.phi.p.a, e = fit.phi.err.a, pts = used}
          end
        end
      end
    end
    local claim = e.claim
    if #aeff == 2 then
      local text, off, at_one, used = {}, true, {}, {}
      for i, x in ipairs(aeff) do
        text[#text + 1] = string.format("a_eff %s at Q %g", pm(x.v, x.e), x.Q)
        off = off and math.abs(x.v - 1) > K * x.e
        if math.abs(x.v - 1) <= K * x.e and math.abs(x.v - e.value[i]) > K * x.e then
          at_one[#at_one + 1] = string.format("Q %g", x.Q)
        end
        for _, p in ipairs(x.pts) do used[#used + 1] = p end
      end
      local words = "a_eff away from 1 by 2σ at both ends of Q (errors scaled by sqrt(χ²/dof)); "
                    .. "within 2σ of 1 and not of the paper's: disagree"
      local v = off and {"agree", words} or #at_one > 0
                and {"disagree", words .. ": at " .. table.concat(at_one, ", ")}
                or {"inconclusive", words .. "; 2σ spans both 1 and the paper's value"}
      row(e.id, claim, e.paper,
          table.concat(text, ", ") .. "; the lines' rms residual over the φ span: "
            .. table.concat(parts, ", "), steady_or(v, used), grid)
    else
      no_data(e.id, claim, e.paper, "no constitutive fit at the smallest and largest Q")
    end
  end

  -- an exponent of the constitutive fit at the smallest Q above a bound
  -- the paper sets it apart from (b_eff above the asymptotic 0.4), by 2 sigma;
  -- below it by 2 sigma: disagree
  function R.exponent_above(e)
    local okc, fit, pts = constitutive_at(Qs[1])
    local claim = fill(e.claim, {Q = Qs[1]})
    if not okc then
      no_data(e.id, claim, e.paper,
              string.format("no constitutive fit (%d points at Q %g): %s", #pts, Qs[1], tostring(fit)))
      return
    end
    for _, p in ipairs(pts) do read_point(p) end  -- the fit is made once: its points read here too
    local f = fit.mu
    local v, err = f.p[e.param], f.err[e.param]
    if math.abs(v - e.value) <= K * err then
      need_precision(K * err / math.max(math.abs(v - e.value), 1e-300))
    end
    row(e.id, claim, e.paper, pm(v, err),
        steady_or({v - K * err > e.value and "agree" or v + K * err < e.value and "disagree"
                     or "inconclusive", string.format("above %g by 2σ; below it by 2σ: disagree "
                     .. "(error scaled by sqrt(χ²/dof))", e.value)}, pts),
        grid .. " (φ_J = 0.84335 and μ_J = 0.093 fixed; over every I)")
  end

  -- the appendix
  -- delta p / p at the smallest phi, each Q of e.select.Q_max or less
  -- within the paper's range
  function R.anisotropy_range(e)
    local list = {}
    local small, small_left = steady_only(sel({phi = phis[1], rate = slow}, "Q"))
    for _, p in ipairs(small) do
      if p.Q <= e.select.Q_max then
        local r, err = ratio(p.dp, p.err.dp, p.Bp, p.err.Bp)
        list[#list + 1] = {v = r, e = err, where = string.format("Q %g", p.Q)}
      end
    end
    row(e.id, fill(e.claim, {phi = phis[1]}), e.paper, span_text(list, 100, 1),
        leaving(judge_range(list, e.range[1], e.range[2], 0, nil), small_left), grid)
  end
  -- (sigma_dev - sigma)/sigma = sqrt(x^2 + 1) - 1 with x = dp/sigma (the
  -- Appendix's identity): its error propagated from x's (dp's and sigma's)
  function R.deviator_small(e)
    local aniso, kept, left = {}, steady_only(sel({rate = slow}))
    for _, p in ipairs(kept) do
      local x = p.dp / p.Bs
      local err = p.dp == 0 and 0 or math.abs(x) / math.sqrt(x * x + 1)
                  * math.abs(x) * math.sqrt((p.err.dp / p.dp) ^ 2 + (p.err.Bs / p.Bs) ^ 2)
      aniso[#aniso + 1] = {v = math.abs((p.sigma_dev - p.Bs) / p.Bs), e = err, p = p,
                           where = string.format("φ %g Q %g", p.phi, p.Q)}
    end
    table.sort(aniso, function(u, w) return u.v > w.v end)
    -- the largest, which cause F (account/experiments.lua) shows run by run;
    -- without this claim, F keeps its words only
    c.anisotropy_worst = aniso[1] and aniso[1].p
    row(e.id, e.claim, e.paper,
        aniso[1] and string.format("largest %.2f%% ± %.2g%% (%s) of %d steady points",
                                   100 * aniso[1].v, 100 * aniso[1].e, aniso[1].where, #aniso)
                 or "no data",
        leaving(judge_range(aniso, e.range[1], e.range[2], e.allowance, e.why), left), grid)
  end
  -- δp's parts (measured by runs from 2026-12-20 on; NaN before): the steady
  -- points where delta p is not zero by 2 sigma, read by the first rule
  -- that asks
  local parted
  local function parted_points()
    if not parted then
      parted = {}
      for _, p in ipairs((steady_only(sel({rate = slow})))) do
        if p.dp_dis == p.dp_dis and math.abs(p.dp) > K * p.err.dp then parted[#parted + 1] = p end
      end
    end
    return parted
  end
  function R.deviator_dissipation(e)
    local parted, claim = parted_points(), e.claim
    if #parted > 0 then
      local items, largest, at = {}, 0, ""
      for _, p in ipairs(parted) do
        local share = math.abs(p.dp_dis / p.dp)
        if share > largest then largest, at = share, string.format("φ %g, Q %g", p.phi, p.Q) end
        items[#items + 1] = {part = p.dp_dis, err = p.err.dp_dis, whole = p.dp,
                             where = string.format("φ %g Q %g", p.phi, p.Q)}
      end
      row(e.id, claim, e.paper,
          string.format("|δp^dis/δp| at most %.1f%% (%s), over %d steady points where δp ≠ 0 by 2σ",
                        100 * largest, at, #parted),
          negligible(items, "each |δp^dis| under 5% of |δp| ('negligible' read as under 5%)"), grid)
    else
      no_data(e.id, claim, e.paper, "δp's parts are measured by runs from 2026-12-20 on")
    end
  end
  -- delta p^el / delta p^kin at the smallest phi, Q of e.select.Q_max or
  -- less, within the paper's range
  function R.deviator_parts(e)
    local parted, list = parted_points(), {}
    local function here(p) return math.abs(p.phi - phis[1]) < 1e-9 and p.Q <= e.select.Q_max end
    for _, p in ipairs(parted) do
      if here(p) then
        local r, err = ratio(p.dp_el, p.err.dp_el, p.dp_kin, p.err.dp_kin)
        list[#list + 1] = {v = r, e = err, where = string.format("Q %g", p.Q)}
      end
    end
    local claim = fill(e.claim, {phi = phis[1]})
    for _, p in ipairs(parted) do if here(p) then read_point(p) end end
    if #list > 0 then
      local text = {}
      for _, x in ipairs(list) do text[#text + 1] = string.format("%s at %s", pm(x.v, x.e), x.where) end
      row(e.id, claim, e.paper, "δp^el/δp^kin " .. table.concat(text, "; "),
          judge_range(list, e.range[1], e.range[2], 0, nil), grid .. e.data)
    else
      no_data(e.id, claim, e.paper, "δp's parts are measured by runs from 2026-12-20 on")
    end
  end

  -- Claims with no row before issue 37 (§2), each by the rules above.
  -- Q* increases with phi (Sec. III): each step of phi between crossover fits
  -- (e.quantity: the crossovers of another part, B_p^el's by default)
  function R.Qstar_rises(e)
    local list, ups, downs, text = fits[e.quantity or "Bp_el"], 0, {}, {}
    local steps = math.max(#list - 1, 0)
    for k = 2, #list do
      local f0, f1 = list[k - 1], list[k]
      local d = math.abs(f1.p.Qstar) - math.abs(f0.p.Qstar)
      local err = math.sqrt(f1.err.Qstar ^ 2 + f0.err.Qstar ^ 2)
      -- errors a misfit scaled: Student's t at the fewer dof of the two fits
      local dof = fewer_dof(f0, f1)
      local ku, kq = k_for(dof), bonferroni_k(steps, true, dof)
      if d > ku * err then ups = ups + 1 elseif d < -kq * err then downs[#downs + 1] = f1.phi
      else  -- undecided: errors small enough for 2 sigma up, or for a step down beyond kq
        need_precision((d > 0 and ku or kq) * err / math.max(math.abs(d), 1e-300))
      end
      text[#text + 1] = string.format("φ %g→%g: %+.3g ± %.2g", f0.phi, f1.phi, d, err)
    end
    read_fits(list)
    row(e.id, e.claim, e.paper,
        steps > 0 and table.concat(text, "; ") or "fewer than two φ with a crossover fit",
        steps == 0 and {"inconclusive", "no data"}
          or {#downs > 0 and "disagree" or ups == steps and "agree" or "inconclusive",
              string.format("each step up by 2σ; one down beyond Bonferroni for %d one-sided "
                            .. "tests at 1%% (z %.2f): disagree; Student's t at the same tails "
                            .. "where a misfit scaled the fits' errors", steps,
                            bonferroni_z(math.max(steps, 1), true))}, grid .. beyond_text)
  end
  -- delta p / p "very small at high Q", at every phi: under e.value at the
  -- largest Q, by Bonferroni's z
  function R.deviator_vanishes(e)
    local items, left = {}, {}
    local kept, l = steady_only(sel({Q = Qs[#Qs], rate = slow}, "phi"))
    for _, x in ipairs(l) do left[#left + 1] = x end
    for _, p in ipairs(kept) do
      local r, err = ratio(p.dp, p.err.dp, p.Bp, p.err.Bp)
      items[#items + 1] = {v = math.abs(r), e = err, where = string.format("φ %g", p.phi)}
    end
    local kd = #items > 0 and bonferroni_z(#items, true) or K
    local over, loose, largest = {}, 0, 0
    for _, x in ipairs(items) do
      largest = math.max(largest, x.v)
      if x.v - kd * x.e > e.value then over[#over + 1] = x.where
      elseif x.v + K * x.e > e.value then
        loose = loose + 1
        need_precision(K * x.e / math.max(math.abs(e.value - x.v), 1e-300))
      end
    end
    row(e.id, fill(e.claim, {Q = Qs[#Qs]}), e.paper,
        #items > 0 and string.format("largest |δp/p| %.2f%% over %d φ", 100 * largest, #items) or "no data",
        #items == 0 and {"inconclusive", "no data"}
          or leaving({#over > 0 and "disagree" or loose == 0 and "agree" or "inconclusive",
                      string.format("under 1%% ('very small' beside the 5-12%% at small Q) by 2σ at "
                                    .. "every φ; above it beyond %.2fσ anywhere: disagree%s", kd,
                                    #over > 0 and "; above at " .. table.concat(over, ", ") or "")},
                     left), grid)
  end
  -- (sigma_dev - sigma)/sigma largest at the smallest phi and Q <= 1: the
  -- region's largest above the largest elsewhere by 2 sigma agrees; one
  -- elsewhere above the region's largest by 2 sigma disagrees; the error by
  -- the Appendix's identity, as the row above
  function R.deviator_largest(e)
    local kept = steady_only(sel({rate = slow}))
    local best, best_in, best_out
    local function inside(p) return math.abs(p.phi - phis[1]) < 1e-9 and p.Q <= e.select.Q_max end
    for _, p in ipairs(kept) do
      local x = p.dp / p.Bs
      local v = math.abs((p.sigma_dev - p.Bs) / p.Bs)
      local err = p.dp == 0 and 0 or math.abs(x) / math.sqrt(x * x + 1)
                  * math.abs(x) * math.sqrt((p.err.dp / p.dp) ^ 2 + (p.err.Bs / p.Bs) ^ 2)
      if v == v then
        local this = {v = v, e = err, p = p}
        if not best or v > best.v then best = this end
        if inside(p) then
          if not best_in or v > best_in.v then best_in = this end
        elseif not best_out or v > best_out.v then best_out = this end
      end
    end
    local function above(x, y) return x and y and x.v - y.v > K * math.sqrt(x.e ^ 2 + y.e ^ 2) end
    local verdict = above(best_in, best_out) and "agree" or above(best_out, best_in) and "disagree"
                    or "inconclusive"
    if verdict == "inconclusive" and best_in and best_out then
      need_precision(K * math.sqrt(best_in.e ^ 2 + best_out.e ^ 2)
                     / math.max(math.abs(best_in.v - best_out.v), 1e-300))
    end
    row(e.id, fill(e.claim, {phi = phis[1]}), e.paper,
        best and string.format("largest %.2f%% ± %.2g%% at φ %g, Q %g", 100 * best.v, 100 * best.e,
                               best.p.phi, best.p.Q) or "no data",
        best and {verdict, "the largest over the steady points at the smallest φ and Q ≤ 2 ('≲ 1' "
                           .. "to the next Q of the grid) above the largest elsewhere by 2σ; one "
                           .. "elsewhere above the largest there by 2σ: disagree"
                           .. (best_out and string.format("; the largest elsewhere %.2f%% ± %.2g%% "
                                                          .. "(φ %g, Q %g)", 100 * best_out.v,
                                                          100 * best_out.e, best_out.p.phi,
                                                          best_out.p.Q) or "")}
             or {"inconclusive", "no data"}, grid)
  end
  -- collisions binary above Q*, clusters below it, growing with phi
  -- (Sec. V): the share of the touching disks in clusters of three or more,
  -- f3 / (1 - cl1), at each phi's largest Q above 2 Q* and smallest Q below
  -- Q*/3; found once, and read by the first rule that asks
  local function share(p)
      local touching = 1 - p.cl1
      if not (touching > 0) then return 0 / 0, 0 / 0 end
      return p.f3 / touching, math.sqrt(p.err.f3 ^ 2 + (p.f3 / touching * p.err.cl1) ^ 2) / touching
  end
  local clusters
  local function clusters_of()
    if clusters then return table.unpack(clusters) end
    local above, below, texts = {}, {}, {}
    for _, phi in ipairs(phis) do
      local f = fit_at("Bp_el", phi)
      if f then
        local Qs_here = (steady_only(sel({phi = phi, rate = slow}, "Q")))
        local hi, lo
        for _, p in ipairs(Qs_here) do
          if p.Q > 2 * math.abs(f.p.Qstar) then hi = p end
          if not lo and p.Q < math.abs(f.p.Qstar) / 3 then lo = p end
        end
        if hi then local v, e = share(hi); if v == v then above[#above + 1] = {v = v, e = e, p = hi} end end
        if lo then local v, e = share(lo); if v == v then below[#below + 1] = {v = v, e = e, p = lo} end end
        texts[#texts + 1] = string.format("φ %g: %s above (Q %s), %s below (Q %s)", phi,
                                          hi and string.format("%.1f%%", 100 * share(hi)) or "-",
                                          hi and hi.Q or "-",
                                          lo and string.format("%.1f%%", 100 * share(lo)) or "-",
                                          lo and lo.Q or "-")
      end
    end
    clusters = {above, below, texts}
    return above, below, texts
  end
  function R.clusters_binary(e)
    local above, _, texts = clusters_of()
    local binary = 0
    for _, x in ipairs(above) do if x.v + K * x.e < e.value then binary = binary + 1 end end
    local data_text = "the share of touching disks in clusters of three or more, f3/(1 - cl1): "
                      .. (#texts > 0 and table.concat(texts, "; ") or "no crossover fits")
    row(e.id, e.claim, e.paper, data_text,
        #above == 0 and {"inconclusive", "no data"}
          or {binary == #above and "agree" or "inconclusive",
              "under 10% by 2σ at every φ's largest steady Q above 2 Q* ('essentially all' read "
              .. "as nine in ten); the paper gives no number to disagree with"}, grid)
  end
  function R.clusters_below(e)
    local above, below = clusters_of()
    local zs = {}
    for _, x in ipairs(below) do
      for _, y in ipairs(above) do
        if y.p.phi == x.p.phi then zs[#zs + 1] = (x.v - y.v) / math.sqrt(x.e ^ 2 + y.e ^ 2) end
      end
    end
    -- larger by 2 sigma at every phi agrees; smaller at any, beyond
    -- Bonferroni's one-sided z over them, disagrees
    local kz = #zs > 0 and bonferroni_z(#zs, true) or K
    local multi, fewer = 0, 0
    for _, z in ipairs(zs) do
      if z > K then multi = multi + 1 elseif z < -kz then fewer = fewer + 1 end
    end
    row(e.id, e.claim, e.paper,
        string.format("below Q*/3 above the share above 2 Q* by 2σ at %d of %d φ", multi, #zs),
        #zs == 0 and {"inconclusive", "no data"}
          or {fewer > 0 and "disagree" or multi == #zs and "agree" or "inconclusive",
              string.format("larger by 2σ at every φ with both; smaller beyond %.2fσ (Bonferroni for "
                            .. "%d one-sided tests at 1%%) at any: disagree", kz, #zs)}, grid)
  end
  function R.clusters_grow(e)
    local _, below = clusters_of()
    local s, err, n = slope_in_phi((function()
      local l = {}
      for _, x in ipairs(below) do l[#l + 1] = x.p end
      return l
    end)(), share)
    row(e.id, e.claim, e.paper,
        s == s and string.format("the share's slope in φ %s over %d φ", pm(s, err), n) or "no data",
        s == s and {s > K * err and "agree" or s < -K * err and "disagree" or "inconclusive",
                    "the slope above zero by 2σ; below zero by 2σ: disagree"}
               or {"inconclusive", "fewer than three φ below Q*/3"}, grid)
  end
  -- Each Q's curve joins the smallest Q's near jamming and peels off at
  -- phi*(Q) (the side e.side names: "below", mu, Figs. 8 and 15; "above",
  -- B_p and B_sigma, Fig. 6). Compared at the same phi, point by point, so
  -- that no curve is interpolated. e.at = "I" judges I*, which should fall
  -- as Q rises; "phi" judges phi*, which should rise.
  --
  -- Where Q's curve leaves the smallest Q's, from its largest steady phi
  -- down (a pair of points with a finite z): joined while within 2 sigma,
  -- off at the first phi beyond it. Returns the kind ("star": joined, then
  -- off on the claimed side; "never": joined at every steady phi;
  -- "already": off at its largest; "other": off the other way), the point
  -- where it left or the last it was joined at, and its largest steady point.
  local function departure(Q, q, sign)
    local top, last
    for j = #phis, 1, -1 do
      local p, b0 = pt(phis[j], Q), pt(phis[j], Qs[1])
      local z = p and b0 and not unsteady({p, b0}) and z_of(p, b0, q) or 0 / 0
      if z == z then
        top = top or p
        if math.abs(z) <= K then last = p
        elseif sign * z > K then return last and "star" or "already", p, top
        else return "other", p, top end
      end
    end
    if last then return "never", last, top end
  end
  -- What is known of each Q's star, as bounds [lo, hi] on `at` (phi*, or
  -- -I* so that both rise with Q where the claim holds): exact at a star;
  -- below the last joined point for "never" (the star lies beyond the
  -- grid's large-I end), above the largest steady point for "already".
  local function star_bounds(kind, p, top, by_I)
    local function at(x) return by_I and -x.I or x.phi end
    if kind == "star" then return at(p), at(p) end
    if kind == "never" then return -math.huge, at(p) end
    return at(top), math.huge
  end
  function R.peel_off(e)
    local q, sign, by_I = e.quantity, e.side == "below" and -1 or 1, e.at == "I"
    local order, text, never, already, other = {}, {}, {}, {}, {}
    for k = 2, #Qs do
      local kind, p, top = departure(Qs[k], q, sign)
      local Q = string.format("%g", Qs[k])
      if kind == "other" then
        other[#other + 1] = string.format("Q %s (φ %g)", Q, p.phi)
      elseif kind then
        local lo, hi = star_bounds(kind, p, top, by_I)
        order[#order + 1] = {Q = Q, lo = lo, hi = hi}
        if kind == "star" then
          text[#text + 1] = by_I and string.format("Q %s: φ* %g, I* %.2g", Q, p.phi, p.I)
                            or string.format("Q %s: φ* %g", Q, p.phi)
        elseif kind == "never" then never[#never + 1] = string.format("%s (to φ %g)", Q, p.phi)
        else already[#already + 1] = string.format("%s (from φ %g)", Q, top.phi) end
      end
    end
    -- a step is with the claim where the next Q's bounds lie wholly above,
    -- against it where wholly below; overlapping bounds and equal stars
    -- (the grid's phi) decide nothing
    local with, against, exact = 0, {}, #text
    for k = 2, #order do
      if order[k].lo > order[k - 1].hi then with = with + 1
      elseif order[k].hi < order[k - 1].lo then against[#against + 1] = "Q " .. order[k].Q end
    end
    local star = by_I and "I*" or "φ*"
    local ours = {}
    if #text > 0 then
      ours[1] = string.format("where %s first lies %s the smallest Q's by 2σ, from the largest φ down: %s",
                              e.label, e.side, table.concat(text, ", "))
    end
    if #never > 0 then ours[#ours + 1] = "joined at every steady φ: Q " .. table.concat(never, ", ") end
    if #already > 0 then
      ours[#ours + 1] = string.format("%s it already at its largest steady φ: Q %s", e.side,
                                      table.concat(already, ", "))
    end
    if #other > 0 then ours[#ours + 1] = "off the other way: " .. table.concat(other, ", ") end
    local verdict = #against == 0 and with >= 1 and #other == 0 and "agree"
                    or #against > with and "disagree" or "inconclusive"
    row(e.id, e.claim, e.paper, #ours > 0 and table.concat(ours, "; ") or "no data",
        (#order < 3 or exact == 0) and {"inconclusive", "fewer than three Q in order, or none with a " .. star}
          or {verdict,
              string.format("%s in order of Q: each Q's %s wholly %s the one before's where known "
                            .. "(joined at every steady φ: beyond the last; off at the largest: beyond "
                            .. "it), at no step wholly the other way, at one step at least; more steps "
                            .. "the other way than with it, disagree; a Q off the other way cannot agree",
                            star, star, by_I and "below" or "above")
                .. (#against > 0 and "; the other way at " .. table.concat(against, ", ") or "")}, grid)
  end
  return R
end
