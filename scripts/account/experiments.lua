-- account/experiments.lua — the causes D to J of the account
-- (claims.lua), from the experiments' committed data, and the numbers the
-- supplements add to A and C. Run after the claims, with the account's
-- context c (claims.lua): cause F reads the point a claim found
-- (c.anisotropy_worst, rules/constitutive.lua).
return function(c)
  local K, KIN_TOP, Qs, a, analysis = c.K, c.KIN_TOP, c.Qs, c.a, c.analysis
  local anisotropy_worst, base_tag, cause, causes = c.anisotropy_worst, c.base_tag, c.cause, c.causes
  local eos_fraction, fits, fmt_rates, found, fractions = c.eos_fraction, c.fits, c.fmt_rates, c.found, c.fractions
  local judge_range, old, phi_top, pm, points, pt = c.judge_range, c.old, c.phi_top, c.pm, c.points, c.pt
  local runs, sel, slow, span_text = c.runs, c.sel, c.slow, c.span_text
  local fast, peek, phis, steady_only = c.fast, c.peek, c.phis, c.steady_only
  local three_agree = c.three_agree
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
  -- D: what tau_dur counts, from scripts/durations.lua (data/experiments):
  -- each contact followed step by step at phi 0.78, rate 1e-4
  do
    local function table_of(file)
      local f = io.open(file)
      if not f then return nil end
      local t = {header = {}}
      for line in f:lines() do
        if line:sub(1, 1) == "#" then t.header[#t.header + 1] = line
        else
          local gap, n, nu, tau_n, tau_t, tau_c, little = line:match(
            "^(%d+)%s+(%d+)%s+(%S+)%s+(%S+)%s+(%S+)%s+(%S+)%s+(%S+)")
          if gap then
            t[tonumber(gap)] = {n = tonumber(n), nu = tonumber(nu), tau_n = tonumber(tau_n),
                                tau_t = tonumber(tau_t), tau_c = tonumber(tau_c),
                                little = tonumber(little)}
          end
        end
      end
      f:close()
      return t
    end
    -- the experiment at the rate judged where it ran there (1e-4's tables
    -- have no rate in their names), else at 1e-4
    local function tables(rate)
      local suffix = math.abs(rate - 1e-4) < 1e-12 and "" or string.format("_rate%g", rate)
      return table_of("data/experiments/durations_phi0.78_Q0.1" .. suffix .. ".txt"),
             table_of("data/experiments/durations_phi0.78_Q500" .. suffix .. ".txt")
    end
    local d_rate = 1e-4
    local lo, hi = tables(slow)
    if lo and hi then d_rate = slow else lo, hi = tables(1e-4) end
    local function at_d(phi, Q)  -- the grid judged at its rate, else the 1e-4 grid
      local tag = base_tag
      if math.abs(d_rate - slow) < 1e-12 * slow then tag = nil end
      return sel({phi = phi, Q = Q, rate = d_rate, tag = tag})[1]
    end
    local p1, p2 = at_d(0.78, 0.1), at_d(0.78, 500)
    local ladder = {}
    for _, r in ipairs{1e-4, 1e-5, 1e-6} do
      local q1, q2 = pt(0.78, Qs[1], r), pt(0.78, Qs[#Qs], r)
      if q1 and q2 then ladder[#ladder + 1] = string.format("%.3g-fold at %g", q1.tau_dur / q2.tau_dur, r) end
    end
    local text = "The paper's τ_dur rises over two orders of magnitude from Q = 500 to 0.1 at "
      .. "φ = 0.78 and 'varies little' with the rate over 1e-4 to 1e-6 (its Fig. 11a, which "
      .. "includes 1e-4); ours rises " .. (#ladder > 0 and table.concat(ladder, ", ") or "(no data)")
      .. " in the grid judged. The "
      .. "time step is ruled out: at φ 0.78, Q 0.1, 1e-4 one chain gave τ_dur 85.6 ± 1.1, "
      .. "84.4 ± 1.0 and 85.8 ± 1.1 at Δt = 0.02, 0.01 and 0.005. "
      .. string.format("`bagnold run scripts/durations.lua phi=0.78 Q=0.1 rate=%g time=3000` (and "
                       .. "`Q=500 time=300 dt=accurate`) ", d_rate)
      .. "follows every contact of a steady state step by step and computes τ_dur under the "
      .. "candidate definitions (data/experiments/durations_*.txt)"
    if lo and hi and lo[0] and hi[0] then
      local function ratio(k, key) return lo[k] and hi[k] and lo[k][key] / hi[k][key] or 0 / 0 end
      text = text .. string.format(": bagnold's own count (gap 0) gives %.3g τ_e at Q 0.1 and "
        .. "%.3g at Q 500, a ratio of %.3g (the campaign's %.3g / %.3g). The time-weighted "
        .. "mean ⟨τ²⟩/⟨τ⟩, the duration of the contact a disk is in at a random instant, gives "
        .. "%.3g and %.3g, a ratio of %.3g; counting contacts still open at the window's end "
        .. "(censored) moves the number-weighted mean to %.3g and %.3g. Merging a pair's "
        .. "contacts broken for at most 1, 2, 5, 20 and 100 steps gives ratios %.3g, %.3g, "
        .. "%.3g, %.3g and %.3g. ⟨Z⟩ = 2 τ_dur ν_coll, which the paper finds in its data, "
        .. "holds for the number-weighted mean under every gap (Little's law: Z/2ν is %.3g, "
        .. "%.3g at gap 0 against τ_n %.3g, %.3g) and fails for the time-weighted one by the "
        .. "factor ⟨τ²⟩/⟨τ⟩², %.2g at Q 0.1. So no definition that keeps ⟨Z⟩ = 2τν gives two "
        .. "orders of magnitude", lo[0].tau_n, hi[0].tau_n, ratio(0, "tau_n"),
        p1 and p1.tau_dur or 0 / 0, p2 and p2.tau_dur or 0 / 0, lo[0].tau_t, hi[0].tau_t,
        ratio(0, "tau_t"), lo[0].tau_c, hi[0].tau_c, ratio(1, "tau_n"), ratio(2, "tau_n"),
        ratio(5, "tau_n"), ratio(20, "tau_n"), ratio(100, "tau_n"), lo[0].little, hi[0].little,
        lo[0].tau_n, hi[0].tau_n, lo[0].tau_t / lo[0].tau_n)
      text = text .. (ratio(0, "tau_t") >= 100
        and "; the time-weighted mean does, at the price of that identity. The paper's "
            .. "τ_dur is most likely time-weighted, or a reading that weights long contacts."
        or "; nor does the time-weighted one. The cause of the gap is not found by this "
            .. "experiment: the paper's Q = 0.1 contacts last longer than ours, whichever way "
            .. "they are counted.")
    else
      text = text .. ": not yet run."
    end
    causes[#causes + 1] = {label = "D", text = text, at = {d_rate}}  -- where durations.lua ran
  end

  -- E: why Q* at phi 0.78 misses 7.35 (the 1e-4 grid and its supplement denseQ)
  do
    local phi = 0.78
    local function untagged(p)  -- a copy in the main grid, for a fit that reads only that
      local c = {}
      for k, v in pairs(p) do c[k] = v end
      c.tag = nil
      return c
    end
    local at = {}
    for _, r in ipairs{4e-4, 1e-4} do
      local list = sel({phi = phi, rate = r, tag = base_tag})
      local cp = {}
      for _, p in ipairs(list) do cp[#cp + 1] = untagged(p) end
      local f = analysis.crossover(cp, "Bp_el", {phi = phi, rate = r})[1]
      if f and not f.failed then
        at[#at + 1] = string.format("%s at %g", pm(math.abs(f.p.Qstar), f.err.Qstar), r)
      end
    end
    -- the grid: the 1e-4 grid's Q at phi with the paper's three others
    -- (tag denseQ), and the window: without Q = 500 (not steady, cause A)
    local function grid_fit(with_dense, below)
      local list = {}
      for _, p in ipairs(points) do
        if math.abs(p.phi - phi) < 1e-9 and math.abs(p.rate - 1e-4) < 1e-12 and p.Q < below
           and (p.tag == base_tag or (with_dense and p.tag == "denseQ")) then
          list[#list + 1] = untagged(p)  -- one grid for the fit
        end
      end
      local f = analysis.crossover(list, "Bp_el", {phi = phi, rate = 1e-4})[1]
      return f and not f.failed and f or nil, #list
    end
    local f9, n9 = grid_fit(false, math.huge)
    local f12, n12 = grid_fit(true, math.huge)
    local f8, n8 = grid_fit(false, 500)
    local scaled, n3 = three_agree()
    local corners = {}
    for _, f in ipairs(fits.Bs_el) do
      if f.p.s > 20 then corners[#corners + 1] = string.format("s = %.0f at φ %g", f.p.s, f.phi) end
    end
    if f9 and f12 and f8 then
      causes[#causes + 1] = {label = "E", at = {1e-4}, text = string.format("Q* at φ = %g from B_p^el is the "
        .. "same at the 1e-4 grid's two slowest rates (%s): the rate is not what keeps it from "
        .. "the paper's 7.35. Nor is our grid: with the paper's %d values of Q (the supplement "
        .. "tag denseQ adds 0.2, 100 and 200) Q* is %s, against %s with our %d. What does is "
        .. "the estimator: the form C[1 + (Q/Q*)^s]^(q/s) does not fit B_p^el within its "
        .. "errors (χ²/dof %.2g with %d values of Q, %.2g with %d), so Q* depends on which "
        .. "points enter by more than its error says: without Q = 500 (cause A) it is %s with "
        .. "the remaining %d. The estimate's systematic spread, %.2g, is as large as the gap "
        .. "to 7.35 (%.2g). With each fit's errors scaled by sqrt(χ²/dof) (the usual "
        .. "correction for a form that misfits, used in the rows above), the three estimates "
        .. "agree within 2σ at %d of %d φ at the rate judged" .. (scaled < n3 and (". Where they "
        .. "do not, the B_σ^el fit runs to a sharp corner (%s), where Q* is the corner's place, "
        .. "not a crossover's, and φ = 0.60 bands (B).") or ".%s"), phi, table.concat(at, " and "), n12,
        pm(math.abs(f12.p.Qstar), f12.err.Qstar), pm(math.abs(f9.p.Qstar), f9.err.Qstar), n9,
        f9.chi2_dof, n9, f12.chi2_dof, n12, pm(math.abs(f8.p.Qstar), f8.err.Qstar), n8,
        math.abs(math.abs(f9.p.Qstar) - math.abs(f8.p.Qstar)), 7.35 - math.abs(f9.p.Qstar),
        scaled, n3, scaled < n3 and (#corners > 0 and table.concat(corners, ", ") or "none") or "")}
    end
  end

  -- F: (sigma_dev - sigma)/sigma at the row's worst point, run by run
  do
    local w, per_run = anisotropy_worst, {}
    for _, r in ipairs(runs) do
      if w and r.phi == w.phi and r.Q == w.Q and math.abs(r.rate - slow) < 1e-12 * slow
         and (r.tag or "none") == a.tag then
        per_run[#per_run + 1] = (r.sigma_dev - r.Bs) / r.Bs
      end
    end
    table.sort(per_run)
    for k, v in ipairs(per_run) do per_run[k] = string.format("%.1f%%", 100 * v) end
    causes[#causes + 1] = {label = "F", text = (w and string.format("At φ = %g, Q = %g, the "
      .. "largest of the row, the grid's runs at %g give (σ_dev - σ)/σ = %s, run by run. ", w.phi,
      w.Q, slow, table.concat(per_run, ", ")) or "") .. found.anisotropy,
      at = {1e-4, 3e-5}}  -- anisotropy.lua's rungs
  end

  -- G: the kinetic fraction at phi 0.60, from scripts/kinetic.lua (data/experiments)
  do
    local function read(file)
      local f = io.open(file)
      if not f then return nil end
      local rows_ = {}
      for line in f:lines() do
        local Q, seed, imposed, engine, layer, now, nTg = line:match(
          "^(%S+)%s+(%d+)%s+(%S+)%s+(%S+)%s+(%S+)%s+(%S+)%s+(%S+)")
        if Q and tonumber(Q) then
          rows_[#rows_ + 1] = {Q = tonumber(Q), seed = tonumber(seed), imposed = tonumber(imposed),
                               engine = tonumber(engine), layer = tonumber(layer),
                               now = tonumber(now), nTg = tonumber(nTg)}
        end
      end
      f:close()
      return rows_
    end
    local function span(list, key, where)
      local lo, hi = math.huge, -math.huge
      for _, x in ipairs(list) do
        if not where or where(x) then lo, hi = math.min(lo, x[key]), math.max(hi, x[key]) end
      end
      return string.format("%.0f-%.0f%%", 100 * lo, 100 * hi)
    end
    local r4 = read("data/experiments/kinetic_phi0.6_rate1e-4.txt")
    local r16 = read("data/experiments/kinetic_phi0.6_rate1e-4_bins16.txt")
    local r5 = read("data/experiments/kinetic_phi0.6_rate1e-5.txt")
    local text = "The paper's B_p^kin/B_p at φ = 0.60 is 'roughly 10%'; ours is higher (rows "
      .. "above). `bagnold run scripts/kinetic.lua` brings fresh systems (Q = 0.1, 1, 2, 10; "
      .. "three seeds) to their steady state by the campaign's ladder and samples 2 strain, "
      .. "computing p^kin against the imposed profile (bagnold's, the paper's Eq. 8) and "
      .. "against the measured mean profile of 8 layers"
    if r4 then
      local check, now = 0, 0
      for _, x in ipairs(r4) do
        check = math.max(check, math.abs(x.imposed - x.engine))
        now = math.max(now, math.abs(x.layer - x.now))
      end
      text = text .. string.format(". At 1e-4: against the imposed profile %s (%s); against "
        .. "the layers' mean %s (Q ≥ 1: %s), and against each sample's own layer mean the same "
        .. "within %.1g", span(r4, "imposed"), check < 5e-5
          and "the script's own sum equals the engine's in every digit printed"
          or string.format("the script's sum and the engine's differ by up to %.1g", check),
        span(r4, "layer"),
        span(r4, "layer", function(x) return x.Q >= 1 end), now)
      if r16 then
        text = text .. string.format("; with 16 layers %s (Q = 1 and 10)", span(r16, "layer"))
      end
      if r5 then
        text = text .. string.format(". At 1e-5: imposed %s, layers %s", span(r5, "imposed"),
                                     span(r5, "layer"))
      end
      local sum_i, sum_l = 0, 0
      for _, x in ipairs(r4) do
        if x.Q >= 1 then sum_i, sum_l = sum_i + x.imposed, sum_l + x.layer end
      end
      local halved = {}
      for _, x in ipairs(r4) do halved[#halved + 1] = {imposed = x.imposed / 2} end
      local top = fractions(phi_top, "Bp_kin", "Bp")
      local top_half = {}
      for _, x in ipairs(top) do top_half[#top_half + 1] = {v = x.v / 2, e = x.e / 2, where = x.where} end
      local sig = fractions(phi_top, "Bs_kin", "Bs", true)
      local top_whole = judge_range(top, KIN_TOP[1], KIN_TOP[2], 0, nil)[1]
      local top_halved = judge_range(top_half, KIN_TOP[1], KIN_TOP[2], 0, nil)[1]
      text = text .. string.format(". At Q ≥ 1 the mean flow off the line (the bands of cause B) "
        .. "is %.0f%% of bagnold's kinetic part, yet against the layers' profile the fraction "
        .. "stays at %s there. The factor 2 goes the wrong way: the paper's T_g = (1/N) Σ m|δv|² "
        .. "with p^kin = n T_g gives %s. Only a kinetic part half of ours, the rest of p as it "
        .. "is (p^kin = (1/2L²) Σ ½ m|δv|²), comes near 10%%: the experiment's imposed-profile "
        .. "fractions halved are %s. Near φ_J the same halving does not fit both ends: the "
        .. "grid's fractions at φ %g are %s as they are and %s halved (the paper: 0.1-0.5%% at "
        .. "0.835; as they are they %s, halved they %s). |B_σ^kin|/B_σ at φ %g, which that "
        .. "convention does not touch, is %s (the paper: 0.05-0.1%%). Which convention the paper "
        .. "used cannot be decided from its text; the measured fact is that no choice of profile "
        .. "gives 10%% at φ = 0.60. And the elastic hard-disk fluid says the same: the binary "
        .. "mixture's equation of state (Santos, López de Haro and Yuste 1995, with Henderson's) "
        .. "gives 1/Z = %.1f%% at φ 0.60 and %.1f%% at 0.70, which nearly elastic disks (large Q) "
        .. "should approach, and ours do (the EOS rows among the checks); 10%% at 0.60 would need "
        .. "a pressure some 50%% above the equilibrium fluid's.", 100 * (1 - sum_l / sum_i),
        span(r4, "layer", function(x) return x.Q >= 1 end), span(r4, "nTg"), span(halved, "imposed"),
        phi_top, span_text(top, 100, 2), span_text(top_half, 100, 2),
        top_whole == "agree" and "agree" or top_whole == "disagree" and "do not" or "cannot decide",
        top_halved == "agree" and "agree" or top_halved == "disagree" and "do not" or "cannot decide",
        phi_top, span_text(sig, 100, 3), 100 * eos_fraction(0.60), 100 * eos_fraction(0.70))
    else
      text = text .. ": not yet run."
    end
    causes[#causes + 1] = {label = "G", text = text, at = r5 and {1e-4, 1e-5} or {1e-4}}
  end

  -- H: at large Q the rung above the rate judged is not yet in the hard-core
  -- limit, so a slope in the rate between the two measures the approach to
  -- it: the grid's own ladder (ten times the rung above, the rung above, the
  -- rate judged) at the largest Q and the phi of the rows on nu_coll and <Z>
  -- against the rate (claims/collisions.lua)
  do
    local phi, Q = analysis.nearest(phis, 0.78), Qs[#Qs]
    local ladder = {}
    for _, rate in ipairs{10 * fast, fast, slow} do
      local p = peek(phi, Q, rate)
      if p then ladder[#ladder + 1] = p end
    end
    if #ladder == 3 then
      local function nu(p) return p.nu_coll / p.rate end
      local function down(f, fmt)  -- a quantity down the ladder
        local v = {}
        for _, p in ipairs(ladder) do v[#v + 1] = string.format(fmt, f(p)) end
        return table.concat(v, " → ")
      end
      local last = 100 * (nu(ladder[3]) / nu(ladder[2]) - 1)
      causes[#causes + 1] = {label = "H", at = {slow}, text = string.format("At φ = %g, Q = %g, "
        .. "down the grid's own ladder (rates %s), ν_coll/rate %s; B_p %s; ⟨Z⟩ %s. ν_coll/rate "
        .. "has not converged: it rises %.0f%% over the first decade and %.0f%% over the second. "
        .. "The rung at %g, with ⟨Z⟩ = %.2f contacts per disk, is not yet in the hard-core limit "
        .. "where ν_coll ∝ rate holds, so a slope in the rate between it and %g measures the "
        .. "approach to that limit. The paper's Fig. 11b draws 1e-4 beside 1e-5 and 1e-6 and "
        .. "calls them coincident; ours differ by %.0f%% between %g and %g, which its log axis "
        .. "may not show. The test over the two slower decades needs Q ≥ 50 at %g (the needs "
        .. "table).", phi, Q, fmt_rates({slow, fast, 10 * fast}), down(nu, "%.0f"),
        down(function(p) return p.Bp end, "%.0f"), down(function(p) return p.Z end, "%.3g"),
        100 * (nu(ladder[2]) / nu(ladder[1]) - 1), last, fast, ladder[2].Z, slow, last, fast,
        slow, slow / 10)}
    end
  end

  -- I: q at the largest phi, from the crossover fits themselves: where Q*
  -- comes within a few times the largest Q, q rests on the few Q above it
  do
    local labels = {Bp_el = "B_p^el", Bs_el = "B_σ^el", Bp_kin = "B_p^kin"}
    local pts = steady_only(analysis.select(points, {phi = phi_top, rate = slow}, "Q"))
    local top, next_top = pts[#pts], pts[#pts - 1]
    local parts = {}
    for _, q in ipairs{"Bp_el", "Bs_el", "Bp_kin"} do
      local f = fits[q][#fits[q]]
      if f and top and next_top and math.abs(f.phi - phi_top) < 1e-9 then
        local above = 0
        for _, p in ipairs(pts) do if p.Q > 2 * math.abs(f.p.Qstar) then above = above + 1 end end
        parts[#parts + 1] = string.format("%s: Q* %s, sharpness s %.3g, q %s, %d Q above 2Q*, the "
                                          .. "slope from Q %g to %g is %.2f", labels[q],
                                          pm(math.abs(f.p.Qstar), f.err.Qstar), f.p.s,
                                          pm(f.p.q, f.err.q), above, next_top.Q, top.Q,
                                          math.log(top[q] / next_top[q]) / math.log(top.Q / next_top.Q))
      end
    end
    if #parts > 0 then
      causes[#causes + 1] = {label = "I", at = {slow}, text = string.format("At φ = %g the "
        .. "crossover fits read: %s. Where few Q lie above 2Q*, the fit's q is the slope over "
        .. "the last Q sampled, not an asymptote, and a sharp crossover (large s) lets it fall "
        .. "short of the paper's. Not established by experiment: Q = 1000 and 2000 at φ %g "
        .. "would say whether B keeps steepening.", phi_top, table.concat(parts, "; "), phi_top)}
    end
  end

  -- J: why the free Q*(phi) fit moves when the smallest phi is dropped:
  -- that point against what the fit on the others predicts there
  do
    local list, first = fits.Bp_el, c.free_windows()[1]
    local w = first and first.fit
    local okf, whole = c.qstar_of(true)
    if w and okf then
      local f0 = list[1]
      local function at(fit, phi) return fit.p.Q0 + fit.p.c * (fit.p.phiJ - phi) ^ (-fit.p.x) end
      local measured, predicted = math.abs(f0.p.Qstar), at(w, f0.phi)
      causes[#causes + 1] = {label = "J", at = {slow}, text = string.format("The free fit on "
        .. "all %d φ puts Q*(%g) at %.3g; the fit without φ %g predicts %.3g there, while "
        .. "B_p^el's crossover gives %s: %.1f of its errors away. An end point weighs on x, "
        .. "so dropping it moves x from %s to %s. Whether the form or that error is at fault "
        .. "is not established: Q*'s errors come from crossover fits whose misfit they leave "
        .. "out (the three-Q* row allows for it; this fit does not). The row's test is open to "
        .. "doubt too: for a linear fit, dropping a point gives every parameter one t on the "
        .. "nested-difference error, and here the window's φ_J, x and Q0 give different ones; "
        .. "on the window's own error the change in x is %.1fσ.", #list, f0.phi, at(whole, f0.phi),
        f0.phi, predicted, pm(measured, f0.err.Qstar), (measured - predicted) / f0.err.Qstar,
        pm(whole.p.x, whole.err.x), pm(w.p.x, w.err.x), (w.p.x - whole.p.x) / w.err.x)}
    end
  end
end
