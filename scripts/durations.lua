-- durations.lua — what does "the average duration of a collision" measure?
-- The reference's tau_dur rises "over two orders of magnitude" from Q = 500
-- to Q = 0.1 at phi = 0.78 (its Fig. 11a); bagnold's rises 20-fold. This
-- script follows every contact of a steady state step by step and computes
-- tau_dur under the candidate definitions:
--
--   bagnold run scripts/durations.lua [data=data/paper] [phi=0.78] [Q=0.1]
--       [rate=1e-4] [seed=1] [time=3000] [dt=paper|accurate] > FILE
--
-- It brings a fresh system at (phi, Q) to its steady state at `rate` by the
-- campaign's ladder (4 strain at 1e-3 and 4e-4, 3 at the rate; the committed
-- runs in `data` at the point are printed beside, to check that the state is
-- theirs), then follows it for `time` tau_e, one step at a time, finds the pairs that overlap after each step (a candidate list of
-- pairs within d_ij + 0.3, rebuilt every 100 steps, through the same
-- Lees-Edwards images as the engine), and keeps each contact's start and end
-- step. Then, for a merge gap g (a pair apart for at most g steps counts as
-- one contact; g = 0 is bagnold's own count):
--
--   nu        contacts begun per disk per tau_e
--   tau_n     the number-weighted mean of the durations of contacts that
--             began and ended in the window (bagnold's tau_dur)
--   tau_t     the time-weighted mean <tau^2>/<tau>: the mean duration of the
--             contact a disk is in at a random instant
--   tau_c     a censored estimate: the total contact time in the window over
--             the contacts begun in it (the open ones counted to the end)
--   Z/2nu     the contact number over twice the rate: what <Z> = 2 tau nu
--             asks tau to be (Little's law for the number of contacts)
--
-- and the durations' quantiles. Contacts open at the window's start are
-- left out of the means (their start is unknown) and counted.
local bagnold = require "bagnold"

local a = bagnold.args{data = "data/paper", phi = 0.78, Q = 0.1, rate = 1e-4, seed = 1,
                      time = 3000, dt = "paper"}
-- the committed runs at this point, for comparison
local committed = {}
for _, r in ipairs(bagnold.open(a.data):runs()) do
  if not r.tag and r.phi == a.phi and r.Q == a.Q and r.rate == a.rate then
    committed[#committed + 1] = r
  end
end
-- a steady state by the campaign's ladder: 4 strain at 1e-3 and at 4e-4,
-- then 3 strain at the rate
local sys <close> = bagnold.system{N = 1024, phi = a.phi, Q = a.Q, rate = 1e-3, seed = a.seed,
                                   dt = a.dt}
for _, rung in ipairs{{1e-3, 4}, {4e-4, 4}, {a.rate, 3}} do
  sys.rate = rung[1]
  sys:run{strain = rung[2]}
end
local N, L, d = sys.N, sys.L, sys:diameters()
local steps = math.floor(a.time / sys.dt + 0.5)
local skin, rebuild_every = 0.3, 100
if bagnold.estimating then  -- the steps followed are counted, and none is taken
  sys:run{steps = steps}
  return
end

-- the separation of i and j through the nearest image, with the image's
-- row (-1, 0, 1) fixed at the list's rebuild so a pair keeps its image
local function separation(x, y, i, j, row)
  local dy = y[i] - y[j] - row * L
  local dx = x[i] - x[j] - row * (sys.strain * L % L)
  dx = dx - L * math.floor(dx / L + 0.5)
  return dx, dy
end

local function coordinates()
  local x, y = {}, {}
  for i, p in ipairs(sys:positions()) do x[i], y[i] = p[1], p[2] end
  return x, y
end

-- candidate pairs: brute force over a cell grid of side >= max d + skin
local function candidates(x, y)
  local cells = math.max(3, math.floor(L / (1.4 + skin)))
  local side, grid = L / cells, {}
  local function cell(i)
    local cx = math.floor((x[i] / L + 0.5) * cells) % cells
    local cy = math.floor((y[i] / L + 0.5) * cells) % cells
    return cx, cy
  end
  for i = 1, N do
    local cx, cy = cell(i)
    local k = cy * cells + cx
    grid[k] = grid[k] or {}
    table.insert(grid[k], i)
  end
  local list = {}
  for i = 1, N do
    local cx, cy = cell(i)
    for oy = -1, 1 do
      local ny, row = cy + oy, 0
      if ny < 0 then ny, row = ny + cells, -1 elseif ny >= cells then ny, row = ny - cells, 1 end
      -- across the top or bottom the images slide: search the whole row
      local xs = row == 0 and {cx - 1, cx, cx + 1} or nil
      if not xs then xs = {} for c = 0, cells - 1 do xs[#xs + 1] = c end end
      for _, nx in ipairs(xs) do
        local members = grid[ny * cells + nx % cells]
        for _, j in ipairs(members or {}) do
          if j > i then  -- each pair once: the cells' neighbourhood is symmetric
            local dx, dy = separation(x, y, i, j, row)
            local reach = (d[i] + d[j]) / 2 + skin
            if dx * dx + dy * dy < reach * reach then
              list[#list + 1] = {i, j, row, (d[i] + d[j]) / 2}
            end
          end
        end
      end
    end
  end
  return list
end

-- contacts: open[key] = start step; closed: {start, end} pairs
local open, closed, first_open = {}, {}, 0
local contact_steps = 0
local x, y = coordinates()
local list = candidates(x, y)
for _, c in ipairs(list) do
  local dx, dy = separation(x, y, c[1], c[2], c[3])
  if dx * dx + dy * dy < c[4] * c[4] then
    open[c[1] * N + c[2]] = -1  -- began before the window
    first_open = first_open + 1
  end
end
local progress_every = math.max(1, steps // 20)
for step = 1, steps do
  sys:run{steps = 1}
  x, y = coordinates()
  if step % rebuild_every == 0 then list = candidates(x, y) end
  local now = {}
  for _, c in ipairs(list) do
    local dx, dy = separation(x, y, c[1], c[2], c[3])
    if dx * dx + dy * dy < c[4] * c[4] then now[c[1] * N + c[2]] = true end
  end
  for key in pairs(now) do
    contact_steps = contact_steps + 1
    if not open[key] then open[key] = step end
  end
  for key, start in pairs(open) do
    if not now[key] then
      closed[#closed + 1] = {key, start, step}  -- last step in contact: step - 1
      open[key] = nil
    end
  end
  if step % progress_every == 0 then
    io.stderr:write(string.format("durations: step %d of %d, %d contacts ended\n", step, steps,
                                  #closed))
  end
end

local dt, window = sys.dt, steps * sys.dt
local Z = 2 * contact_steps / steps / N
local lines = {}
local function say(fmt, ...) lines[#lines + 1] = string.format(fmt, ...) end
say("# durations.lua: phi %g, Q %g, rate %g, seed %d, dt %g (%s), %d steps = %g tau_e, N %d",
    a.phi, a.Q, a.rate, a.seed, dt, a.dt, steps, window, N)
for _, r in ipairs(committed) do
  say("# committed %s: Z %.4f, nu_coll %.5g, tau_dur %.3f +- %.3f", r.name, r.Z, r.nu_coll,
      r.tau_dur, (r.err or {}).tau_dur or 0 / 0)
end
say("# here: Z %.4f; contacts open at the start %d, at the end %d", Z,
    first_open, (function() local n = 0 for _ in pairs(open) do n = n + 1 end return n end)())
say("%-6s %-9s %-10s %-10s %-10s %-10s %-8s %-8s %-8s %-8s", "gap", "contacts", "nu", "tau_n",
    "tau_t", "tau_c", "Z/2nu", "q10", "median", "q90")

for _, gap in ipairs{0, 1, 2, 5, 20, 100} do
  -- merge each pair's consecutive contacts apart for at most gap steps
  table.sort(closed, function(p, q) return p[1] < q[1] or (p[1] == q[1] and p[2] < q[2]) end)
  local merged = {}
  for _, c in ipairs(closed) do
    local last = merged[#merged]
    if last and last[1] == c[1] and c[2] >= 0 and last[3] >= 0 and c[2] - last[3] <= gap then
      last[3] = c[3]
    else
      merged[#merged + 1] = {c[1], c[2], c[3]}
    end
  end
  -- open contacts at the end join their pair's last closed one the same way
  local begun, durations, sum, sum2, censored_time = 0, {}, 0, 0, 0
  local open_begun = {}
  for key, start in pairs(open) do open_begun[key] = start end
  local last_of = {}
  for k, m in ipairs(merged) do last_of[m[1]] = k end
  for key, start in pairs(open_begun) do
    local k = last_of[key]
    if k and start >= 0 and merged[k][2] >= 0 and start - merged[k][3] <= gap then
      censored_time = censored_time + (steps + 1 - merged[k][2])
      table.remove(merged, k)  -- it is still open: not a finished contact
      for kk, m in ipairs(merged) do last_of[m[1]] = kk end
    elseif start >= 0 then
      begun = begun + 1
      censored_time = censored_time + (steps + 1 - start)
    end
  end
  for _, m in ipairs(merged) do
    if m[2] >= 0 then
      begun = begun + 1
      local tau = (m[3] - m[2]) * dt
      durations[#durations + 1] = tau
      sum, sum2 = sum + tau, sum2 + tau * tau
      censored_time = censored_time + (m[3] - m[2])
    end
  end
  table.sort(durations)
  local function quantile(f) return durations[math.max(1, math.floor(f * #durations + 0.5))] end
  local nu = begun / N / window
  say("%-6d %-9d %-10.5g %-10.4g %-10.4g %-10.4g %-8.4g %-8.4g %-8.4g %-8.4g", gap, #durations, nu,
      sum / #durations, sum2 / sum, censored_time * dt / begun, Z / (2 * nu), quantile(0.1),
      quantile(0.5), quantile(0.9))
end

io.write(table.concat(lines, "\n"), "\n")
