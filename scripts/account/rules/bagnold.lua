-- account/rules/bagnold.lua — the rules of the claims (account/claims/
-- bagnold.lua) of B independent of Q below Q*, the curves of all Q closing
-- in on a common one (Figs. 5, 6, 8), beta_eff, mu_J, the collision
-- angles, and the durations, rates and contacts.
-- Called with the account's context c (claims.lua); returns the rules by
-- name, each a function of a claim's entry that adds its row (c.row), and
-- adds to c what later rules use.
return function(c)
  local K, Qs, a, analysis, bonferroni_words = c.K, c.Qs, c.a, c.analysis, c.bonferroni_words
  local bonferroni_z, closing_in, common_curve = c.bonferroni_z, c.closing_in, c.common_curve
  local fast, fill, fit_at, fmt_rates, grid = c.fast, c.fill, c.fit_at, c.fmt_rates, c.grid
  local judge, judge_range, leaving, no_data, peek = c.judge, c.judge_range, c.leaving, c.no_data, c.peek
  local phi_top, phis, pm, points, pt, ratio = c.phi_top, c.phis, c.pm, c.points, c.pt, c.ratio
  local read_point, row, rule, runs = c.read_point, c.row, c.rule, c.runs
  local sel, slope, slow, steady_only = c.sel, c.slope, c.slow, c.steady_only
  local steady_or, unsteady, within, z_of = c.steady_or, c.unsteady, c.within, c.z_of
  local R = {}

  -- B independent of Q below Q*: the central claim. At each phi, the points
  -- with Q at most a third of that phi's Q* (from B_p^el) against their mean
  function R.flat_below_Qstar(e)
    local parts, bad, n = {}, {}, 0
    for _, phi in ipairs(phis) do
      local f = fit_at("Bp_el", phi)
      if f then
        local below = {}
        for _, p in ipairs((steady_only(sel({phi = phi, rate = slow}, "Q")))) do
          if p.Q <= math.abs(f.p.Qstar) / 3 then below[#below + 1] = p end
        end
        if #below >= 2 then
          for _, q in ipairs(e.quantity) do
            local sw, swx = 0, 0
            for _, p in ipairs(below) do
              sw, swx = sw + 1 / p.err[q] ^ 2, swx + p[q] / p.err[q] ^ 2
            end
            local mean, chi2 = swx / sw, 0
            for _, p in ipairs(below) do chi2 = chi2 + ((p[q] - mean) / p.err[q]) ^ 2 end
            local dof = #below - 1
            n = n + 1
            -- chi2 beyond its 99.9% point for dof: rough, chi2 > dof + 4.5 sqrt(2 dof)
            if chi2 > dof + 4.5 * math.sqrt(2 * dof) then
              bad[#bad + 1] = string.format("%s at φ %g (χ² %.1f on %d)", q, phi, chi2, dof)
            end
          end
          parts[#parts + 1] = string.format("φ %g: %d Q ≤ %.2g", phi, #below, math.abs(f.p.Qstar) / 3)
        end
      end
    end
    row(e.id, e.claim, e.paper,
        n == 0 and "no data" or #bad == 0 and string.format("constant within errors in all %d tests (%s)", n,
                                    table.concat(parts, "; "))
                   or string.format("%d of %d tests not constant: %s", #bad, n, table.concat(bad, "; ")),
        n == 0 and {"inconclusive", "fewer than two Q below Q*/3 at every φ"}
          or rule(#bad == 0, "χ² about the weighted mean of the points with Q ≤ Q*/3 below "
                  .. "dof + 4.5 sqrt(2 dof), about its 99.9% point"),
        grid)
  end

  -- Figs. 6 and 8: "the several smallest values of Q" overlap at every phi.
  -- They are read as the Q at which every pair's collision is completely
  -- inelastic (e = 0, below Q_d = 0.564; the paper's 0.1, 0.2, 0.5), or
  -- the two smallest where fewer than two are; each is tested against the
  -- smallest at every phi.
  local function perfectly_inelastic(Q)
    for _, pair in ipairs{"ss", "sb", "bb"} do
      if bagnold.collide{pair = pair, Q = Q}.e_exact ~= 0 then return false end
    end
    return true
  end
  function R.overlap_smallest_Q(e)
    local q = e.quantity
    local low = {}
    for _, Q in ipairs(Qs) do if perfectly_inelastic(Q) then low[#low + 1] = Q end end
    if #low < 2 then low = {Qs[1], Qs[2]} end
    local zs, left = {}, {}
    for _, phi in ipairs(phis) do
      local p1 = pt(phi, low[1])
      for k = 2, #low do
        local p2 = pt(phi, low[k])
        if p1 and p2 then
          if unsteady({p1, p2}) then left[#left + 1] = string.format("φ %g Q %g", phi, low[k])
          else zs[#zs + 1] = {string.format("φ %g Q %g", phi, low[k]), z_of(p1, p2, q)} end
        end
      end
    end
    local n, off = #zs, {}
    local zmax = n > 0 and bonferroni_z(n) or 0
    for _, x in ipairs(zs) do
      if math.abs(x[2]) > zmax then off[#off + 1] = string.format("%s (z = %+.1f)", x[1], x[2]) end
    end
    local listed = {}
    for k, Q in ipairs(low) do listed[k] = string.format("%g", Q) end
    row(e.id, fill(e.claim, {quantity = q, Qs = table.concat(listed, ", ")}), e.paper,
        n == 0 and "no φ with two steady" or #off == 0 and string.format("within %.2fσ in all %d tests", zmax, n)
                   or string.format("apart by more than %.2fσ in %d of %d tests: %s", zmax, #off, n,
                                    table.concat(off, ", ")),
        n == 0 and {"inconclusive", "no data"}
          or leaving(rule(#off == 0, bonferroni_words(n) .. ", each Q against the smallest at every φ"),
                     left), grid)
  end
  -- the curves of all Q close in on a common one as phi -> phi_J
  function R.common_curve(e) common_curve(e.id, e.quantity, e.label, e.claim) end

  -- beta_eff: the power law's exponent over the largest phi, by window, at
  -- the smallest Q or the largest (e.select.Q)
  function R.beta_eff(e)
    local q, Q = e.quantity, e.select.Q == "smallest" and Qs[1] or Qs[#Qs]
    local claim = fill(e.claim, {quantity = q, Q = Q})
    local paper = string.format("≈ %.1f", e.value)
    local windows, vals = {}, {}
    for w = 3, 5 do
      local lo = phis[math.max(1, #phis - w + 1)]
      local okb, fit = pcall(analysis.power_law, points, q, {Q = Q, lo = lo, rate = slow})
      if okb and #phis >= w then
        local err = fit.err.beta
        vals[#vals + 1] = {v = fit.p.beta, e = err, where = string.format("φ ≥ %g", lo)}
        windows[#windows + 1] = string.format("%s with φ ≥ %g (χ²/dof %.2g)", pm(fit.p.beta, err), lo,
                                              fit.chi2_dof)
      end
    end
    if #vals > 0 then
      -- the windows must agree among themselves before the exponent is one number
      local spread = false
      for i = 2, #vals do
        if not within(vals[i].v, math.sqrt(vals[i].e ^ 2 + vals[1].e ^ 2), vals[1].v) then
          spread = true
        end
      end
      -- resolution: the paper's two exponents at this Q (B_p's and B_sigma's)
      -- differ by that; a 2 sigma wider cannot tell one from the other
      local v = judge{ours = vals[1].v, err = vals[1].e, paper = e.value, allowance = e.allowance * e.value,
                      why = e.why, resolution = e.resolution}
      if spread then v = {"inconclusive", v[2] .. "; the exponent moves with the window beyond its errors"} end
      local window = {}  -- the points of the widest window fitted
      for _, p in ipairs(sel({Q = Q, rate = slow})) do
        if p.phi >= phis[math.max(1, #phis - 4)] - 1e-9 then window[#window + 1] = p end
      end
      local bad = unsteady(window)
      if bad then v = {"inconclusive", v[2] .. "; not steady: " .. table.concat(bad, ", ")} end
      row(e.id, claim, paper, table.concat(windows, "; "), v,
          grid .. string.format(" (errors scaled by sqrt(χ²/dof); resolution %g: the paper's β of "
                                .. "B_p and B_σ at this Q differ by that)", e.resolution))
    else
      no_data(e.id, claim, paper, "no power-law fit over the largest φ at the rate judged")
    end
  end

  -- friction. The paper's mu_J claim is a limit, mu -> mu_J at every Q as
  -- phi -> phi_J: the spread of mu over Q must shrink toward phi_J, and the
  -- limit itself lies beyond our largest phi.
  function R.mu_closes_in(e)
    local v, text = closing_in("mu", function(lo, hi, elo, ehi)
      return hi - lo, math.sqrt(elo ^ 2 + ehi ^ 2)
    end, function(d, err) return "spread " .. pm(d, err) end)
    row(e.id, e.claim, e.paper, "μ over Q: " .. text, v, grid)
  end
  -- an input (the paper's Ref. 15), not a claim of the paper's data
  function R.mu_J_input(e)
    local p = pt(phi_top, Qs[1])
    row(e.id, e.claim, e.paper,
        p and string.format("μ = %s at φ %g, Q %g, the nearest to φ_J", pm(p.mu, p.err.mu), phi_top,
                            Qs[1]) or "no data",
        {"inconclusive", "a limit at φ_J = 0.84335, beyond our largest φ " .. phi_top}, grid)
  end
  function R.mu_below_mu_J(e)
    local below, above = {}, 0
    local large, large_left = steady_only(sel({Q = Qs[#Qs], rate = slow}, "phi"))
    for _, q in ipairs(large) do
      if q.mu + K * q.err.mu < e.value then below[#below + 1] = string.format("%g", q.phi) end
      if q.mu - K * q.err.mu > e.value then above = above + 1 end
    end
    row(e.id, e.claim, e.paper,
        #below > 0 and string.format("at Q = %g, below by 2σ at φ = %s", Qs[#Qs], table.concat(below, ", "))
                   or "never below by 2σ",
        leaving({#large == 0 and "inconclusive" or #below > 0 and "agree"
                   or above == #large and "disagree" or "inconclusive",
                 string.format("below %g by 2σ at some φ; above it by 2σ at every φ: disagree",
                               e.value)}, large_left), grid)
  end
  -- mu rises as phi falls at the smallest Q: the line's slope below zero
  function R.mu_rises(e)
    local line, left = steady_only(sel({Q = Qs[1], rate = slow}, "phi"))
    local xs, ys, es = {}, {}, {}
    for _, q in ipairs(line) do xs[#xs + 1], ys[#ys + 1], es[#es + 1] = q.phi, q.mu, q.err.mu end
    local s, err = 0 / 0, 0 / 0
    if #xs >= 3 then s, err = slope(xs, ys, es) end
    row(e.id, fill(e.claim, {Q = Qs[1]}), e.paper,
        string.format("dμ/dφ = %s over %d steady φ", pm(s, err), #xs),
        (s == s) and leaving({s < -K * err and "agree" or s > K * err and "disagree" or "inconclusive",
                              "the line's slope below zero by 2σ (above zero by 2σ: disagree)"}, left)
          or {"inconclusive", "no data"}, grid)
  end

  -- collision angles at e.select.phi: at the largest Q only from steady data
  local function angles(phi, Q)
    return analysis.theta(runs, {phi = phi, Q = Q, rate = slow,
                                 tag = a.tag ~= "none" and a.tag or nil})
  end
  function R.angles_cos(e)
    local phi = analysis.nearest(phis, e.select.phi)
    local claim = fill(e.claim, {Q = Qs[#Qs], phi = phi})
    local centres, h = angles(phi, Qs[#Qs])
    if centres then
      local _, rel = analysis.abs_cos(centres, h)
      row(e.id, claim, e.paper, string.format("rms residual of the fit %.1f%% of the mean", 100 * rel),
          steady_or(rule(rel < 0.1, "rms residual below 10% of the mean"), {pt(phi, Qs[#Qs])}),
          grid)
    else
      no_data(e.id, claim, e.paper, "no angle histogram at the rate judged")
    end
  end
  function R.angles_peak(e)
    local phi = analysis.nearest(phis, e.select.phi)
    local claim = fill(e.claim, {Q = Qs[1]})
    local centres, h = angles(phi, Qs[1])
    if centres then
      local best = 1
      for i = 1, #h do if h[i] > h[best] then best = i end end
      local at = centres[best]
      local folded = math.abs(((at + 90) % 180) - 90)
      row(e.id, claim, e.paper, string.format("largest bin at %g°", at),
          steady_or(rule(folded > 70, "largest bin within 20° of ±90°"), {pt(phi, Qs[1])}), grid)
    else
      no_data(e.id, claim, e.paper, "no angle histogram at the rate judged")
    end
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
          steady_or(rule(r + K * err >= e.value, "the ratio reaches 100 within 2σ"), {p1, p2}), grid)
    else
      no_data(e.id, e.claim, e.paper,
              string.format("φ %g lacks Q %g or %g at the rate judged", phi, Qs[1], Qs[#Qs]))
    end
  end
  -- "varies little with the rate" (Fig. 11a, rates 1e-4 to 1e-6): each
  -- slower rung against the one above, at every Q with both steady
  function R.duration_rate(e)
    local phi = analysis.nearest(phis, e.select.phi)
    local moved, left, n, used = {}, {}, 0, {}
    local ladder = {fast, slow, slow / 10}
    for _, Q in ipairs(Qs) do
      for k = 2, #ladder do
        local q1, q2 = pt(phi, Q, ladder[k - 1]), pt(phi, Q, ladder[k])
        if q1 and q2 and unsteady({q1, q2}) then
          left[#left + 1] = string.format("Q %g at %g/%g", Q, ladder[k - 1], ladder[k])
        elseif q1 and q2 then
          n, used[k - 1], used[k] = n + 1, true, true
          local r, err = ratio(q1.tau_dur, q1.err.tau_dur, q2.tau_dur, q2.err.tau_dur)
          if math.abs(r - 1) > e.allowance + K * err then
            moved[#moved + 1] = string.format("Q %g: %.3g → %.3g (%g → %g)", Q, q1.tau_dur,
                                              q2.tau_dur, ladder[k - 1], ladder[k])
          end
        end
      end
    end
    local rungs = {}
    for k = #ladder, 1, -1 do if used[k] then rungs[#rungs + 1] = ladder[k] end end
    row(e.id, fill(e.claim, {phi = phi, rates = fmt_rates(rungs)}),
        e.paper, #moved == 0 and string.format("within 20%% + 2σ in all %d pairs of rungs", n)
                              or string.format("moves by more than 20%% + 2σ in %d of %d pairs (%s)",
                                               #moved, n, table.concat(moved, "; ")),
        n == 0 and {"inconclusive", "no data"}
          or leaving(rule(#moved == 0, "each rung within 20% + 2σ of the one above ('little' on "
                                       .. "the paper's log axis of two decades)"), left),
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
      for k = #Qs, 1, -1 do
        local Q = Qs[k]
        local p1, p2 = peek(ph, Q, slow), peek(ph, Q, slow / 10)  -- where both rates are
        if f and Q > 2 * math.abs(f.p.Qstar) and p1 and p2 then
          read_point(p1)
          read_point(p2)
          if unsteady({p1, p2}) then left[#left + 1] = string.format("φ %g Q %g", ph, Q)
          else  -- the largest steady one
            local s, err = rate_slope(p1, p2, e.quantity or "Z")
            local v = judge{ours = s, err = err, paper = 1, allowance = RATE_ALLOWANCE, why = "as above"}
            verdicts[#verdicts + 1] = v[1]
            parts2[#parts2 + 1] = string.format("φ %g Q %g: %s", ph, Q, pm(s, err))
            break
          end
        end
      end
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
    local pairs_list = {}
    for _, ph in ipairs(phis) do
      local f = fit_at("Bp_el", ph)
      for _, Q in ipairs(Qs) do
        for _, rr in ipairs{{fast, slow}, {slow, slow / 10}} do
          local p1, p2 = peek(ph, Q, rr[1]), peek(ph, Q, rr[2])  -- where both rungs are
          if p1 and p2 then
            read_point(p1)
            read_point(p2)
            if not unsteady({p1, p2}) then pairs_list[#pairs_list + 1] = {p1, p2, f} end
          end
        end
      end
    end
    local kz = #pairs_list > 0 and bonferroni_z(#pairs_list, true) or K
    for _, x in ipairs(pairs_list) do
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
          if s < 1 - K * err then above_n = above_n + 1
          elseif s > 1 + K * err then flat_n = flat_n + 1 end
          bparts[#bparts + 1] = string.format("φ %g Q %g: slope %s", ph, Q, pm(s, err))
          break
        end
      end
    end
    row(e.id, e.claim, e.paper,
        #bparts > 0 and "d ln ⟨Z⟩ / d ln rate: " .. table.concat(bparts, "; ") or "no data",
        #bparts == 0 and {"inconclusive", "no φ with a steady Q below Q*/2 at both rates"}
          or {above_n >= 2 and flat_n == 0 and "agree" or flat_n > 0 and "disagree" or "inconclusive",
              "the slope below 1 by 2σ (⟨Z⟩/rate larger at the slower rate) at two φ or more, "
              .. "the smallest steady Q below Q*/2 at each; above 1 by 2σ anywhere: disagree"},
        string.format("%s, rates %g and %g", a.data, slow, slow / 10))
  end
  return R
end
