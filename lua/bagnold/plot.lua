-- bagnold.plot: figures drawn by gnuplot (PNG through its cairo terminal,
-- and SVG) from series of numbers: the layer under the reference's figures
-- (bagnold.figures) and under any figure of your own. It knows no figure.
--
--   plot.figure(DIR, spec)   draws DIR/NAME.png and DIR/NAME.svg (DIR must exist:
--                            bagnold.make_dir); returns {png, svg} and gnuplot's
--                            warnings (or nil), or nil and why nothing was drawn
--   spec = {name, title, xlabel, ylabel, logx, logy, zero (the line y = 0), key (gnuplot's
--           "set key", default "outside right top"), xrange = {lo, hi}, yrange = {lo, hi},
--           series = {{label, x = {...}, y = {...}, err = {...} or nil,
--                      lines = true (a curve, no points), color = k (the k-th of ten
--                      colours that stay apart; -1 black), pt, filled, dt}, ...}}
--     points that are NaN, or <= 0 on a log axis, are left out; a figure with
--     none is not drawn. Every text goes to gnuplot single-quoted (quote):
--     none can run a command, and the files are written in place whole.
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
--     set.names(), set.all(store_or_dir, {out, only = {names}}) -> files, notes
--     set.main(...)                      a command's arguments: RESULTS [FIGURE ...] [-o DIR]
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
-- share one; -1 is black, for fits and guides.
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

-- The gnuplot program for one output terminal.
local function program(spec, terminal, path)
  local out = {terminal, "set output " .. quote(path), "set encoding utf8",
               "set lmargin 13", "set bmargin 4.5", "set tmargin 3"}
  out[#out + 1] = "set title " .. quote(spec.title or spec.name)
  out[#out + 1] = "set xlabel " .. quote(spec.xlabel or "")
  out[#out + 1] = "set ylabel " .. quote(spec.ylabel or "") .. " offset 1,0"
  if spec.logx then out[#out + 1] = "set logscale x" end
  if spec.logy then out[#out + 1] = "set logscale y" end
  if spec.xrange then
    out[#out + 1] = string.format("set xrange [%.10g:%.10g]", spec.xrange[1], spec.xrange[2])
  end
  local lo, hi, xlo, xhi = math.huge, -math.huge, math.huge, -math.huge
  for _, s in ipairs(spec.series) do
    for i = 1, #s.x do
      if drawable(spec, s, i) then
        lo, hi = math.min(lo, s.y[i]), math.max(hi, s.y[i])
        xlo, xhi = math.min(xlo, s.x[i]), math.max(xhi, s.x[i])
      end
    end
  end
  if xlo == xhi and not spec.xrange then  -- one value: gnuplot would warn of an empty range
    out[#out + 1] = string.format("set xrange [%.10g:%.10g]", spec.logx and xlo / 2 or xlo - 1,
                                  spec.logx and xlo * 2 or xlo + 1)
  end
  if spec.yrange then
    out[#out + 1] = string.format("set yrange [%.10g:%.10g]", spec.yrange[1], spec.yrange[2])
  elseif lo == hi then  -- one value: gnuplot would warn of an empty range
    local pad = spec.logy and lo or math.max(math.abs(lo), 1)
    out[#out + 1] = string.format("set yrange [%.10g:%.10g]", spec.logy and lo / 2 or lo - pad,
                                  spec.logy and lo * 2 or lo + pad)
  end
  -- a log axis over more than four decades: powers of ten, where gnuplot's
  -- own labels would print every decimal of the smallest (0.00000010)
  if spec.logy and hi > 1e4 * lo then out[#out + 1] = "set format y '10^{%L}'" end
  if spec.logx and xhi > 1e4 * xlo then out[#out + 1] = "set format x '10^{%L}'" end
  if spec.zero then out[#out + 1] = "set xzeroaxis lt -1 lw 1" end
  out[#out + 1] = "set key " .. (spec.key or "outside right top") .. " box"
  out[#out + 1] = "set grid"
  local plots = {}
  for k, s in ipairs(spec.series) do
    local rows = {}
    for i = 1, #s.x do
      if drawable(spec, s, i) then
        rows[#rows + 1] = string.format("%.10g %.10g %.10g", s.x[i], s.y[i], s.err and s.err[i] or 0)
      end
    end
    if #rows > 0 then
      out[#out + 1] = string.format("$D%d << EOD", k)
      for _, r in ipairs(rows) do out[#out + 1] = r end
      out[#out + 1] = "EOD"
      local color = colour(s.color or k)
      local pt = s.pt or (s.filled and 7 or 6)
      local dt = s.dt and string.format(" dt %d", s.dt) or ""
      local style
      if s.lines then
        style = string.format("with lines lw 2 lc %s%s", color, dt)
      elseif s.err then
        style = string.format("with yerrorlines pt %d lc %s%s", pt, color, dt)
      else
        style = string.format("with linespoints pt %d lc %s%s", pt, color, dt)
      end
      local using = s.err and not s.lines and "1:2:3" or "1:2"
      plots[#plots + 1] = string.format("$D%d using %s %s title %s", k, using, style,
                                        quote(s.label or ""))
    end
  end
  if #plots == 0 then return nil end
  out[#out + 1] = "plot " .. table.concat(plots, ", \\\n     ")
  return table.concat(out, "\n") .. "\n"
end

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
  for _, s in ipairs(spec.series) do
    for i = 1, #s.y do if s.y[i] == s.y[i] then nonempty = true end end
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
  local specs, why = fig.make(pts, runs, store, out, notes)
  if specs == "drawn" then
    files[#files + 1] = out .. "/" .. fig.names[1] .. ".png"
    files[#files + 1] = out .. "/" .. fig.names[1] .. ".svg"
  elseif not specs then
    notes[#notes + 1] = table.concat(fig.names, ", ") .. ": skipped, " .. why
  else
    if specs.series then specs = {specs} end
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

-- Draws every figure of a set (or those in o.only) of a store or results
-- directory into o.out; returns the files written and the notes of those skipped.
local function draw_set(set, who, points_of, store, o)
  o = o or {}
  if type(store) == "string" then store = bagnold.open(store) end
  local out = o.out or (store.dir .. "/figures")
  local wanted = wanted_of(set, o.only, who)
  local runs = store:runs()
  if #runs == 0 then error(who .. ": " .. store.dir .. " holds no finished runs", 0) end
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
  local dir, out, only = nil, nil, {}
  local i = 1
  while i <= #args do
    local a = args[i]
    if a == "-o" then
      out = args[i + 1]
      if not out then error(who .. ": -o needs a directory", 0) end
      i = i + 1
    elseif a == "--help" or a == "-h" then
      io.write(usage, "\n\nDraws ", about, " from a results directory, as PNG and "
               .. "SVG (gnuplot),\ninto RESULTS/figures unless -o DIR is given. FIGURE names "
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
  local files, notes = set.all(dir, {out = out, only = only})
  for _, n in ipairs(notes) do io.stderr:write("note: ", n, "\n") end
  io.write(string.format("%d files written to %s\n", #files, out or (dir .. "/figures")))
  return files
end

-- A set of named figures: o = {who = "plot" (its errors begin so), command =
-- "bagnold plot" (its usage line), about = "the reference's figures" (its --help),
-- points = function(runs) (the points its figures get; bagnold.points.of)}.
function M.set(o)
  o = o or {}
  local who = o.who or "plot"
  local usage = "usage: " .. (o.command or "bagnold plot") .. " RESULTS [FIGURE ...] [-o DIR]"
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
