-- account/rules/bagnold.lua — the rules of the claims (account/claims/
-- bagnold.lua) of B independent of Q below Q*, the curves of all Q closing
-- in on a common one (Figs. 6, 8), beta_eff and mu_J.
-- Called with the account's context c (claims.lua); returns the rules by
-- name, each a function of a claim's entry that adds its row (c.row), and
-- adds to c what later rules use.
return function(c)
  local K, Qs, analysis, bagnold = c.K, c.Qs, c.analysis, c.bagnold
  local bonferroni_words, bonferroni_z = c.bonferroni_words, c.bonferroni_z
  local closing_in, common_curve, fill, fit_at = c.closing_in, c.common_curve, c.fill, c.fit_at
  local grid, judge, leaving, no_data, phi_top = c.grid, c.judge, c.leaving, c.no_data, c.phi_top
  local phis, pm, points, pt, row, sel, slope = c.phis, c.pm, c.points, c.pt, c.row, c.sel, c.slope
  local slow, steady_only, unsteady, within = c.slow, c.steady_only, c.unsteady, c.within
  local z_of, too_wide = c.z_of, c.too_wide
  local R = {}

  -- B independent of Q below Q*: the central claim. At each phi, the points
  -- with Q at most a third of that phi's Q* (from B_p^el) against their mean
  function R.flat_below_Qstar(e)
    local parts, bad, loose, n = {}, {}, {}, 0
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
            local mean, chi2, widest = swx / sw, 0, 0
            for _, p in ipairs(below) do
              chi2 = chi2 + ((p[q] - mean) / p.err[q]) ^ 2
              widest = math.max(widest, p.err[q])
            end
            local dof = #below - 1
            n = n + 1
            -- chi2 beyond its 99.9% point for dof: rough, chi2 > dof + 4.5 sqrt(2 dof)
            if chi2 > dof + 4.5 * math.sqrt(2 * dof) then
              bad[#bad + 1] = string.format("%s at φ %g (χ² %.1f on %d)", q, phi, chi2, dof)
            elseif too_wide(widest, mean) then loose[#loose + 1] = string.format("%s at φ %g", q, phi) end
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
          or {#bad > 0 and "disagree" or #loose > 0 and "inconclusive" or "agree",
              "χ² about the weighted mean of the points with Q ≤ Q*/3 below dof + 4.5 sqrt(2 dof), "
                .. "about its 99.9% point; each point's " .. c.same_words
                .. (#loose > 0 and "; above it in " .. table.concat(loose, ", ") or "")},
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
    local why = "e = 0, below Q_d"
    if #low < 2 then low, why = {Qs[1], Qs[2]}, "the two smallest: fewer are below Q_d" end
    local zs, left, untested = {}, {}, {}
    for _, phi in ipairs(phis) do
      local p1 = pt(phi, low[1])
      for k = 2, #low do
        local p2, where = pt(phi, low[k]), string.format("φ %g Q %g/%g", phi, low[1], low[k])
        if p1 and p2 then
          local z = z_of(p1, p2, q)
          if unsteady({p1, p2}) then left[#left + 1] = where
          elseif z ~= z then untested[#untested + 1] = where  -- an error unknown
          else zs[#zs + 1] = {where, z, math.sqrt(p1.err[q] ^ 2 + p2.err[q] ^ 2), p1[q]} end
        end
      end
    end
    local n, off, loose = #zs, {}, {}
    local zmax = n > 0 and bonferroni_z(n) or 0
    for _, x in ipairs(zs) do
      if math.abs(x[2]) > zmax then off[#off + 1] = string.format("%s (z = %+.1f)", x[1], x[2])
      elseif too_wide(x[3], x[4]) then loose[#loose + 1] = x[1] end
    end
    local listed = {}
    for k, Q in ipairs(low) do listed[k] = string.format("%g", Q) end
    local v = n == 0 and {"inconclusive", "no data"}
              or leaving({#off > 0 and "disagree" or #loose > 0 and "inconclusive" or "agree",
                          bonferroni_words(n) .. ", each Q against the smallest at every φ; "
                            .. c.same_words .. (#loose > 0 and "; above it at " .. table.concat(loose, ", ")
                                                  or "")}, left)
    if #untested > 0 then
      v = {#off > 0 and v[1] or "inconclusive",
           v[2] .. "; an error unknown at " .. table.concat(untested, ", ")}
    end
    row(e.id, fill(e.claim, {quantity = q, Qs = table.concat(listed, ", "), why = why}), e.paper,
        n == 0 and "no φ with two steady" or #off == 0 and string.format("within %.2fσ in all %d tests", zmax, n)
                   or string.format("apart by more than %.2fσ in %d of %d tests: %s", zmax, #off, n,
                                    table.concat(off, ", ")),
        v, grid)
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
        vals[#vals + 1] = {v = fit.p.beta, e = err, dof = c.fit_dof(fit), where = string.format("φ ≥ %g", lo)}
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
                      why = e.why, resolution = e.resolution, dof = vals[1].dof}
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
    -- "at some phi" among many: each test at Bonferroni's one-sided z for them all
    local kz = #large > 0 and bonferroni_z(#large, true) or K
    for _, q in ipairs(large) do
      if q.mu + kz * q.err.mu < e.value then below[#below + 1] = string.format("%g", q.phi) end
      if q.mu - K * q.err.mu > e.value then above = above + 1 end
    end
    row(e.id, e.claim, e.paper,
        #below > 0 and string.format("at Q = %g, below by %.2fσ at φ = %s", Qs[#Qs], kz,
                                     table.concat(below, ", "))
                   or string.format("never below by %.2fσ", kz),
        leaving({#large == 0 and "inconclusive" or #below > 0 and "agree"
                   or above == #large and "disagree" or "inconclusive",
                 string.format("below %g by %.2fσ (Bonferroni for %d one-sided tests at 1%%) at some "
                               .. "φ; above it by 2σ at every φ: disagree", e.value, kz, #large)},
                large_left), grid)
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
  return R
end
