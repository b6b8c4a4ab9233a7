-- account/rules/collisions.lua — the rules of the collisions' claims
-- (account/claims/collisions.lua): the collision angles P(theta) (Fig. 10,
-- with the rules of the claims on it in claims/orders.lua and
-- claims/constitutive.lua), the durations, rates and contacts (Figs.
-- 11-13).
-- Called with the account's context c (claims.lua); returns the rules by
-- name, each a function of a claim's entry that adds its row (c.row).
return function(c)
  local K, Qs, a, analysis, bonferroni_z, fast = c.K, c.Qs, c.a, c.analysis, c.bonferroni_z, c.fast
  local fill, fit_at, fmt_rates, grid, judge = c.fill, c.fit_at, c.fmt_rates, c.grid, c.judge
  local judge_range, leaving, no_data, peek = c.judge_range, c.leaving, c.no_data, c.peek
  local phis, pm, pt, ratio, read_point, row = c.phis, c.pm, c.pt, c.ratio, c.read_point, c.row
  local rule, runs, sel, slow, steady_only = c.rule, c.runs, c.sel, c.slow, c.steady_only
  local steady_or, unsteady, z_of, too_wide = c.steady_or, c.unsteady, c.z_of, c.too_wide
  local R = {}

  -- collision angles: the histogram of the runs a point stands on, at the
  -- rate judged (analysis.theta: its centres, densities, each run's, edges)
  local function angles(phi, Q)
    return analysis.theta(runs, {phi = phi, Q = Q, rate = slow,
                                 tag = a.tag ~= "none" and a.tag or nil})
  end
  -- an angle's distance from head-on, 0 to 90 (the histogram runs over 360)
  local function from_head_on(theta) return math.abs(((theta + 90) % 180) - 90) end
  -- a mean over runs, its error from their scatter, and its dof
  local function mean_and_error(values)
    local n, sum, ss = #values, 0, 0
    for _, v in ipairs(values) do sum = sum + v end
    for _, v in ipairs(values) do ss = ss + (v - sum / n) ^ 2 end
    return sum / n, math.sqrt(ss / (n - 1) / n), n - 1
  end
  -- Where P(theta)'s extreme lies (sign +1: its largest, -1: its least)
  -- among the bins `considered` (a predicate on a bin's centre), against a
  -- window (another): the window's extreme bin and the best outside it (by
  -- the runs' mean), then each run's difference between the two, paired
  -- since both come from the same runs: their mean beyond its error by
  -- Student's t at 2 sigma's tail agrees, the other way disagrees, else
  -- inconclusive. Returns the verdict, the two bins and the test in words.
  local function extreme_in(centres, per_run, considered, in_window, sign)
    local n = #per_run
    if n < 2 then return "inconclusive", nil, nil, "fewer than two runs: no error for a bin" end
    local best_in, best_out
    for i, centre in ipairs(centres) do
      if considered(centre) then
        local sum = 0
        for _, d in ipairs(per_run) do sum = sum + d[i] end
        local bin = {i = i, at = centre, v = sum / n}
        if in_window(centre) then
          if not best_in or sign * bin.v > sign * best_in.v then best_in = bin end
        elseif not best_out or sign * bin.v > sign * best_out.v then best_out = bin end
      end
    end
    if not (best_in and best_out) then return "inconclusive", best_in, best_out, "no bins to compare" end
    local differences = {}
    for k, d in ipairs(per_run) do differences[k] = sign * (d[best_in.i] - d[best_out.i]) end
    local mean, err, dof = mean_and_error(differences)
    local z, t = mean / err, c.k_for(dof)
    if not (err > 0) then return "inconclusive", best_in, best_out, "the runs do not differ: no error" end
    if math.abs(z) <= t then c.need_precision(t / math.max(math.abs(z), 1e-300)) end
    return z > t and "agree" or z < -t and "disagree" or "inconclusive", best_in, best_out,
           string.format("the window's %s bin (%g°) against the %s outside it (%g°), run by run: "
                         .. "t %+.1f against %.2f (%d dof)", sign > 0 and "largest" or "least",
                         best_in.at, sign > 0 and "largest" or "least", best_out.at, z, t, dof)
  end
  -- a claim on P(theta) at e.select.phi and one Q: read(centres, h,
  -- per_run) gives our words and the verdict, which stands where the point
  -- is steady
  local function with_histogram(e, Q, read)
    local phi = analysis.nearest(phis, e.select.phi)
    local claim = fill(e.claim, {Q = Q, phi = phi})
    local centres, h, per_run = angles(phi, Q)
    if not centres then
      no_data(e.id, claim, e.paper, "no angle histogram at the rate judged")
      return
    end
    local ours, v = read(centres, h, per_run)
    row(e.id, claim, e.paper, ours, steady_or(v, {pt(phi, Q)}), grid)
  end
  local function anywhere() return true end
  local function near_tangential(centre) return from_head_on(centre) > 90 - 20 end
  -- the paper's two limits at phi 0.78 (Fig. 10a, f), and at every phi
  -- (angles_everywhere): |cos theta| at the largest Q, peaks at +-90 at
  -- the smallest
  local COS_RESIDUAL = 0.1
  function R.angles_cos(e)
    with_histogram(e, Qs[#Qs], function(centres, h)
      local _, rel = analysis.abs_cos(centres, h)
      return string.format("rms residual of the fit %.1f%% of the mean", 100 * rel),
             rule(rel < COS_RESIDUAL, "rms residual below 10% of the mean")
    end)
  end
  function R.angles_peak(e)
    with_histogram(e, Qs[1], function(centres, _, per_run)
      local verdict, inside, outside, words = extreme_in(centres, per_run, anywhere, near_tangential, 1)
      return string.format("largest bin within 20° of ±90° at %s°, outside it at %s°",
                           inside and inside.at or "-", outside and outside.at or "-"),
             {verdict, "the largest bin within 20° of ±90°: " .. words}
    end)
  end

  -- P(theta) at the smallest Q has its least bin within 20 degrees of 0:
  -- over the half of the histogram where contacts break (-90 to 90; they
  -- begin from 90 to 270, the paper's Fig. 9), as its largest lies within
  -- 20 of +-90 (angles_peak)
  function R.angles_minimum(e)
    with_histogram(e, Qs[1], function(centres, _, per_run)
      local verdict, inside, outside, words = extreme_in(centres, per_run,
        function(centre) return centre > -90 and centre < 90 end,
        function(centre) return math.abs(centre) < 20 end, -1)
      return string.format("least bin of the breaking half within 20° of 0° at %s°, outside it at %s°",
                           inside and inside.at or "-", outside and outside.at or "-"),
             {verdict, "the least bin of the breaking half (-90° to 90°) within 20° of 0°: " .. words}
    end)
  end

  -- The tangential share of P(theta) rising as Q falls at e.select.phi
  -- (Fig. 10b-e between its two limits): the share of contacts made or
  -- broken more than 60 degrees from head-on (|cos theta| < 1/2; 13.4% for
  -- |cos theta|, a third for a flat P), each run's (of the runs the point
  -- stands on), their mean and its error from their scatter alone, at each
  -- steady Q. With a few runs that error has few degrees of freedom, so each
  -- test takes Student's t at Welch's dof for the normal tail it stands for.
  -- From the largest Q to the smallest the share rises by 2 sigma's tail; a
  -- step between neighbouring Q the other way beyond Bonferroni's one-sided
  -- 1% over the steps: disagree.
  local TANGENTIAL = {{60, 120}, {240, 300}}  -- degrees, mod 360: more than 60 from head-on
  local function tangential_share(edges, density)
    local part, all = 0, 0
    for i, d in ipairs(density) do
      local lo, hi = edges[i], edges[i + 1]
      all = all + d * (hi - lo)
      for _, span in ipairs(TANGENTIAL) do
        for shift = -360, 360, 360 do
          part = part + d * math.max(0, math.min(hi, span[2] + shift) - math.max(lo, span[1] + shift))
        end
      end
    end
    return part / all
  end
  -- x's mean above y's over their combined error, the two from different
  -- runs, and Welch's degrees of freedom
  local function apart(x, y)
    local v1, v2 = x.e ^ 2, y.e ^ 2
    return (x.v - y.v) / math.sqrt(v1 + v2), (v1 + v2) ^ 2 / (v1 ^ 2 / x.dof + v2 ^ 2 / y.dof)
  end
  function R.tangential_share(e)
    local phi = analysis.nearest(phis, e.select.phi)
    local claim = fill(e.claim, {phi = phi})
    local shares, left, text = {}, {}, {}
    for _, Q in ipairs(Qs) do
      local p = pt(phi, Q)
      local _, _, per_run, edges = angles(phi, Q)
      if p and unsteady({p}) then left[#left + 1] = string.format("φ %g Q %g", phi, Q)
      elseif p and per_run and #per_run >= 2 then
        local values = {}
        for k, d in ipairs(per_run) do values[k] = tangential_share(edges, d) end
        local v, err, dof = mean_and_error(values)
        shares[#shares + 1] = {Q = Q, v = v, e = err, dof = dof}
        text[#text + 1] = string.format("Q %g: %s (%d runs)", Q, pm(100 * v, 100 * err), #values)
      end
    end
    if #shares < 3 then
      no_data(e.id, claim, e.paper, string.format("fewer than three steady Q with angle histograms of "
                                                  .. "two runs or more at φ %g", phi))
      return
    end
    local z_ends, dof_ends = apart(shares[1], shares[#shares])
    local t_ends = c.k_for(dof_ends)
    local steps, against = #shares - 1, {}
    for k = 2, #shares do
      local z, dof = apart(shares[k - 1], shares[k])
      local t = c.bonferroni_k(steps, true, dof)
      if z < -t then
        against[#against + 1] = string.format("Q %g→%g (t %+.1f beyond %.1f at %.1f dof)", shares[k - 1].Q,
                                              shares[k].Q, z, t, dof)
      end
    end
    row(e.id, claim, e.paper,
        "the share more than 60° from head-on, %: " .. table.concat(text, ", ")
          .. string.format("; Q %g over Q %g: t %+.1f against %.2f (%.1f dof)", shares[1].Q,
                           shares[#shares].Q, z_ends, t_ends, dof_ends),
        leaving({#against > 0 and "disagree" or z_ends > t_ends and "agree" or "inconclusive",
                 string.format("the smallest steady Q's share above the largest's by Student's t at "
                               .. "2σ's one-sided tail (errors: the runs' scatter, Welch's dof); a step "
                               .. "between neighbouring Q the other way beyond Student's t at 1%%/%d "
                               .. "one-sided (Bonferroni for the steps): disagree%s", steps,
                               #against > 0 and "; at " .. table.concat(against, ", ") or "")},
                left), grid)
  end

  -- P(theta) at the largest Q has its largest bin within 20 degrees of 0 (or
  -- 180): the head-on collision the most likely
  function R.angles_mode(e)
    with_histogram(e, Qs[#Qs], function(centres, _, per_run)
      -- each run's bins at theta, -theta, 180 - theta and 180 + theta
      -- averaged (the symmetry of a |cos| profile), which halves the noise
      -- of one bin: a histogram in the distance from head-on
      local distances, index = {}, {}
      for i, centre in ipairs(centres) do
        local d = math.floor(10 * from_head_on(centre) + 0.5) / 10
        if not index[d] then distances[#distances + 1] = d; index[d] = #distances end
      end
      local folded = {}
      for k, h in ipairs(per_run) do
        local sum, n = {}, {}
        for i, centre in ipairs(centres) do
          local j = index[math.floor(10 * from_head_on(centre) + 0.5) / 10]
          sum[j], n[j] = (sum[j] or 0) + h[i], (n[j] or 0) + 1
        end
        folded[k] = {}
        for j = 1, #distances do folded[k][j] = sum[j] / n[j] end
      end
      local verdict, inside, outside, words = extreme_in(distances, folded, anywhere,
                                                         function(d) return d < 20 end, 1)
      return string.format("largest within 20° of head-on at %s°, outside it at %s° (the four images "
                           .. "of a bin averaged)", inside and inside.at or "-", outside and outside.at or "-"),
             {verdict, "the largest within 20° of head-on (0° or 180°): " .. words}
    end)
  end

  -- P(theta) similar at other phi (Fig. 10): at every phi, |cos| at the
  -- largest Q and peaks at +-90 at the smallest, where both are steady
  function R.angles_everywhere(e)
    local good, bad, weak, parts = 0, {}, {}, {}
    for _, phi in ipairs(phis) do
      local hi_p, lo_p = pt(phi, Qs[#Qs]), pt(phi, Qs[1])
      local c1, h1 = angles(phi, Qs[#Qs])
      local c2, _, per_run = angles(phi, Qs[1])
      if c1 and c2 and hi_p and lo_p and not unsteady({hi_p, lo_p}) then
        local _, rel = analysis.abs_cos(c1, h1)
        local peak, inside = extreme_in(c2, per_run, anywhere, near_tangential, 1)
        if rel < COS_RESIDUAL and peak == "agree" then good = good + 1
        elseif rel >= COS_RESIDUAL or peak == "disagree" then bad[#bad + 1] = string.format("φ %g", phi)
        else weak[#weak + 1] = string.format("φ %g", phi) end
        parts[#parts + 1] = string.format("φ %g: %.1f%%, %s°", phi, 100 * rel, inside and inside.at or "-")
      end
    end
    row(e.id, e.claim, e.paper, #parts > 0 and "the |cos| fit's rms residual, the smallest Q's largest bin: "
                                .. table.concat(parts, "; ") or "no data",
        #parts == 0 and {"inconclusive", "no φ with both steady and histograms"}
          or {#bad > 0 and "disagree" or good >= 2 and #weak == 0 and "agree" or "inconclusive",
              "both rules of the φ 0.78 rows (residual under 10%, the largest bin within 20° of "
                .. "±90° beyond the largest outside by Student's t) at every φ with both steady, two "
                .. "φ or more"
                .. (#bad > 0 and "; not at " .. table.concat(bad, ", ") or "")
                .. (#weak > 0 and "; undecided at " .. table.concat(weak, ", ") or "")}, grid)
  end

  -- durations, rates, contacts at phi = 0.78
  -- tau_dur at each Q of e.select.Q_min or more within the paper's range
  function R.duration_range(e)
    local phi = analysis.nearest(phis, e.select.phi)
    local values, parts, tau_left = {}, {}, {}
    for _, Q in ipairs(Qs) do
      if Q >= e.select.Q_min then
        local p = pt(phi, Q)
        if p and unsteady({p}) then tau_left[#tau_left + 1] = string.format("φ %g Q %g", phi, Q)
        elseif p then
          parts[#parts + 1] = string.format("%s at Q %g", pm(p.tau_dur, p.err.tau_dur), Q)
          values[#values + 1] = {v = p.tau_dur, e = p.err.tau_dur, where = string.format("Q %g", Q)}
        end
      end
    end
    row(e.id, fill(e.claim, {phi = phi}), e.paper, table.concat(parts, "; "),
        leaving(judge_range(values, e.range[1], e.range[2], 0, nil), tau_left), grid .. e.data)
  end
  -- tau_dur at the smallest Q over the largest: e.value or more within 2 sigma
  function R.duration_rise(e)
    local phi = analysis.nearest(phis, e.select.phi)
    local p1, p2 = pt(phi, Qs[1]), pt(phi, Qs[#Qs])
    if p1 and p2 then
      local r, err = ratio(p1.tau_dur, p1.err.tau_dur, p2.tau_dur, p2.err.tau_dur)
      row(e.id, e.claim, e.paper,
          string.format("τ_dur(Q %g) / τ_dur(Q %g) = %s", Qs[1], Qs[#Qs], pm(r, err)),
          steady_or({r + K * err < e.value and "disagree" or too_wide(err, r) and "inconclusive"
                       or "agree", "the ratio reaches 100 within 2σ, its 2σ at most 10% of it"},
                    {p1, p2}), grid)
    else
      no_data(e.id, e.claim, e.paper,
              string.format("φ %g lacks Q %g or %g at the rate judged", phi, Qs[1], Qs[#Qs]))
    end
  end
  -- "varies little with the rate" (Fig. 11a, rates 1e-4 to 1e-6): each
  -- slower rung against the one above, at every Q with both steady
  function R.duration_rate(e)
    local phi = analysis.nearest(phis, e.select.phi)
    local moved, left, compared, used, loose = {}, {}, {}, {}, {}
    local ladder = {fast, slow, slow / 10}
    for _, Q in ipairs(Qs) do
      for k = 2, #ladder do
        local q1, q2 = pt(phi, Q, ladder[k - 1]), pt(phi, Q, ladder[k])
        if q1 and q2 and unsteady({q1, q2}) then
          left[#left + 1] = string.format("Q %g at %g/%g", Q, ladder[k - 1], ladder[k])
        elseif q1 and q2 then
          used[k - 1], used[k] = true, true
          local r, err = ratio(q1.tau_dur, q1.err.tau_dur, q2.tau_dur, q2.err.tau_dur)
          compared[#compared + 1] = {r = r, err = err, Q = Q, q1 = q1, q2 = q2, from = ladder[k - 1],
                                 to = ladder[k]}
        end
      end
    end
    local n = #compared
    local kz = n > 0 and bonferroni_z(n) or K  -- each pair may move: Bonferroni over them
    for _, x in ipairs(compared) do
      local where = string.format("Q %g (%g → %g)", x.Q, x.from, x.to)
      if not (x.r == x.r and x.err == x.err) then loose[#loose + 1] = where .. ", an error unknown"
      elseif math.abs(x.r - 1) > e.allowance + kz * x.err then
        moved[#moved + 1] = string.format("Q %g: %.3g → %.3g (%g → %g)", x.Q, x.q1.tau_dur,
                                          x.q2.tau_dur, x.from, x.to)
      elseif K * x.err > e.allowance then loose[#loose + 1] = where end  -- 2σ beyond the 20%
    end
    local rungs = {}
    for k = #ladder, 1, -1 do if used[k] then rungs[#rungs + 1] = ladder[k] end end
    row(e.id, fill(e.claim, {phi = phi, rates = fmt_rates(rungs)}),
        e.paper, #moved == 0 and string.format("within 20%% + %.2fσ in all %d pairs of rungs", kz, n)
                              or string.format("moves by more than 20%% + %.2fσ in %d of %d pairs (%s)",
                                               kz, #moved, n, table.concat(moved, "; ")),
        n == 0 and {"inconclusive", "no data"}
          or leaving({#moved > 0 and "disagree" or #loose > 0 and "inconclusive" or "agree",
                      string.format("each rung within 20%% + %.2fσ of the one above (Bonferroni for %d "
                                    .. "pairs at 1%%; 'little' on the paper's log axis of two "
                                    .. "decades), 2σ itself within the 20%%", kz, n)
                        .. (#loose > 0 and "; not decided at " .. table.concat(loose, ", ") or "")},
                     left),
        string.format("%s, rates %s", a.data, fmt_rates(rungs)))
  end
  -- the slopes of nu_coll and Z in the rate: one rule for both. Over the
  -- paper's two decades of rate a slope off by 0.03 moves a curve by 15%,
  -- about what its log-log figures resolve: that is the allowance.
  local RATE_ALLOWANCE = 0.03
  local function rate_slope(p1, p2, q)
    local s = math.log(p1[q] / p2[q]) / math.log(p1.rate / p2.rate)
    local err = math.sqrt((p1.err[q] / p1[q]) ^ 2 + (p2.err[q] / p2[q]) ^ 2)
                / math.abs(math.log(p1.rate / p2.rate))
    return s, err
  end
  -- above Q*: the largest Q above 2 Q*(phi) (B_p^el) with both rates steady
  local function big_Q(phi)
    local f_here = fit_at("Bp_el", phi)
    for k = #Qs, 1, -1 do
      local p1, p2 = peek(phi, Qs[k], fast), peek(phi, Qs[k], slow)
      if f_here and Qs[k] > 2 * math.abs(f_here.p.Qstar) and p1 and p2 and not unsteady({p1, p2}) then
        return Qs[k]
      end
    end
  end
  -- e.quantity proportional to the rate above Q* (slope 1)
  function R.rate_linear(e)
    local phi = analysis.nearest(phis, e.select.phi)
    local big = big_Q(phi)
    local p1, p2
    if big then p1, p2 = pt(phi, big, fast), pt(phi, big, slow) end
    if not big then
      no_data(e.id, string.format("%s ∝ rate for Q > Q* (φ %g)", e.label, phi), e.paper,
              "no Q above 2 Q* with both rates steady")
    elseif p1 and p2 then
      local s, err = rate_slope(p1, p2, e.quantity)
      row(e.id, fill(e.claim, {label = e.label, phi = phi, Q = big}), e.paper,
          string.format("d ln %s / d ln rate = %s (rates %g and %g)", e.label, pm(s, err), fast, slow),
          steady_or(judge{ours = s, err = err, paper = 1, allowance = RATE_ALLOWANCE,
                          why = "15% over two decades, what a log-log figure resolves"}, {p1, p2}),
          string.format("%s, rates %g and %g", a.data, fast, slow))
    else
      no_data(e.id, fill(e.claim, {label = e.label, phi = phi, Q = big}), e.paper,
              string.format("needs the rates %g and %g at Q %g", fast, slow, big))
    end
  end
  -- ... at every Q above 2 Q* (B_p^el) with both rates steady, each test at
  -- Bonferroni's z for them all, the same allowance
  function R.rate_linear_every(e)
    local phi = analysis.nearest(phis, e.select.phi)
    local claim = fill(e.claim, {label = e.label, phi = phi})
    local f = fit_at("Bp_el", phi)
    local tests, left = {}, {}
    for _, Q in ipairs(Qs) do
      if f and Q > 2 * math.abs(f.p.Qstar) then
        local p1, p2 = pt(phi, Q, fast), pt(phi, Q, slow)
        if p1 and p2 and unsteady({p1, p2}) then left[#left + 1] = string.format("φ %g Q %g", phi, Q)
        elseif p1 and p2 then
          local s, err = rate_slope(p1, p2, e.quantity)
          if s == s and err == err then tests[#tests + 1] = {Q = Q, s = s, err = err} end
        end
      end
    end
    if #tests < 2 then
      no_data(e.id, claim, e.paper, f and "fewer than two Q above 2 Q* with both rates steady"
                                      or string.format("no crossover fit at φ %g", phi))
      return
    end
    local kz, off, parts = bonferroni_z(#tests), {}, {}
    for _, t in ipairs(tests) do
      parts[#parts + 1] = string.format("Q %g: %s", t.Q, pm(t.s, t.err))
      if math.abs(t.s - 1) > kz * t.err + RATE_ALLOWANCE then off[#off + 1] = string.format("Q %g", t.Q) end
    end
    row(e.id, claim, e.paper,
        string.format("d ln %s / d ln rate (rates %g and %g): %s", e.label, fast, slow,
                      table.concat(parts, ", ")),
        leaving({#off > 0 and "disagree" or "agree",
                 string.format("|slope - 1| ≤ %.2fσ (Bonferroni for %d tests at 1%%) + %g at each Q "
                               .. "(the allowance above)%s", kz, #tests, RATE_ALLOWANCE,
                               #off > 0 and "; beyond at " .. table.concat(off, ", ") or "")}, left),
        string.format("%s, rates %g and %g", a.data, fast, slow))
  end
  -- ... and slower than linear below Q*, at the smallest Q
  function R.rate_sublinear(e)
    local phi = analysis.nearest(phis, e.select.phi)
    local p1, p2 = pt(phi, Qs[1], fast), pt(phi, Qs[1], slow)
    if p1 and p2 then
      local s, err = rate_slope(p1, p2, e.quantity)
      row(e.id, fill(e.claim, {label = e.label, phi = phi, Q = Qs[1]}), e.paper,
          string.format("d ln %s / d ln rate = %s (rates %g and %g)", e.label, pm(s, err), fast, slow),
          steady_or({s + K * err < 1 - RATE_ALLOWANCE and "agree"
                       or s - K * err >= 1 - RATE_ALLOWANCE and "disagree"
                       or "inconclusive", "below 1 - 0.03 (the allowance above) by 2σ; at or "
                       .. "above it by 2σ: disagree"}, {p1, p2}),
          string.format("%s, rates %g and %g", a.data, fast, slow))
    else
      no_data(e.id, fill(e.claim, {label = e.label, phi = phi, Q = Qs[1]}), e.paper,
              string.format("needs the rates %g and %g at Q %g", fast, slow, Qs[1]))
    end
  end
  -- bagnold's tau_dur is the number-weighted mean over contacts begun and
  -- ended in the window, for which <Z> = 2 tau nu is Little's law (cause D):
  -- the row checks the bookkeeping and could not fail as a test of the paper
  function R.little(e)
    local lo, hi = math.huge, 0
    for _, p in ipairs(sel({rate = slow})) do
      local r = p.Z / (2 * p.tau_dur * p.nu_coll)
      if r == r then lo, hi = math.min(lo, r), math.max(hi, r) end
    end
    row(e.id, e.claim, e.paper, string.format("⟨Z⟩/(2τν) from %.3f to %.3f", lo, hi),
        {"inconclusive", "an identity of the number-weighted mean (Little's law, cause D): within "
                         .. "10% everywhere checks the counting, and could not have failed"}, grid)
  end
  -- Z / rate independent of the rate above Q*, at several phi (Fig. 13b):
  -- at each phi the largest Q above twice its Q* (B_p^el) with both the
  -- rate judged and the one a decade below, both steady (e.quantity, e.label:
  -- another rate than Z's, nu_coll's)
  function R.Z_rate_above(e)
    local verdicts, parts2, left = {}, {}, {}
    -- at e.select.phi alone (one phi is then enough), or at every phi (two or more)
    local at = e.select and {analysis.nearest(phis, e.select.phi)} or phis
    local enough = e.select and 1 or 2
    for _, ph in ipairs(at) do
      local f = fit_at("Bp_el", ph)
      local judged, wanted = false, nil
      for k = #Qs, 1, -1 do
        local Q = Qs[k]
        local p1, p2 = peek(ph, Q, slow), peek(ph, Q, slow / 10)  -- where both rates are
        if f and Q > 2 * math.abs(f.p.Qstar) and p1 and not p2 then wanted = wanted or Q end
        if f and Q > 2 * math.abs(f.p.Qstar) and p1 and p2 then
          read_point(p1)
          read_point(p2)
          if unsteady({p1, p2}) then left[#left + 1] = string.format("φ %g Q %g", ph, Q)
          else  -- the largest steady one
            local s, err = rate_slope(p1, p2, e.quantity or "Z")
            local v = judge{ours = s, err = err, paper = 1, allowance = RATE_ALLOWANCE, why = "as above"}
            verdicts[#verdicts + 1] = v[1]
            parts2[#parts2 + 1] = string.format("φ %g Q %g: %s", ph, Q, pm(s, err))
            judged = true
            break
          end
        end
      end
      -- none to judge: the slower rung at the largest Q above 2 Q* is what it lacks
      if not judged and wanted then pt(ph, wanted, slow / 10) end
    end
    local worst = #verdicts < enough and "inconclusive" or "agree"
    for _, v in ipairs(verdicts) do
      if v == "disagree" then worst = "disagree" elseif v ~= "agree" and worst == "agree" then
        worst = "inconclusive"
      end
    end
    row(e.id, e.claim, e.paper,
        #parts2 > 0 and string.format("d ln %s / d ln rate, rates %g and %g: %s", e.label or "⟨Z⟩",
                                      slow, slow / 10,
                                      table.concat(parts2, "; "))
                    or (#left > 0 and "no steady φ with a Q above 2 Q* at two rates"
                                      or "no φ with a Q above 2 Q* at two rates"),
        leaving({worst, "slope 1 within 2σ + 0.03 at each φ (the largest Q above 2 Q*(φ) with both "
                        .. "rates steady), "
                        .. (enough == 1 and "at φ " .. at[1] or "at two φ or more")
                        .. (enough == 2 and #verdicts == 1 and "; one φ only" or "")},
                left), string.format("%s, rates %g and %g", a.data, slow, slow / 10))
  end
  -- <Z> non-monotonic in Q (Fig. 13b, several phi): at each phi, a Q inside
  -- the range below both ends by 2 sigma, or the smallest at an end
  function R.Z_minimum(e)
    local inside_n, end_n, zparts, zleft = 0, 0, {}, {}
    for _, ph in ipairs(phis) do
      local z, z_left = steady_only(sel({phi = ph, rate = slow}, "Q"))
      for _, x in ipairs(z_left) do zleft[#zleft + 1] = x end
      if #z >= 3 then
        local imin = 1
        for i, p in ipairs(z) do if p.Z < z[imin].Z then imin = i end end
        local m = z[imin]
        local inside = imin > 1 and imin < #z
        if inside and -z_of(m, z[1], "Z") > K and -z_of(m, z[#z], "Z") > K then
          inside_n = inside_n + 1
        elseif not inside then  -- at an end, and below its neighbour inside by 2 sigma
          local next_in = imin == 1 and z[2] or z[#z - 1]
          if -z_of(m, next_in, "Z") > K then end_n = end_n + 1 end
        end
        zparts[#zparts + 1] = string.format("φ %g: least at Q %g", ph, m.Q)
      end
    end
    row(e.id, e.claim, e.paper,
        #zparts > 0 and string.format("a minimum inside, below both ends by 2σ, at %d φ; the least "
                                      .. "at an end at %d (%s)", inside_n, end_n,
                                      table.concat(zparts, "; ")) or "no data",
        leaving({inside_n >= 2 and end_n == 0 and "agree" or end_n > inside_n and "disagree"
                   or "inconclusive", "inside and below both ends by 2σ at two φ or more, at an "
                   .. "end (below the next Q by 2σ) at none; at an end at more φ than inside: "
                   .. "disagree"}, zleft), grid)
  end
  -- <Z> -> 0 as the rate -> 0, below Q* and above it: each pair of
  -- neighbouring rungs (the rung above and the rate judged, the rate judged
  -- and a decade below), both steady, <Z> smaller at the slower by 2 sigma
  function R.Z_vanishes(e)
    local falls, against, pairs, regions = 0, {}, 0, {}
    local comparedlist = {}
    for _, ph in ipairs(phis) do
      local f = fit_at("Bp_el", ph)
      for _, Q in ipairs(Qs) do
        for _, rr in ipairs{{fast, slow}, {slow, slow / 10}} do
          local p1, p2 = peek(ph, Q, rr[1]), peek(ph, Q, rr[2])  -- where both rungs are
          if p1 and p2 then
            read_point(p1)
            read_point(p2)
            if not unsteady({p1, p2}) then comparedlist[#comparedlist + 1] = {p1, p2, f} end
          end
        end
      end
    end
    local kz = #comparedlist > 0 and bonferroni_z(#comparedlist, true) or K
    for _, x in ipairs(comparedlist) do
      local p1, p2, f = x[1], x[2], x[3]
      pairs = pairs + 1
      local zz = z_of(p1, p2, "Z")  -- faster minus slower
      if zz > K then
        falls = falls + 1
        if f then regions[p1.Q < math.abs(f.p.Qstar) and "below" or "above"] = true end
      elseif zz < -kz then
        against[#against + 1] = string.format("φ %g Q %g %g→%g", p1.phi, p1.Q, p1.rate, p2.rate)
      end
    end
    row(e.id, e.claim, e.paper,
        string.format("smaller at the slower rung by 2σ in %d of %d pairs of rungs%s", falls, pairs,
                      #against > 0 and "; larger beyond " .. string.format("%.2fσ", kz) .. " at "
                        .. table.concat(against, ", ") or ""),
        pairs == 0 and {"inconclusive", "no data"}
          or {#against > 0 and "disagree" or (falls == pairs and regions.below and regions.above)
                and "agree" or "inconclusive",
              string.format("every pair of steady neighbouring rungs (%g/%g, %g/%g) falls by 2σ, "
                            .. "with pairs below and above Q*; one rising beyond %.2fσ (Bonferroni "
                            .. "for %d one-sided tests at 1%%): disagree", fast, slow, slow,
                            slow / 10, kz, pairs)},
        string.format("%s, rates %g, %g, %g", a.data, fast, slow, slow / 10))
  end
  -- Fig. 13b below Q*: <Z>/rate at a decade below the rate judged lies above
  -- its value at the rate judged (<Z> falls slower than the rate): at each
  -- phi with both rungs, the smallest steady Q below Q*/2
  function R.Z_rate_below(e)
    local above_n, flat_n, bparts = 0, 0, {}
    for _, ph in ipairs(phis) do
      local f = fit_at("Bp_el", ph)
      for _, Q in ipairs(Qs) do
        local p1, p2 = peek(ph, Q, slow), peek(ph, Q, slow / 10)  -- where both rates are
        if f and Q < math.abs(f.p.Qstar) / 2 and p1 and p2 then
          read_point(p1)
          read_point(p2)
        end
        if f and Q < math.abs(f.p.Qstar) / 2 and p1 and p2 and not unsteady({p1, p2}) then
          local s, err = rate_slope(p2, p1, "Z")
          bparts[#bparts + 1] = {where = string.format("φ %g Q %g: slope %s", ph, Q, pm(s, err)),
                                 s = s, err = err}
          break
        end
      end
    end
    -- below 1 by 2 sigma at two phi or more agrees; above 1 at any phi, at
    -- Bonferroni's one-sided z over the phi tested, disagrees
    local kz = #bparts > 0 and bonferroni_z(#bparts, true) or K
    for k, x in ipairs(bparts) do
      if x.s < 1 - K * x.err then above_n = above_n + 1
      elseif x.s > 1 + kz * x.err then flat_n = flat_n + 1 end
      bparts[k] = x.where
    end
    row(e.id, e.claim, e.paper,
        #bparts > 0 and "d ln ⟨Z⟩ / d ln rate: " .. table.concat(bparts, "; ") or "no data",
        #bparts == 0 and {"inconclusive", "no φ with a steady Q below Q*/2 at both rates"}
          or {above_n >= 2 and flat_n == 0 and "agree" or flat_n > 0 and "disagree" or "inconclusive",
              string.format("the slope below 1 by 2σ (⟨Z⟩/rate larger at the slower rate) at two φ "
                            .. "or more, the smallest steady Q below Q*/2 at each; above 1 by %.2fσ "
                            .. "(Bonferroni for %d one-sided tests at 1%%) anywhere: disagree", kz,
                            #bparts)},
        string.format("%s, rates %g and %g", a.data, slow, slow / 10))
  end

  return R
end
