-- test_detector.lua — the automatic discard on real starts (issue 34 §1):
-- at phi 0.80 and 0.835 (N 256, Q 1, rate 1e-3), runs from a random start
-- and runs seeded from a rung 10 times faster (whose stress is some 100
-- times the steady one: p goes as rate^2), each measured 3 strain with
-- discard = "auto", give B_p and mu within 3 combined errors of a long
-- warmed run's, or say they are not steady (an unknown error is not
-- steady). The old detector kept the start-up: B_p 248-467 against some
-- 150, called steady.
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path
local check = require "check"
local bagnold = require "bagnold"

local seeds = 6
for _, phi in ipairs{0.80, 0.835} do
  local ref
  do  -- the long warmed run: 5 strain, then a window of 40
    local sys <close> = bagnold.system{N = 256, phi = phi, Q = 1, rate = 1e-3, seed = 99}
    sys:run{strain = 5}
    ref = sys:measure{strain = 40, discard = 0}
    check.ok(ref.err.Bp > 0 and ref.err.mu > 0, string.format("phi %g: the reference's errors", phi))
  end
  local flagged, agreeing = 0, 0
  for _, start in ipairs{"random", "faster"} do
    for seed = 1, seeds do
      local sys <close> = bagnold.system{N = 256, phi = phi, Q = 1, rate = 1e-3, seed = seed,}
      if start == "faster" then
        sys.rate = 1e-2
        sys:run{strain = 2}
        sys.rate = 1e-3
      end
      local m = sys:measure{strain = 3, discard = "auto"}
      local ok = true
      for _, q in ipairs{"Bp", "mu"} do
        local z = (m[q] - ref[q]) / math.sqrt(m.err[q] ^ 2 + ref.err[q] ^ 2)
        ok = ok and math.abs(z) <= 3
      end
      if m.steady then
        agreeing = agreeing + (ok and 1 or 0)
        check.ok(ok, string.format("phi %g, %s start, seed %d: B_p %.4g ± %.2g, mu %.3f ± %.3f "
                                   .. "against %.4g ± %.2g, %.3f ± %.3f, called steady", phi,
                                   start, seed, m.Bp, m.err.Bp, m.mu, m.err.mu, ref.Bp,
                                   ref.err.Bp, ref.mu, ref.err.mu))
      else
        flagged = flagged + 1
      end
    end
  end
  print(string.format("phi %g: of %d runs, %d steady and within 3 errors, %d flagged not steady",
                      phi, 2 * seeds, agreeing, flagged))
  -- a detector that flags everything would pass the rest: most must be judged
  check.ok(agreeing >= seeds, string.format("phi %g: only %d of %d runs steady", phi, agreeing,
                                             2 * seeds))
end
check.done()
