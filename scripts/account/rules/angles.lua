-- account/rules/angles.lua — the rules of the claims on the collision
-- angles P(theta) at phi 0.78 (Fig. 10: account/claims/angles.lua, and
-- those of claims/orders.lua and claims/constitutive.lua): its two limits,
-- its minimum, mode and tangential share, and its likeness at other phi.
-- Called with the account's context c (claims.lua); returns the rules by
-- name, each a function of a claim's entry that adds its row (c.row).
return function(c)
  local Qs, a, analysis, fill, grid, leaving = c.Qs, c.a, c.analysis, c.fill, c.grid, c.leaving
  local no_data, phis, pm, pt, row, rule = c.no_data, c.phis, c.pm, c.pt, c.row, c.rule
  local runs, slow, steady_or, unsteady = c.runs, c.slow, c.steady_or, c.unsteady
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
  -- at each steady Q of phi with two runs or more: the share, its error
  -- and dof; the points left out; the shares in words
  local function shares_at(phi)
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
    return shares, left, text
  end
  function R.tangential_share(e)
    local phi = analysis.nearest(phis, e.select.phi)
    local claim = fill(e.claim, {phi = phi})
    local shares, left, text = shares_at(phi)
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

  -- each run's bins at theta, -theta, 180 - theta and 180 + theta averaged
  -- (the symmetry of a |cos| profile, which halves the noise of one bin):
  -- the bins' distances from head-on, and each run's histogram in them
  local function fold_by_head_on(centres, per_run)
    local function key(centre) return math.floor(10 * from_head_on(centre) + 0.5) / 10 end
    local distances, index = {}, {}
    for _, centre in ipairs(centres) do
      local d = key(centre)
      if not index[d] then distances[#distances + 1] = d; index[d] = #distances end
    end
    local folded = {}
    for k, h in ipairs(per_run) do
      local sum, n = {}, {}
      for i, centre in ipairs(centres) do
        local j = index[key(centre)]
        sum[j], n[j] = (sum[j] or 0) + h[i], (n[j] or 0) + 1
      end
      folded[k] = {}
      for j = 1, #distances do folded[k][j] = sum[j] / n[j] end
    end
    return distances, folded
  end
  -- P(theta) at the largest Q has its largest bin within 20 degrees of 0 (or
  -- 180): the head-on collision the most likely
  function R.angles_mode(e)
    with_histogram(e, Qs[#Qs], function(centres, _, per_run)
      local distances, folded = fold_by_head_on(centres, per_run)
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

  return R
end
