-- account/judges.lua — the account's rules (claims.lua): how a row's
-- numbers become a verdict and its tolerance in words. A rule that could
-- not have failed asks, through reading.need_precision, for the errors
-- that would decide it.
local need_precision = require("account.reading").need_precision

local function pm(v, e, digits)
  local f = "%." .. (digits or 3) .. "g"
  return string.format(f .. " ± " .. "%.2g", v, e)
end
local function within(v, e, target, k) return math.abs(v - target) <= (k or 2) * e end
-- x/y and its error, the relative errors in quadrature
local function ratio(x, ex, y, ey)
  local r = x / y
  return r, math.abs(r) * math.sqrt((ex / x) ^ 2 + (ey / y) ^ 2)
end
local K = 2  -- standard errors in every tolerance

-- The |z| beyond which n tests reject together at 1% (Bonferroni: each
-- at 1%/n), two-sided or one-sided: the normal quantile, by bisection on
-- erfc (Abramowitz & Stegun 7.1.26, error below 1.5e-7).
local function erfc(x)
  local t = 1 / (1 + 0.3275911 * x)
  return t * (0.254829592 + t * (-0.284496736 + t * (1.421413741 + t * (-1.453152027
         + t * 1.061405429)))) * math.exp(-x * x)
end
local function bonferroni_z(n, one_sided)
  local tail = 0.01 / n * (one_sided and 2 or 1)  -- P(|Z| > z) wanted
  local lo, hi = 0, 10
  for _ = 1, 60 do
    local mid = (lo + hi) / 2
    if erfc(mid / math.sqrt(2)) > tail then lo = mid else hi = mid end
  end
  return lo
end
-- the normal quantiles 2.5758 (two-sided 1%) and 3.1888 (7 tests), as tables give them
assert(math.abs(bonferroni_z(1) - 2.5758) < 2e-4 and math.abs(bonferroni_z(7) - 3.1888) < 2e-4
       and math.abs(bonferroni_z(1, true) - 2.3263) < 2e-4, "bonferroni_z is off")
-- Student's t: the one-sided tail P(T > t) for dof degrees of freedom (any
-- positive real, Welch's), through the regularized incomplete beta
-- function (its continued fraction, Lentz's method; Numerical Recipes
-- 6.4), and the t beyond which that tail is `tail`, by bisection. For a
-- mean of a few runs whose only error is their scatter.
local function log_gamma(x)  -- Lanczos, g = 7, 9 terms: relative error below 1e-13 for x > 0
  local c = {0.99999999999980993, 676.5203681218851, -1259.1392167224028, 771.32342877765313,
             -176.61502916214059, 12.507343278686905, -0.13857109526572012,
             9.9843695780195716e-6, 1.5056327351493116e-7}
  x = x - 1
  local sum, t = c[1], x + 7.5
  for i = 2, 9 do sum = sum + c[i] / (x + i - 1) end
  return 0.5 * math.log(2 * math.pi) + (x + 0.5) * math.log(t) - t + math.log(sum)
end
local function incomplete_beta(a, b, x)
  if x <= 0 then return 0 elseif x >= 1 then return 1 end
  if x > (a + 1) / (a + b + 2) then return 1 - incomplete_beta(b, a, 1 - x) end
  local front = math.exp(log_gamma(a + b) - log_gamma(a) - log_gamma(b) + a * math.log(x)
                         + b * math.log(1 - x)) / a
  local tiny, f, c, d = 1e-300, 1, 1, 0
  for i = 0, 300 do
    local m = i // 2
    local num
    if i == 0 then num = 1
    elseif i % 2 == 0 then num = m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m))
    else num = -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1)) end
    d = 1 + num * d
    d = 1 / (math.abs(d) < tiny and tiny or d)
    c = 1 + num / c
    if math.abs(c) < tiny then c = tiny end
    f = f * c * d
    if math.abs(1 - c * d) < 1e-14 then return front * (f - 1) end
  end
  return front * (f - 1)
end
local function t_tail(t, dof) return 0.5 * incomplete_beta(dof / 2, 0.5, dof / (dof + t * t)) end
local function t_quantile(tail, dof)
  local lo, hi = 0, 1e6
  for _ = 1, 200 do
    local mid = (lo + hi) / 2
    if t_tail(mid, dof) > tail then lo = mid else hi = mid end
  end
  return lo
end
-- as tables give them: 12.706 (1 dof), 4.303 (2) at 2.5%, 3.169 (10) at 0.5%
assert(math.abs(t_quantile(0.025, 1) - 12.706) < 2e-3 and math.abs(t_quantile(0.025, 2) - 4.3027) < 2e-4
       and math.abs(t_quantile(0.005, 10) - 3.1693) < 2e-4, "t_quantile is off")
local function bonferroni_words(n, one_sided)
  return string.format("|z| ≤ %.2f, Bonferroni for %d %stests at 1%%", bonferroni_z(n, one_sided),
                       n, one_sided and "one-sided " or "")
end

local function g2(x) return string.format("%.2g", x) end

-- An error estimated with few degrees of freedom (a fit's, scaled by
-- sqrt(chi2/dof) where it misfits: analysis/fit.c) is judged by Student's
-- t at the tail that K standard errors cut from a normal, not by K: the
-- multiplier for dof (nil: a known error, K itself), and the dof a fit's
-- errors carry (nil where its misfit did not scale them).
local K_TAIL = 0.5 * erfc(K / math.sqrt(2))
local function k_for(dof) return dof and t_quantile(K_TAIL, dof) or K end
local function fit_dof(fit) return fit.chi2_dof > 1 and fit.dof or nil end
-- the dof of a difference of two fits' values: the fewer of theirs, nil
-- where neither misfit scaled its errors
local function fewer_dof(f, g)
  local d0, d1 = fit_dof(f), fit_dof(g)
  if not (d0 or d1) then return nil end
  return math.min(d0 or math.huge, d1 or math.huge)
end
local function k_words(dof)
  return dof and string.format("t(%d) %.3g σ", dof, k_for(dof)) or "2σ"
end
-- Bonferroni's bound for n tests at 1% together, two-sided unless
-- one_sided: the normal's, or Student's t at the same tail for dof
local function bonferroni_k(n, one_sided, dof)
  if not dof then return bonferroni_z(n, one_sided) end
  return t_quantile(0.01 / n / (one_sided and 1 or 2), dof)
end

-- ours ± err against the paper's value ± paper_err: agree when
-- |ours - paper| <= k sqrt(err^2 + paper_err^2) + allowance (o.why says
-- what the allowance is for; k is K, or Student's t where o.dof says the
-- error carries that few); disagree beyond that; inconclusive, not agree,
-- when k sqrt(...) alone exceeds o.resolution, so that it could not have
-- failed. A row without data is inconclusive.
local function judge(o)
  if not (o.ours == o.ours and o.err == o.err) then return {"inconclusive", "no data"} end
  local sigma = math.sqrt(o.err ^ 2 + (o.paper_err or 0) ^ 2)
  local k = k_for(o.dof)
  local tol = k * sigma + (o.allowance or 0)
  local text = string.format("|Δ| = %s against %s = %s %s%s", g2(math.abs(o.ours - o.paper)),
                             g2(tol), k_words(o.dof), g2(k * sigma),
                             (o.allowance or 0) > 0 and " + " .. g2(o.allowance) .. " (" .. o.why
                               .. ")" or "")
  if math.abs(o.ours - o.paper) > tol then return {"disagree", text} end
  if o.resolution and k * sigma > o.resolution then  -- it agrees, but could not have failed
    need_precision(k * sigma / o.resolution)
    return {"inconclusive", text .. "; " .. k_words(o.dof) .. " exceeds the resolution "
                            .. g2(o.resolution)}
  end
  return {"agree", text}
end

-- values {v, e, where} against the paper's range [lo, hi]: each inside
-- within k e + allowance, k Bonferroni's for the number of values;
-- inconclusive when some 2e exceeds the range's width (that value could
-- not decide).
local function judge_range(values, lo, hi, allowance, why)
  if #values == 0 then return {"inconclusive", "no data"} end
  local k = bonferroni_z(#values)  -- one test per value, the row fails on any
  local outside, loose = {}, {}
  for _, x in ipairs(values) do
    local tol = k * x.e + (allowance or 0)
    if not (x.v == x.v and x.e == x.e) then loose[#loose + 1] = x.where  -- unknown: decides nothing
    elseif x.v < lo - tol or x.v > hi + tol then outside[#outside + 1] = x.where
    elseif K * x.e > hi - lo then loose[#loose + 1] = x.where; need_precision(K * x.e / (hi - lo)) end
  end
  local text = string.format("each of %d values within %.3g to %.3g by %.2fσ (Bonferroni at 1%%)%s",
                             #values, lo, hi, k,
                             (allowance or 0) > 0 and " + " .. g2(allowance) .. " (" .. why .. ")"
                               or "")
  if #outside > 0 then
    return {"disagree", text .. "; outside: " .. table.concat(outside, ", ")}
  end
  if #loose > 0 then
    return {"inconclusive", text .. "; 2σ wider than the range at " .. table.concat(loose, ", ")}
  end
  return {"agree", text}
end

-- a weighted least-squares line y = c + s x through {x, y, e}: s, its error
local function slope(xs, ys, es)
  local S, Sx, Sy, Sxx, Sxy = 0, 0, 0, 0, 0
  for i = 1, #xs do
    local w = 1 / es[i] ^ 2
    S, Sx, Sy = S + w, Sx + w * xs[i], Sy + w * ys[i]
    Sxx, Sxy = Sxx + w * xs[i] ^ 2, Sxy + w * xs[i] * ys[i]
  end
  local det = S * Sxx - Sx * Sx
  return (S * Sxy - Sx * Sy) / det, math.sqrt(S / det)
end

local function rule(ok, words) return {ok and "agree" or "disagree", words} end

return {K = K, pm = pm, within = within, ratio = ratio, erfc = erfc, bonferroni_z = bonferroni_z,
        t_quantile = t_quantile, k_for = k_for, k_words = k_words, fit_dof = fit_dof,
        fewer_dof = fewer_dof,
        bonferroni_k = bonferroni_k,
        bonferroni_words = bonferroni_words, g2 = g2, judge = judge, judge_range = judge_range,
        slope = slope, rule = rule}
