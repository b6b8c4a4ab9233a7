-- bagnold.plot: figures drawn by gnuplot (PNG through its cairo terminal,
-- and SVG) from series of numbers: the layer under the reference's figures
-- (bagnold.figures) and under any figure of your own. It knows no figure.
--
--   plot.figure(DIR, spec)   draws DIR/NAME.png and DIR/NAME.svg (DIR must exist:
--                            bagnold.make_dir); returns {png, svg} and gnuplot's
--                            warnings (or nil), or nil and why nothing was drawn
--   spec = {name, title, xlabel, ylabel, logx, logy, zero (the line y = 0), key (gnuplot's
--           "set key", default "outside right top"), xrange = {lo, hi}, yrange = {lo, hi},
--           xtics = step, yformat (gnuplot's format of the y labels), marks = {{x =, label =, arrow = true (an arrow down from the
--           top, as at Q*; else a dashed line across, as at phi_J), color}, ...},
--           series = {{label ("": no legend entry), x = {...}, y = {...}, err = {...} or nil,
--                      lines = true (a curve, no points), points = true (no line
--                      joining them, as under a fit), color = k (the k-th of ten
--                      colours that stay apart; -1 black), pt, filled, dt}, ...}}
--        or {name, title, layout = {rows, columns}, panels = {spec, ...}}: several panels
--     points that are NaN, or <= 0 on a log axis, are left out; a figure with
--     none is not drawn. The axes end 4% beyond the points, their error bars
--     and marks (curves do not widen them) unless xrange/yrange say otherwise.
--     Every text goes to gnuplot single-quoted (quote): none can run a
--     command, and the files are written in place whole.
--   plot.program(spec, terminal, path)   the gnuplot program figure runs, as text
--
--   plot.series(points, key, f, label)   a series over points: x = p[key], y, err = f(p)
--   plot.get(q)                          f of quantity q: p[q], p.err[q]
--   plot.ratio(a, b, absolute)           f of p[a] / p[b], the errors in quadrature
--   plot.curve(model, p, x1, x2, label, color)
--                                        a bagnold.fit model's curve over [x1, x2], log x
--   plot.fmt(v)                          a number for a label, 4 digits
--   plot.quote(s)                        s as a gnuplot string no text can turn into code
--
--   plot.set{who, command, about, points}
--                                        a set of named figures of a results directory,
--                                        as bagnold.figures is one (points: how its runs
--                                        become points, default bagnold.points.of):
--     set.add(names, make)               a figure: its name (or names, for several files
--                                        drawn from one computation) and
--                                        make(points, runs, store, out, notes) -> a spec, a
--                                        list of specs (each with its name), "drawn" (it
--                                        wrote out/NAME.png and .svg itself) or nil and why
--                                        not; notes is a list to add one-line notes to
--     set.names(), set.all(store_or_dir, {out, only = {names}, tag}) -> files, notes
--                                        (tag: the runs of that sweep, as the main grid)
--     set.main(...)                      a command's arguments: RESULTS [FIGURE ...] [-o DIR]
--                                        [--tag TAG]
--
-- A figure of your own is a few lines, e.g. G' and G'' against frequency:
--
--   local plot = require "bagnold.plot"
--   bagnold.make_dir("figs")
--   plot.figure("figs", {name = "moduli", title = "storage and loss moduli",
--                        xlabel = "ω", ylabel = "G", logx = true, logy = true,
--                        series = {plot.series(pts, "omega", plot.get("G1"), "G′"),
--                                  plot.series(pts, "omega", plot.get("G2"), "G″")}})
local bagnold = require "bagnold"
local points = require "bagnold.points"

local M = {}

-- A gnuplot string literal that no text can turn into code: text read from
-- a results directory (a law's name, a tag, the directory's own name)
-- reaches these programs. Single quotes, because gnuplot substitutes
-- backquoted commands and @macros only inside double quotes or outside
-- strings; a quote is doubled, its one escape; control characters (a
-- newline would end the command) and backquotes become '?'.
local function quote(s)
  return "'" .. tostring(s):gsub("[%c`]", "?"):gsub("'", "''") .. "'"
end
M.quote = quote

-- Ten colours that stay apart (Tableau's), so that up to ten series never
-- share one (the eleventh on takes them again, with another marker); -1
-- is black, for fits and guides.
local palette = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
                 "#7f7f7f", "#bcbd22", "#17becf"}
local function colour(k)
  if k < 0 then return 'rgb "black"' end
  return 'rgb "' .. palette[(k - 1) % #palette + 1] .. '"'
end

local function drawable(spec, s, i)
  local x, y = s.x[i], s.y[i]
  return y == y and x == x and (not spec.logy or y > 0) and (not spec.logx or x > 0)
end

-- The extent of what a panel shows: its data points with their error bars,
-- its marks, and the line y = 0 where it draws one. Curves (fits, guides)
-- do not widen it, so that a guide drawn over [0.05, 1000] does not push
-- the axes past the data; a panel of curves alone is spanned by them.
local function extent(spec)
  local e = {x = {math.huge, -math.huge}, y = {math.huge, -math.huge}}
  local function take(axis, v)
    if v == v and (axis == "x" and not spec.logx or axis == "y" and not spec.logy or v > 0) then
      e[axis][1], e[axis][2] = math.min(e[axis][1], v), math.max(e[axis][2], v)
    end
  end
  for pass = 1, 2 do
    for _, s in ipairs(spec.series) do
      if (pass == 1) == not s.lines then
        for i = 1, #s.x do
          if drawable(spec, s, i) then
            take("x", s.x[i])
            take("y", s.y[i])
            local err = not s.lines and s.err and s.err[i] or 0
            if err == err and err > 0 then take("y", s.y[i] - err); take("y", s.y[i] + err) end
          end
        end
      end
    end
    if e.x[1] <= e.x[2] then break end
  end
  for _, m in ipairs(spec.marks or {}) do take("x", m.x) end
  if spec.zero then take("y", 0) end
  return e
end

-- [lo, hi] padded by 4% of its span (of its logarithm on a log axis), so
-- that no point sits on the frame; a single value gets a span about it.
local function padded(lo, hi, log)
  if log then
    if lo == hi then return lo / 2, lo * 2 end
    local pad = (hi / lo) ^ 0.04
    return lo / pad, hi * pad
  end
  if lo == hi then
    local pad = math.max(math.abs(lo), 1)
    return lo - pad, lo + pad
  end
  local pad = 0.04 * (hi - lo)
  return lo - pad, hi + pad
end

-- Tics of a log axis over [lo, hi] that spans under three decades, where
-- gnuplot's own (powers of ten) would label three values or fewer: 1, 2, 5
-- times powers of ten, or a finer set, whichever first gives four.
local function log_tics(lo, hi)
  if hi > 1000 * lo then return nil end
  for _, set in ipairs{{1, 2, 5}, {1, 2, 3, 5, 7}, {1, 2, 3, 4, 5, 6, 7, 8, 9}} do
    local tics = {}
    for k = math.floor(math.log(lo, 10)), math.ceil(math.log(hi, 10)) do
      for _, m in ipairs(set) do
        local v = tonumber(string.format("%.6g", m * 10 ^ k))
        if v >= lo and v <= hi then tics[#tics + 1] = string.format("'%g' %g", v, v) end
      end
    end
    if #tics >= 4 or set[9] then return "(" .. table.concat(tics, ", ") .. ")" end
  end
end

-- The commands of one panel: its axes, guides and plot command (nil: no
-- point of it can be drawn).
local function panel(spec)
  local out = {"set title " .. quote(spec.title or spec.name or "")}
  out[#out + 1] = "set xlabel " .. quote(spec.xlabel or "")
  out[#out + 1] = "set ylabel " .. quote(spec.ylabel or "") .. " offset 1,0"
  if spec.logx then out[#out + 1] = "set logscale x" end
  if spec.logy then out[#out + 1] = "set logscale y" end
  local e = extent(spec)
  if e.x[1] > e.x[2] then return nil end
  local xr = spec.xrange or {padded(e.x[1], e.x[2], spec.logx)}
  local yr = spec.yrange or {padded(e.y[1], e.y[2], spec.logy)}
  out[#out + 1] = string.format("set xrange [%.10g:%.10g]", xr[1], xr[2])
  out[#out + 1] = string.format("set yrange [%.10g:%.10g]", yr[1], yr[2])
  -- a log axis over more than four decades: powers of ten, where gnuplot's
  -- own labels would print every decimal of the smallest (0.00000010)
  -- (and %g under that: 1e-06 where gnuplot's own would print 0.0000010)
  for _, a in ipairs{{"x", xr, spec.logx}, {"y", yr, spec.logy}} do
    if a[3] then
      out[#out + 1] = "set format " .. a[1] .. (a[2][2] > 1e4 * a[2][1] and " '10^{%L}'" or " '%g'")
    end
  end
  if spec.xtics then out[#out + 1] = string.format("set xtics %.10g", spec.xtics) end
  for _, a in ipairs{{"x", xr}, {"y", yr}} do
    local axis, range = a[1], a[2]
    local tics = spec["log" .. axis] and not (axis == "x" and spec.xtics)
                 and log_tics(range[1], range[2])
    if tics then out[#out + 1] = "set " .. axis .. "tics " .. tics end
  end
  if spec.zero then out[#out + 1] = "set xzeroaxis lt -1 lw 1" end
  -- marks: a dashed vertical line across the panel (phi_J), or an arrow
  -- pointing down at a value from the top (Q*), each with its label
  for _, m in ipairs(spec.marks or {}) do
    if m.x >= xr[1] and m.x <= xr[2] then
      local lc = colour(m.color or -1)
      if m.arrow then
        -- past the palette's ten, as a series takes squares, its arrow is open
        local head = (m.color or -1) > #palette and "head empty" or "head filled"
        out[#out + 1] = string.format("set arrow from %.10g, graph 0.97 to %.10g, graph 0.84 "
                                      .. "%s size graph 0.015,20 lw 2 lc %s", m.x, m.x, head, lc)
        if m.label then
          out[#out + 1] = string.format("set label %s at %.10g, graph 0.82 center front tc %s",
                                        quote(m.label), m.x, lc)
        end
      else
        out[#out + 1] = string.format("set arrow from %.10g, graph 0 to %.10g, graph 1 nohead "
                                      .. "dt 2 lw 1.5 lc %s", m.x, m.x, lc)
        if m.label then  -- beside the line, on the side with room
          local right = spec.logx and math.log(m.x / xr[1]) > 0.5 * math.log(xr[2] / xr[1])
                        or not spec.logx and m.x - xr[1] > 0.5 * (xr[2] - xr[1])
          out[#out + 1] = string.format("set label %s at %.10g, graph 0.04 offset %s,0 %s "
                                        .. "front tc %s", quote(m.label), m.x,
                                        right and "-0.6" or "0.6", right and "right" or "left", lc)
        end
      end
    end
  end
  -- the legend in a smaller font than the axes, so that it never takes
  -- half the figure; a series labelled "" has no entry, and a panel of
  -- none has no legend
  local entries = 0
  for _, s in ipairs(spec.series) do
    if (s.label or "") ~= "" then entries = entries + 1 end
  end
  if entries == 0 then
    out[#out + 1] = "unset key"
  else
    out[#out + 1] = "set key " .. (spec.key or "outside right top") .. " box font ',10' "
                    .. "samplen 2 spacing 1.1"
  end
  if spec.yformat then out[#out + 1] = "set format y " .. quote(spec.yformat) end
  out[#out + 1] = "set grid"
  -- a guide line (y = 1, a slope) may run from beyond the axes on both
  -- sides; gnuplot draws no such segment unless told to
  out[#out + 1] = "set clip two"
  local plots = {}
  for k, s in ipairs(spec.series) do
    local rows = {}
    for i = 1, #s.x do
      if drawable(spec, s, i) then
        rows[#rows + 1] = string.format("%.10g %.10g %.10g", s.x[i], s.y[i], s.err and s.err[i] or 0)
      end
    end
    if #rows > 0 then
      local block = string.format("$D%d_%d", spec.index or 1, k)
      out[#out + 1] = block .. " << EOD"
      for _, r in ipairs(rows) do out[#out + 1] = r end
      out[#out + 1] = "EOD"
      local color = colour(s.color or k)
      -- past the palette's ten a colour comes round again: its series then
      -- take squares, not circles, so that up to twenty never look alike
      local again = (s.color or k) > #palette
      local pt = s.pt or (again and (s.filled and 5 or 4)) or (s.filled and 7 or 6)
      local dt = s.dt and string.format(" dt %d", s.dt) or ""
      local style
      if s.lines then
        style = string.format("with lines lw 2 lc %s%s", color, dt)
      elseif s.points then
        style = string.format("with %s pt %d lc %s", s.err and "yerrorbars" or "points", pt, color)
      elseif s.err then
        style = string.format("with yerrorlines pt %d lc %s%s", pt, color, dt)
      else
        style = string.format("with linespoints pt %d lc %s%s", pt, color, dt)
      end
      local using = s.err and not s.lines and "1:2:3" or "1:2"
      local title = (s.label or "") == "" and "notitle" or "title " .. quote(s.label)
      plots[#plots + 1] = string.format("%s using %s %s %s", block, using, style, title)
    end
  end
  if #plots == 0 then return nil end
  out[#out + 1] = "plot " .. table.concat(plots, ", \\\n     ")
  return out
end

-- The gnuplot program for one output terminal: one panel, or the panels of
-- spec.panels in a grid of spec.layout = {rows, columns} under spec.title.
local function program(spec, terminal, path)
  local out = {terminal, "set output " .. quote(path), "set encoding utf8"}
  local panels = spec.panels or {spec}
  if spec.panels then
    local layout = spec.layout or {1, #panels}
    out[#out + 1] = string.format("set multiplot layout %d,%d title %s", layout[1], layout[2],
                                  quote(spec.title or spec.name))
  end
  local drawn = 0
  for i, p in ipairs(panels) do
    p.index = i
    local text = panel(p)
    if spec.panels then
      out[#out + 1] = "reset"  -- each panel starts from gnuplot's defaults
      out[#out + 1] = "set encoding utf8"
    else
      out[#out + 1] = "set lmargin 13"
      out[#out + 1] = "set bmargin 4.5"
      out[#out + 1] = "set tmargin 3"
    end
    if text then
      drawn = drawn + 1
      for _, line in ipairs(text) do out[#out + 1] = line end
    elseif spec.panels then
      out[#out + 1] = "set multiplot next"
    end
  end
  if drawn == 0 then return nil end
  if spec.panels then out[#out + 1] = "unset multiplot" end
  return table.concat(out, "\n") .. "\n"
end
M.program = program

-- Runs gnuplot on a program; what it prints (warnings) is returned, not shown.
local function run_gnuplot(text, what)
  local log = os.tmpname()
  local g = io.popen("gnuplot > '" .. log .. "' 2>&1", "w")
  if not g then error("plot: cannot start gnuplot (install Debian's gnuplot-nox)", 0) end
  g:write(text)
  local ok, how, code = g:close()
  local f = io.open(log)
  local said = f and f:read("a") or ""
  if f then f:close() end
  os.remove(log)
  if not ok then
    error(string.format("plot: gnuplot failed on %s (%s %s): %s", what, tostring(how),
                        tostring(code), said), 0)
  end
  return said
end

-- What a terminal writes begins with: a figure that does not is not
-- written (a full disk leaves gnuplot's file empty, and gnuplot says nothing).
local signature = {png = "\137PNG", svg = "<?xml"}

-- Draws spec for one terminal into DIR/NAME.EXT. gnuplot writes to a
-- fresh temporary file of a plain name, and the figure is then written
-- into place whole (bagnold.write_file): neither the directory's name nor
-- a link planted there can redirect it.
local function draw(dir, spec, ext, terminal)
  local text = program(spec, terminal, "TEMPORARY")
  if not text then return nil end
  local tmp = os.tmpname()
  local said
  local ok, err = pcall(function()
    said = run_gnuplot((text:gsub("set output 'TEMPORARY'", "set output " .. quote(tmp), 1)),
                       spec.name .. "." .. ext)
    local f = assert(io.open(tmp, "rb"))
    local bytes = f:read("a")
    f:close()
    if bytes:sub(1, #signature[ext]) ~= signature[ext] then
      error(string.format("plot: gnuplot wrote %d bytes for %s.%s, not a whole %s (is the "
                          .. "disk full?)", #bytes, spec.name, ext, ext:upper()), 0)
    end
    bagnold.write_file(dir, spec.name .. "." .. ext, bytes)
  end)
  os.remove(tmp)
  if not ok then error(err, 0) end
  return dir .. "/" .. spec.name .. "." .. ext, said
end

-- Writes DIR/NAME.png and DIR/NAME.svg; returns their paths, and gnuplot's
-- warnings if it had any.
function M.figure(dir, spec)
  local there = io.open(dir .. "/.", "r")  -- a directory (fopen opens one on POSIX)
  if not there then
    error(string.format("plot.figure: %s is not a directory: make it first "
                        .. "(bagnold.make_dir(%q))", dir, dir), 2)
  end
  there:close()
  local nonempty = false
  for _, p in ipairs(spec.panels or {spec}) do
    for _, s in ipairs(p.series) do
      for i = 1, #s.y do if s.y[i] == s.y[i] then nonempty = true end end
    end
  end
  if not nonempty then return nil, "no data" end
  local font = " size 1100,700 enhanced font 'DejaVu Sans,12'"
  local png, said = draw(dir, spec, "png", "set terminal pngcairo" .. font)
  if not png then return nil, "no data that can be drawn" end
  local svg = draw(dir, spec, "svg", "set terminal svg" .. font)
  return {png, svg}, said ~= "" and said or nil
end

-- Columns of a quantity over points sorted by key; f(p) -> value, error.
function M.series(pts, key, f, label)
  local s = {x = {}, y = {}, err = {}, label = label}
  for i, p in ipairs(pts) do
    s.x[i] = p[key]
    s.y[i], s.err[i] = f(p)
  end
  return s
end

-- The value and error of quantity q, as series wants them.
function M.get(q)
  return function(p) return p[q], p.err[q] end
end

-- a/b with the errors added in quadrature, relative (correlations ignored)
function M.ratio(a, b, absolute)
  return function(p)
    local r = p[a] / p[b]
    if absolute then r = math.abs(r) end
    return r, math.abs(r) * math.sqrt((p.err[a] / p[a]) ^ 2 + (p.err[b] / p[b]) ^ 2)
  end
end

-- A number for a label.
function M.fmt(v) return string.format("%.4g", v) end

-- A fitted curve over [x1, x2], evenly in log x.
function M.curve(model, p, x1, x2, label, color)
  local line = {x = {}, y = {}, lines = true, color = color, label = label, dt = 2}
  for i = 0, 60 do
    local x = x1 * (x2 / x1) ^ (i / 60)
    line.x[#line.x + 1], line.y[#line.y + 1] = x, bagnold.fit_eval(model, p, x)
  end
  return line
end

-- The names of o.only checked against a set's, as a set (nil: every figure).
local function wanted_of(set, only, who)
  if not (only and #only > 0) then return nil end
  local wanted, known = {}, {}
  for _, n in ipairs(set.names()) do known[n] = true end
  for _, n in ipairs(only) do
    if not known[n] then
      error(who .. ": unknown figure '" .. n .. "' (known: " .. table.concat(set.names(), ", ")
            .. ")", 0)
    end
    wanted[n] = true
  end
  return wanted
end

-- One figure of a set drawn into out, its old files first removed; the
-- files written and the notes are added to the lists.
local function draw_one(fig, wanted, pts, runs, store, out, files, notes)
  for _, n in ipairs(fig.names) do  -- a rerun leaves no stale figure behind
    if not wanted or wanted[n] then
      os.remove(out .. "/" .. n .. ".png")
      os.remove(out .. "/" .. n .. ".svg")
    end
  end
  local ok, specs, why = pcall(fig.make, pts, runs, store, out, notes)
  if not ok then  -- a figure of a sweep the directory does not hold is skipped, saying so
    local unheard = tostring(specs):match("analysis: (no point of .*)$")
    if not unheard then error(specs, 0) end
    specs, why = nil, unheard
  end
  if specs == "drawn" then
    files[#files + 1] = out .. "/" .. fig.names[1] .. ".png"
    files[#files + 1] = out .. "/" .. fig.names[1] .. ".svg"
  elseif not specs then
    notes[#notes + 1] = table.concat(fig.names, ", ") .. ": skipped, " .. why
  else
    if specs.series or specs.panels then specs = {specs} end
    for _, spec in ipairs(specs) do
      spec.name = spec.name or fig.names[1]
      if not wanted or wanted[spec.name] then
        local written, said = M.figure(out, spec)
        if written then
          for _, f in ipairs(written) do files[#files + 1] = f end
          if said then notes[#notes + 1] = spec.name .. ": gnuplot: " .. said:gsub("%s+$", "") end
        else
          notes[#notes + 1] = spec.name .. ": skipped, " .. said
        end
      end
    end
  end
end

-- The runs of the sweep tagged `tag` as the main grid, the others left
-- out: a campaign beside the main grid (paper.lua's "paper-rates") drawn
-- as the figures draw the main one. Each run is copied, its tag cleared.
local function as_main_grid(runs, tag, who, dir)
  local chosen, tags = {}, {}
  for _, r in ipairs(runs) do
    if r.tag == tag then
      local copy = {}
      for k, v in pairs(r) do copy[k] = v end
      copy.tag = nil
      chosen[#chosen + 1] = copy
    elseif r.tag and not tags[r.tag] then
      tags[r.tag], tags[#tags + 1] = true, r.tag
    end
  end
  if #chosen == 0 then
    table.sort(tags)
    error(string.format("%s: %s holds no run tagged '%s' (its tags: %s)", who, dir, tag,
                        #tags > 0 and table.concat(tags, ", ") or "none"), 0)
  end
  return chosen
end

-- Draws every figure of a set (or those in o.only) of a store or results
-- directory into o.out; returns the files written and the notes of those skipped.
local function draw_set(set, who, points_of, store, o)
  o = o or {}
  if type(store) == "string" then store = bagnold.open(store) end
  local out = o.out or (store.dir .. "/figures")
  local wanted = wanted_of(set, o.only, who)
  local runs = store:runs()
  if #runs == 0 then error(who .. ": " .. store.dir .. " holds no finished runs", 0) end
  if o.tag then runs = as_main_grid(runs, o.tag, who, store.dir) end
  bagnold.make_dir(out)
  local pts = points_of(runs)
  local files, notes = {}, {}
  for _, fig in ipairs(set.figures) do
    local any = not wanted
    for _, n in ipairs(fig.names) do any = any or wanted[n] end
    if any then draw_one(fig, wanted, pts, runs, store, out, files, notes) end
  end
  return files, notes
end

-- COMMAND RESULTS [FIGURE ...] [-o DIR]: draws a set, prints the notes.
local function command(set, who, usage, about, ...)
  local args = {...}
  local dir, out, tag, only = nil, nil, nil, {}
  local i = 1
  while i <= #args do
    local a = args[i]
    if a == "-o" or a == "--tag" then
      local v = args[i + 1]
      if not v then error(who .. ": " .. a .. " needs " .. (a == "-o" and "a directory" or "a tag"), 0) end
      if a == "-o" then out = v else tag = v end
      i = i + 1
    elseif a == "--help" or a == "-h" then
      io.write(usage, "\n\nDraws ", about, " from a results directory, as PNG and "
               .. "SVG (gnuplot),\ninto RESULTS/figures unless -o DIR is given; --tag TAG "
               .. "draws the sweep tagged TAG\nas the main grid. FIGURE names "
               .. "some of them:\n  ", table.concat(set.names(), "\n  "), "\n")
      return {}
    elseif not dir then
      dir = a
    else
      only[#only + 1] = a
    end
    i = i + 1
  end
  if not dir then
    io.stderr:write(usage, "\nfigures: ", table.concat(set.names(), " "), "\n")
    os.exit(2)
  end
  local files, notes = set.all(dir, {out = out, only = only, tag = tag})
  for _, n in ipairs(notes) do io.stderr:write("note: ", bagnold.printable((n:gsub("\n", " / ")), ""), "\n") end
  io.write(string.format("%d files written to %s\n", #files, out or (dir .. "/figures")))
  return files
end

-- A set of named figures: o = {who = "plot" (its errors begin so), command =
-- "bagnold plot" (its usage line), about = "the reference's figures" (its --help),
-- points = function(runs) (the points its figures get; bagnold.points.of)}.
function M.set(o)
  o = o or {}
  local who = o.who or "plot"
  local usage = "usage: " .. (o.command or "bagnold plot")
                .. " RESULTS [FIGURE ...] [-o DIR] [--tag TAG]"
  local set = {figures = {}}  -- {names, make}, in the order they are drawn
  function set.add(names, make)
    if type(names) == "string" then names = {names} end
    set.figures[#set.figures + 1] = {names = names, make = make}
  end
  function set.names()
    local list = {}
    for _, fig in ipairs(set.figures) do
      for _, n in ipairs(fig.names) do list[#list + 1] = n end
    end
    return list
  end
  function set.all(store, opts) return draw_set(set, who, o.points or points.of, store, opts) end
  function set.main(...) return command(set, who, usage, o.about or "its figures", ...) end
  return set
end

-- The reference's figures were plot.all; they are a layer above this one now.
function M.all()
  error("plot.all: the reference's figures are bagnold.figures now: "
        .. "require(\"bagnold.figures\").all(store_or_dir, o)", 2)
end

return M
