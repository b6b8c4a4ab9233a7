-- account/rules/collisions.lua — the rules of the collisions' claims
-- (account/claims/collisions.lua): the durations, rates and contacts
-- (Figs. 11-13); the collision angles' are in rules/angles.lua.
-- Called with the account's context c (claims.lua); returns the rules by
-- name, each a function of a claim's entry that adds its row (c.row).
return function(c)
  local K, Qs, a, analysis, bonferroni_z, fast = c.K, c.Qs, c.a, c.analysis, c.bonferroni_z, c.fast
  local fill, fit_at, fmt_rates, grid, judge = c.fill, c.fit_at, c.fmt_rates, c.grid, c.judge
  local judge_range, leaving, no_data, peek = c.judge_range, c.leaving, c.no_data, c.peek
  local phis, pm, pt, ratio, read_point, row = c.phis, c.pm, c.pt, c.ratio, c.read_point, c.row
  local sel, slow, steady_only, steady_or = c.sel, c.slow, c.steady_only, c.steady_or
  local unsteady, z_of, too_wide, need_precision = c.unsteady, c.z_of, c.too_wide, c.need_precision
  local R = {}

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
  -- about what its log-log figures resolve: that is the allowance. The rows
  -- compare two rates a decade apart, over which 0.03 is 7%: stricter than
  -- the figures, and kept so (it was set before the rows were seen).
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
                          resolution = RATE_ALLOWANCE,
                          why = "15% over the paper's two decades of rate, what a log-log figure "
                                .. "resolves; 7% over the decade compared"}, {p1, p2}),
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
    local kz, off, parts, loose = bonferroni_z(#tests), {}, {}, false
    for _, t in ipairs(tests) do
      parts[#parts + 1] = string.format("Q %g: %s", t.Q, pm(t.s, t.err))
      if math.abs(t.s - 1) > kz * t.err + RATE_ALLOWANCE then off[#off + 1] = string.format("Q %g", t.Q)
      elseif K * t.err > RATE_ALLOWANCE then  -- too wide to see a departure the figure would
        loose = true
        need_precision(K * t.err / RATE_ALLOWANCE)
      end
    end
    row(e.id, claim, e.paper,
        string.format("d ln %s / d ln rate (rates %g and %g): %s", e.label, fast, slow,
                      table.concat(parts, ", ")),
        leaving({#off > 0 and "disagree" or loose and "inconclusive" or "agree",
                 string.format("|slope - 1| ≤ %.2fσ (Bonferroni for %d tests at 1%%) + %g at each Q "
                               .. "(the allowance above), 2σ within it%s", kz, #tests, RATE_ALLOWANCE,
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
            local v = judge{ours = s, err = err, paper = 1, allowance = RATE_ALLOWANCE,
                            resolution = RATE_ALLOWANCE, why = "as above"}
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
    local steady_pairs = {}
    for _, ph in ipairs(phis) do
      local f = fit_at("Bp_el", ph)
      for _, Q in ipairs(Qs) do
        for _, rr in ipairs{{fast, slow}, {slow, slow / 10}} do
          local p1, p2 = peek(ph, Q, rr[1]), peek(ph, Q, rr[2])  -- where both rungs are
          if p1 and p2 then
            read_point(p1)
            read_point(p2)
            if not unsteady({p1, p2}) then steady_pairs[#steady_pairs + 1] = {p1, p2, f} end
          end
        end
      end
    end
    local kz = #steady_pairs > 0 and bonferroni_z(#steady_pairs, true) or K
    for _, x in ipairs(steady_pairs) do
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
