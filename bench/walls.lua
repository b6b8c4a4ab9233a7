-- walls.lua — ns per particle-step of a flow between walls (core/engine/walls.h)
-- beside the Lees-Edwards box at the same N, phi, Q and shear rate, and of a
-- flow down an incline (gravity, a free surface), the systems stepped in
-- turn, medians of 5: `bagnold run bench/walls.lua` by hand, with nothing
-- else running. The walls' boxes hold more room than disks (twice the
-- channel under a pressure or above a free surface): their cell lists span it.
local N, steps = 4096, 10000
local function warm(s) s:run{time = 3000} return s end
local systems = {
  {"Lees-Edwards", warm(bagnold.system{N = N, phi = 0.82, Q = 1, rate = 1e-3, seed = 2})},
  {"rough walls, fixed height", warm(bagnold.system{N = N, phi = 0.82, Q = 1, seed = 2,
                                                    walls = {kind = "rough", velocity = 0.05}})},
  {"rough walls, pressure", warm(bagnold.system{N = N, phi = 0.5, Q = 1, seed = 2,
                                                walls = {kind = "rough", velocity = 0.05, pressure = 1e-3}})},
  {"incline, free surface", warm(bagnold.system{N = N, phi = 0.8, Q = 1, seed = 2,
                                                walls = {kind = "rough", top = "none"},
                                                gravity = {g = 1e-4, angle = 10}})},
}
local t = {}
for r = 1, 5 do
  for k, entry in ipairs(systems) do
    local c = os.clock()
    entry[2]:run{steps = steps}
    t[k] = t[k] or {}
    t[k][r] = (os.clock() - c) / (N * steps) * 1e9
  end
end
for k, entry in ipairs(systems) do
  table.sort(t[k])
  print(string.format("%-28s N %d: %.2f ns/particle-step (median of 5), %.2f times the box's",
                      entry[1], N, t[k][3], t[k][3] / t[1][3]))
end
