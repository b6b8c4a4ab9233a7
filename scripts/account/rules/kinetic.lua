-- account/rules/kinetic.lua — the rules of the claims (account/claims/
-- kinetic.lua) of the kinetic fractions, and the sign of a quantity's
-- slope in phi at each Q.
-- Called with the account's context c (claims.lua); returns the rules by
-- name, each a function of a claim's entry that adds its row (c.row), and
-- adds to c what later rules use.
return function(c)
  local K, Qs, analysis = c.K, c.Qs, c.analysis
  local bonferroni_words, bonferroni_z = c.bonferroni_words, c.bonferroni_z
  local fill, grid, judge, judge_range, leaving = c.fill, c.grid, c.judge, c.judge_range, c.leaving
  local phi_top, phis, pm, ratio, row, no_data = c.phi_top, c.phis, c.pm, c.ratio, c.row, c.no_data
  local sel, sign_at_each_Q, slow, steady_only = c.sel, c.sign_at_each_Q, c.slow, c.steady_only
  local R = {}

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
  -- a kinetic fraction e.quantity = {part, whole} at the smallest phi or the
  -- largest (e.select.phi "smallest" or "largest"), each Q's within the
  -- paper's range e.range; e.log: the range is read off a log axis
  local KIN_TOP
  function R.kinetic_fraction(e)
    local phi = e.select.phi == "smallest" and phis[1] or phi_top
    local lo, hi = e.range[1], e.range[2]
    if e.log then lo, hi = lo / LOG_READ, hi * LOG_READ end
    local list, left = fractions(phi, e.quantity[1], e.quantity[2], e.absolute)
    row(e.id, fill(e.claim, {phi = phi}), e.paper, span_text(list, 100, e.digits),
        leaving(judge_range(list, lo, hi, 0, nil), left), grid .. (e.log and LOG_WORDS or e.data))
  end
  -- the range of B_p^kin/B_p at 0.835 as judged, for cause G
  KIN_TOP = {0.001 / LOG_READ, 0.005 * LOG_READ}
  -- Beyond the paper's words: at large Q, collisions nearly elastic, the
  -- kinetic fraction n T_g / p is 1/Z of the elastic hard-disk fluid at the
  -- same phi (eos_fraction: 15.6% at 0.60, 8.6% at 0.70). The allowance, 5% of the value: the EOS's
  -- own accuracy near 0.70 (a few percent against simulations there) and a
  -- sheared state's departure from equilibrium, which nobody has estimated.
  -- A check at e.select.phi (0.60 and 0.70, issue 37 §5's), its largest
  -- steady Q if that is e.select.Q_min or more.
  function R.kinetic_eos(e)
    local phi = e.select.phi
    local f = eos_fraction(phi)
    local claim = fill(e.claim, {phi = phi})
    local paper = string.format("1/Z = %.2f%% (SHY 1995, Henderson)", 100 * f)
    if math.abs(analysis.nearest(phis, phi) - phi) > 1e-9 then
      no_data(e.id, claim, paper, string.format("the grid has no φ %g", phi))
      return
    end
    local kept = (steady_only(sel({phi = phi, rate = slow}, "Q")))
    local p = kept[#kept]
    if p and p.Q >= e.select.Q_min then
      local r, err = ratio(p.Bp_kin, p.err.Bp_kin, p.Bp, p.err.Bp)
      row(e.id, claim, paper, string.format("%s%% at Q %g", pm(100 * r, 100 * err), p.Q),
          judge{ours = r, err = err, paper = f, allowance = e.allowance * f, why = e.why}, grid)
    else
      no_data(e.id, claim, paper, string.format("no steady Q of %g or more at φ %g", e.select.Q_min, phi))
    end
  end
  -- a quantity's slope in phi of the claimed sign (e.sign) at each Q, so that
  -- a flat series cannot pass; e.quantity a field or {part, whole} for a
  -- ratio (e.absolute: its size); at the largest Q (e.select.Q "largest"),
  -- at Q of e.select.Q_max or less, or at every Q
  function R.sign_in_phi(e)
    local q = e.quantity
    local value = type(q) == "table"
      and function(p)
        local r, err = ratio(p[q[1]], p.err[q[1]], p[q[2]], p.err[q[2]])
        return e.absolute and math.abs(r) or r, err
      end
      or function(p) return p[q], p.err[q] end
    local Q_ok
    if e.select and e.select.Q == "largest" then Q_ok = function(Q) return Q == Qs[#Qs] end
    elseif e.select and e.select.Q_max then
      Q_ok = function(Q) return Q <= e.select.Q_max end
    end
    sign_at_each_Q(e.id, fill(e.claim, {Q = Qs[#Qs]}), e.paper, e.sign, value, Q_ok)
  end
  -- B_sigma^kin below zero by 2 sigma at some Q at the largest phi
  function R.negative_at_top(e)
    local negative, positive = {}, 0
    local top_points, top_left = steady_only(sel({phi = phi_top, rate = slow}, "Q"))
    -- "at some Q" among many: each test at Bonferroni's one-sided z for them all
    local kz = #top_points > 0 and bonferroni_z(#top_points, true) or K
    for _, p in ipairs(top_points) do
      if p[e.quantity] + kz * p.err[e.quantity] < 0 then negative[#negative + 1] = string.format("%g", p.Q) end
      if p[e.quantity] - K * p.err[e.quantity] > 0 then positive = positive + 1 end
    end
    row(e.id, e.claim, e.paper,
        #negative > 0 and string.format("below zero by %.2fσ at φ %g, Q = %s", kz, phi_top,
                                        table.concat(negative, ", "))
                      or string.format("never below zero by %.2fσ at φ %g", kz, phi_top),
        leaving({#top_points == 0 and "inconclusive" or #negative > 0 and "agree"
                   or positive == #top_points and "disagree" or "inconclusive",
                 string.format("below zero by %.2fσ (Bonferroni for %d one-sided tests at 1%%) at "
                               .. "some Q; above zero by 2σ at every Q: disagree", kz, #top_points)},
                top_left), grid)
  end
  -- n T_g / p depends on Q (the fraction is not a function of phi alone):
  -- its largest and smallest over Q apart by Bonferroni's z at half the phi
  -- or more agrees; it disagrees only where more than half the phi are
  -- shown flat, their largest over smallest below what the paper's log
  -- axis resolves (FLAT_RATIO, a tenth of a decade) by 2 sigma; a phi whose
  -- few Q lie close shows neither
  local FLAT_RATIO = 10 ^ 0.1
  function R.kinetic_depends_on_Q(e)
    local parts, n_dep, n_flat = {}, 0, 0
    for _, phi in ipairs(phis) do
      local l = fractions(phi, "Bp_kin", "Bp")  -- steady points
      if #l >= 2 then
        local lo, hi = l[1], l[1]
        for _, x in ipairs(l) do
          if x.v < lo.v then lo = x end
          if x.v > hi.v then hi = x end
        end
        local r, r_err = ratio(hi.v, hi.e, lo.v, lo.e)
        parts[#parts + 1] = {phi = phi, lo = lo, hi = hi, flat = r + K * r_err < FLAT_RATIO,
                             z = (hi.v - lo.v) / math.sqrt(hi.e ^ 2 + lo.e ^ 2), pairs = #l * (#l - 1) / 2}
      end
    end
    -- the largest and smallest of n values are the extreme of n(n-1)/2
    -- pairs: Bonferroni over every pair at every phi
    local tests = 0
    for _, x in ipairs(parts) do tests = tests + x.pairs end
    local zmax, text = #parts > 0 and bonferroni_z(tests, true) or 0, {}
    for _, x in ipairs(parts) do
      if x.z > zmax then n_dep = n_dep + 1 elseif x.flat then n_flat = n_flat + 1 end
      text[#text + 1] = string.format("φ %g: %.3g to %.3g", x.phi, x.lo.v, x.hi.v)
    end
    row(e.id, e.claim, e.paper,
        string.format("largest and smallest over Q apart by %.2fσ at %d of %d φ, flat at %d (%s)", zmax,
                      n_dep, #parts, n_flat, table.concat(text, "; ")),
        #parts == 0 and {"inconclusive", "no data"}
          or {n_dep > 0 and 2 * n_dep >= #parts and "agree" or 2 * n_flat > #parts and "disagree"
                or "inconclusive",
              "apart at half the φ or more, " .. bonferroni_words(tests, true)
                .. " (the pairs of Q at every φ)"
                .. " (where it is largest is not judged); flat at more than half, the largest over "
                .. "the smallest below 1.26 (a tenth of a decade on the paper's log axis) by 2σ: "
                .. "disagree"}, grid)
  end
  -- for the rules after these
  c.span_text, c.fractions, c.KIN_TOP, c.eos_fraction = span_text, fractions, KIN_TOP, eos_fraction
  return R
end
