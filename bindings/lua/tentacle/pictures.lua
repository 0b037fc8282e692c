--[[
pictures.lua: the host's commands that look at a run (docs/pictures.md).

  tentacle render FRAME.vtu OUT.png [name=value ...]   one picture
  tentacle movie RUN_DIR [name=value ...]              every frame, encoded
  tentacle plot RUN_DIR|SWEEP_DIR [out=FILE.png|svg]   the series, gnuplot
  tentacle report RUN_DIR|SWEEP_DIR [out=FILE.html]    one page of it all

Each command is M.<name>(args) -> exit status (0 ok, 1 failed, 2 bad
arguments), messages on stderr. The library calls are M.caption(frame),
M.run_data(run_dir), M.frames(run_dir), M.camera(frame, opts) and
M.plot_data(dir).
]]
local tentacle = require "tentacle"
local series = require "tentacle.series"

local M = {}

local function say(cmd, fmt, ...)
  io.stderr:write("tentacle " .. cmd .. ": " .. string.format(fmt, ...) .. "\n")
end

local function q(s) return "'" .. tostring(s):gsub("'", "'\\''") .. "'" end

local function exists(path)
  local f = io.open(path, "r")
  if f then f:close() end
  return f ~= nil
end

local function dirname(path)
  local d = path:match("^(.*)/[^/]*$")
  if d == nil then return "." end
  return d == "" and "/" or d
end

-- the colourings, in --help and docs/run-directory.md order
M.colors = {"activity", "H", "K", "c1", "c2", "kappa", "cperp", "charge"}

--[[ the picture options a command line may give, with their kinds:
string, number, bool (0/1/true/false), center (x,y,z) ]]
local picture_options = {
  color = "string", view = "string", width = "number", height = "number", fill = "number",
  edges = "bool", min = "number", max = "number", zoom = "number", span = "number",
  center = "center", caption = "string", defects = "bool", directors = "bool",
  link = "number", spacing = "number", legend = "bool",
}

local function sorted_keys(t)
  local k = {}
  for n in pairs(t) do k[#k + 1] = n end
  table.sort(k)
  return k
end

--[[ parse name=value arguments against kinds (a table name -> kind);
-> table, or nil and a message ]]
local function parse(args, kinds)
  local o = {}
  for _, a in ipairs(args) do
    local n, v = a:match("^([^=]+)=(.*)$")
    if not n then return nil, string.format("argument '%s': expected name=value", a) end
    local kind = kinds[n]
    if not kind then
      return nil, string.format("unknown option '%s' (options: %s)", n,
                                table.concat(sorted_keys(kinds), ", "))
    end
    if kind == "number" then
      local x = tonumber(v)
      if not x then return nil, string.format("option '%s': number expected, got '%s'", n, v) end
      o[n] = x
    elseif kind == "bool" then
      if v == "1" or v == "true" then o[n] = true
      elseif v == "0" or v == "false" then o[n] = false
      else return nil, string.format("option '%s': 0 or 1 expected, got '%s'", n, v) end
    elseif kind == "center" then
      local x, y, z = v:match("^([^,]+),([^,]+),([^,]+)$")
      x, y, z = tonumber(x), tonumber(y), tonumber(z)
      if not (x and y and z) then
        return nil, string.format("option '%s': x,y,z expected, got '%s'", n, v)
      end
      o[n] = {x, y, z}
    else
      o[n] = v
    end
  end
  return o
end

-- the sweep a frame file is of (frame_00012000.vtu), or nil
local function frame_sweep(frame)
  return tonumber(frame:match("frame_(%d+)%.vtu$"))
end

--[[ M.caption_text{protocol =, sweep =, fraction =, tubes =, charge =} ->
"PROTOCOL  sweep S\nN+/N F  tubes T  total charge C", each part left out
when its value is missing ]]
function M.caption_text(t)
  local head = string.format("%s  sweep %s", t.protocol or "run", t.sweep or "?")
  local parts = {}
  if type(t.fraction) == "number" then parts[#parts + 1] = string.format("N+/N %.2f", t.fraction) end
  if type(t.tubes) == "number" then parts[#parts + 1] = "tubes " .. t.tubes end
  if type(t.charge) == "number" then
    parts[#parts + 1] = string.format("total charge %+g", t.charge)
  end
  if #parts == 0 then return head end
  return head .. "\n" .. table.concat(parts, "  ")
end

--[[ M.run_data(dir) -> {params =, rows =}: the run's params.json and
series.csv rows (empty without one), read once for many captions; nil
outside a run directory ]]
function M.run_data(dir)
  local params = exists(dir .. "/params.json") and tentacle.read_json(dir .. "/params.json")
  if not params then return nil end
  local rows = {}
  if exists(dir .. "/series.csv") then
    local ok, r = pcall(series.read, dir .. "/series.csv")
    if ok then rows = r end
  end
  return {params = params, rows = rows}
end

--[[ M.caption(frame [, run]) -> the caption of a run's frame: protocol and
sweep, N+/N, tubes and total charge from the run's series.csv row of that
sweep (the last row before it when there is none); nil for a frame
outside a run directory. run: M.run_data of its directory, when read. ]]
function M.caption(frame, run)
  run = run or M.run_data(dirname(dirname(frame)))
  if not run then return nil end
  local sweep = frame_sweep(frame)
  local row = {}
  for _, r in ipairs(run.rows) do
    if type(r.sweep) == "number" and (sweep == nil or r.sweep <= sweep) then row = r end
  end
  if sweep == nil then sweep = row.sweep end
  return M.caption_text{protocol = run.params.protocol, sweep = sweep, fraction = row.fraction,
                        tubes = row.tubes, charge = row.charge}
end

--[[ the options for tentacle.render_vtu from the command line's: a run's
frame gets its caption unless caption= is given (caption=none: none);
render_vtu marks the defects of a frame with charges unless defects=0.
run: M.run_data of the frame's run, when already read ]]
local function picture(frame, o, run)
  local r = {}
  for k, v in pairs(o) do r[k] = v end
  if r.caption == nil then r.caption = M.caption(frame, run)
  elseif r.caption == "none" then r.caption = nil end
  if r.caption then r.caption = r.caption:gsub("\\n", "\n") end
  if r.legend == nil then r.legend = (r.color or "activity") == "activity" end
  return r
end

--[[ tentacle render FRAME.vtu OUT.png [name=value ...] ]]
function M.render(args)
  if #args < 2 then
    say("render", "wrong number of arguments (FRAME.vtu OUT.png [name=value ...])")
    return 2
  end
  local o, err = parse({table.unpack(args, 3)}, picture_options)
  if not o then say("render", "%s", err) return 2 end
  local ok, done, msg = pcall(tentacle.render_vtu, args[1], args[2], picture(args[1], o))
  if not ok then
    -- a bad option value: "bad argument #3 to '?' (option 'width' must be ...)"
    say("render", "%s", tostring(done):match("%((.*)%)") or tostring(done))
    return 2
  end
  if not done then say("render", "%s", msg) return 1 end
  return 0
end

--[[ M.frames(run_dir) -> the run's surface frames (.vtu) in time order
(run.pvd's list, else frames/*.vtu sorted), or nil and a message ]]
function M.frames(dir)
  local list = {}
  local f = io.open(dir .. "/run.pvd", "r")
  if f then
    for file in f:read("a"):gmatch('file="([^"]+)"') do
      if file:match("%.vtu$") then list[#list + 1] = dir .. "/" .. file end
    end
    f:close()
  else
    local p = io.popen("ls " .. q(dir .. "/frames") .. " 2>/dev/null")
    for name in p:lines() do
      if name:match("%.vtu$") then list[#list + 1] = dir .. "/frames/" .. name end
    end
    p:close()
  end
  if #list == 0 then return nil, dir .. ": no frames (no run.pvd, no frames/*.vtu)" end
  return list
end

--[[ M.camera(frame, opts) -> opts with center and span fixed to the
frame's fitted camera (unless given), so that every picture drawn with
the result lines up with one drawn of that frame ]]
function M.camera(frame, o)
  local r = {}
  for k, v in pairs(o) do r[k] = v end
  if r.center == nil or r.span == nil then
    local c, span = tentacle.render_fit(frame, {view = o.view, width = o.width,
                                                height = o.height, fill = o.fill})
    if not c then return nil, span end
    r.center = r.center or c
    r.span = r.span or span
  end
  return r
end

local function which(prog)
  local p = io.popen("command -v " .. prog .. " 2>/dev/null")
  local path = p:read("l")
  p:close()
  return path
end

local movie_options = {
  out = "string", color = "string", view = "string", defects = "bool", directors = "bool",
  fps = "number", size = "number", zoom = "number", center = "center", span = "number",
  link = "number", caption = "bool",
}

--[[ tentacle movie RUN_DIR [out=FILE.mp4|.gif|DIR] [color=] [view=]
[defects=] [directors=] [fps=] [size=] ...: every frame of the run with
one camera (fitted to the last frame, where the tubes are longest),
encoded with ffmpeg; out=DIR, or no ffmpeg, leaves the PNG sequence ]]
function M.movie(args)
  local dir = args[1]
  if not dir then
    say("movie", "wrong number of arguments (RUN_DIR [name=value ...])")
    return 2
  end
  local o, err = parse({table.unpack(args, 2)}, movie_options)
  if not o then say("movie", "%s", err) return 2 end
  local frames, ferr = M.frames(dir)
  if not frames then say("movie", "%s", ferr) return 1 end
  local fps = o.fps or 8
  if not (fps >= 1 and fps <= 120) then say("movie", "fps %s outside [1, 120]", fps) return 2 end
  local size = o.size or 720
  if not (size >= 64 and size <= 4096 and size % 2 == 0) then
    say("movie", "size %s: an even number of pixels in [64, 4096] expected", size)
    return 2
  end
  local out = o.out or (dir .. "/movie.mp4")
  local kind = out:match("%.mp4$") and "mp4" or out:match("%.gif$") and "gif" or "dir"
  local ffmpeg = which("ffmpeg")
  local pngs = kind == "dir" and out or (out .. ".frames")
  os.execute("rm -rf " .. q(pngs) .. " && mkdir -p " .. q(pngs))
  local pic = {color = o.color or "activity", view = o.view or "side", width = size,
               height = size, zoom = o.zoom, center = o.center, span = o.span,
               directors = o.directors, link = o.link}
  local cam, cerr = M.camera(frames[#frames], pic)
  if not cam then say("movie", "%s", cerr) return 1 end
  local tty = tentacle.isatty()
  local run = M.run_data(dir)
  for i, frame in ipairs(frames) do
    local p = picture(frame, cam, run)
    if o.caption == false then p.caption = nil end
    if o.defects ~= nil then p.defects = o.defects end
    local ok, done, msg = pcall(tentacle.render_vtu, frame, string.format("%s/%06d.png", pngs, i), p)
    if not ok then say("movie", "%s", tostring(done):match("%((.*)%)") or tostring(done)) return 2 end
    if not done then say("movie", "%s", msg) return 1 end
    if tty then io.stderr:write(string.format("\rmovie: frame %d / %d", i, #frames)) end
  end
  if tty then io.stderr:write("\n") end
  local secs = #frames / fps
  if secs < 3 then
    local total = frame_sweep(frames[#frames])
    say("movie", "only %d frames (%.1f s at %d fps); for a smooth movie (10 s) run it with "
        .. "frame_every=%s", #frames, secs, fps,
        total and tostring(math.max(1, total // (10 * fps))) or "(total sweeps / 80)")
  end
  if kind == "dir" then
    io.stdout:write(string.format("%s: %d frames as PNG\n", pngs, #frames))
    return 0
  end
  local enc
  if kind == "mp4" then
    enc = string.format("-c:v libx264 -pix_fmt yuv420p -crf 20 %s", q(out))
  else
    enc = string.format('-vf "split[a][b];[a]palettegen[p];[b][p]paletteuse" %s', q(out))
  end
  local cmd = string.format("ffmpeg -loglevel error -y -framerate %d -i %s %s", fps,
                            q(pngs .. "/%06d.png"), enc)
  if not ffmpeg then
    say("movie", "ffmpeg not found (Debian package ffmpeg): the frames are in %s; encode with\n  %s",
        pngs, cmd)
    return 1
  end
  if not os.execute(cmd) then say("movie", "ffmpeg failed: %s", cmd) return 1 end
  os.execute("rm -rf " .. q(pngs))
  io.stdout:write(string.format("%s: %d frames, %d fps\n", out, #frames, fps))
  return 0
end

--[[ the panels of a plot: a title and the series columns drawn in it
(each panel drawn when one of its columns has a number) ]]
M.panels = {
  {title = "tubes", columns = {"tubes"}},
  {title = "N+/N", columns = {"fraction"}},
  {title = "apex charge (units of +1)", columns = {"apex_charge"}},
  {title = "energy (kT)", columns = {"e_bend", "e_par", "e_perp", "e_ll", "e_volume",
                                      "e_pressure", "e_total"}},
  {title = "acceptance", columns = {"acc_shift", "acc_rotate", "acc_flip"}},
}

local function mean_sd(xs)
  local n, s = #xs, 0
  for _, x in ipairs(xs) do s = s + x end
  local m = s / n
  if n < 2 then return m, 0 end
  local v = 0
  for _, x in ipairs(xs) do v = v + (x - m) ^ 2 end
  return m, math.sqrt(v / (n - 1))
end

--[[ M.plot_data(dir) -> {groups = {{name =, rows = {{sweep =, [col] =
{mean, sd, n}}, ...}}, ...}, stages = {{name =, sweep =}, ...}}: a run
directory's series.csv (one group, sd 0), or for a sweep directory
(sweep.json) each grid point's replicas (named by the axes with more
than one value) aligned by sweep: the mean and
the sample standard deviation over the replicas that have that row.
Stage boundaries: the last sweep sampled in each stage but the last. ]]
function M.plot_data(dir)
  local runs = {}
  local manifest = exists(dir .. "/sweep.json") and tentacle.read_json(dir .. "/sweep.json")
  if manifest then
    local order = {}
    -- a grid point is named by the axes that take more than one value
    local axes = {}
    for _, a in ipairs(manifest.spec and manifest.spec.axes or {}) do
      if #a.values > 1 then axes[#axes + 1] = a.name end
    end
    for _, t in ipairs(manifest.tasks or {}) do
      local keys = {}
      for _, k in ipairs(axes) do keys[#keys + 1] = k .. "=" .. tostring((t.params or {})[k]) end
      local g = #keys > 0 and table.concat(keys, " ") or "all"
      if not runs[g] then runs[g] = {} order[#order + 1] = g end
      local path = dir .. "/" .. t.name .. "/series.csv"
      if exists(path) then table.insert(runs[g], series.read(path)) end
    end
    runs.order = order
  else
    if not exists(dir .. "/series.csv") then
      return nil, dir .. ": no series.csv (not a run directory) and no sweep.json"
    end
    runs = {order = {"run"}, run = {series.read(dir .. "/series.csv")}}
  end
  local data = {groups = {}, stages = {}}
  local columns = {}
  for _, p in ipairs(M.panels) do
    for _, c in ipairs(p.columns) do columns[#columns + 1] = c end
  end
  for _, g in ipairs(runs.order) do
    local by, sweeps = {}, {}
    for _, rows in ipairs(runs[g]) do
      for _, r in ipairs(rows) do
        if type(r.sweep) == "number" then
          if not by[r.sweep] then by[r.sweep] = {} sweeps[#sweeps + 1] = r.sweep end
          table.insert(by[r.sweep], r)
        end
      end
    end
    table.sort(sweeps)
    local out = {}
    for _, sw in ipairs(sweeps) do
      local row = {sweep = sw}
      for _, c in ipairs(columns) do
        local xs = {}
        for _, r in ipairs(by[sw]) do
          if type(r[c]) == "number" then xs[#xs + 1] = r[c] end
        end
        if #xs > 0 then
          local m, sd = mean_sd(xs)
          row[c] = {m, sd, #xs}
        end
      end
      out[#out + 1] = row
    end
    data.groups[#data.groups + 1] = {name = g, rows = out, replicas = #runs[g]}
  end
  -- the stages from the first run's rows
  local first = runs[runs.order[1]] and runs[runs.order[1]][1] or {}
  for i = 2, #first do
    if first[i].stage ~= first[i - 1].stage then
      data.stages[#data.stages + 1] = {name = first[i].stage, sweep = first[i - 1].sweep}
    end
  end
  return data
end

--[[ tentacle plot RUN_DIR|SWEEP_DIR [out=FILE.png|svg]: one panel per
series (tubes, N+/N, apex charge, energy per term, acceptance) against
sweeps, stage boundaries dashed; a sweep directory draws each grid
point's mean with a band of one standard deviation over its replicas ]]
function M.plot(args)
  local dir = args[1]
  if not dir then say("plot", "wrong number of arguments (RUN_DIR|SWEEP_DIR [out=FILE])") return 2 end
  local o, err = parse({table.unpack(args, 2)}, {out = "string", width = "number", quiet = "bool"})
  if not o then say("plot", "%s", err) return 2 end
  local out = o.out or (dir .. "/plot.png")
  local term = out:match("%.svg$") and "svg" or out:match("%.png$") and "png"
  if not term then say("plot", "out=%s: a .png or .svg file expected", out) return 2 end
  local data, derr = M.plot_data(dir)
  if not data then say("plot", "%s", derr) return 1 end
  if not which("gnuplot") then say("plot", "gnuplot not found (Debian package gnuplot-nox)") return 1 end
  local work = out .. ".d"
  os.execute("rm -rf " .. q(work) .. " && mkdir -p " .. q(work))
  local shown = {}
  for _, p in ipairs(M.panels) do
    local cols = {}
    for _, c in ipairs(p.columns) do
      for _, g in ipairs(data.groups) do
        for _, r in ipairs(g.rows) do
          if r[c] and (c ~= "e_volume" and c ~= "e_pressure" or r[c][1] ~= 0) then
            cols[c] = true
          end
        end
      end
    end
    local list = {}
    for _, c in ipairs(p.columns) do if cols[c] then list[#list + 1] = c end end
    if #list > 0 then shown[#shown + 1] = {title = p.title, columns = list} end
  end
  if #shown == 0 then say("plot", "%s: no series to plot", dir) return 1 end
  -- one data file per group: sweep, then mean and sd of each column
  local all = {}
  for _, p in ipairs(shown) do for _, c in ipairs(p.columns) do all[#all + 1] = c end end
  for gi, g in ipairs(data.groups) do
    local f = assert(io.open(string.format("%s/g%d.dat", work, gi), "w"))
    for _, r in ipairs(g.rows) do
      local t = {string.format("%.17g", r.sweep)}
      for _, c in ipairs(all) do
        t[#t + 1] = r[c] and string.format("%.17g %.17g", r[c][1], r[c][2]) or "? ?"
      end
      f:write(table.concat(t, " "), "\n")
    end
    f:close()
  end
  local W = o.width or 900
  local gp = {}
  local function w(...) gp[#gp + 1] = string.format(...) end
  if term == "png" then
    w("set terminal pngcairo noenhanced size %d,%d font 'sans,10'", W, 220 * #shown + 40)
  else
    w("set terminal svg noenhanced size %d,%d font 'sans,10'", W, 220 * #shown + 40)
  end
  w("set output %s", q(out))
  w("set datafile missing '?'")
  w("set multiplot layout %d,1 title %s", #shown, q(dir:match("([^/]+)/*$") or dir))
  w("set key outside right top")
  w("set grid")
  w("set lmargin at screen 0.1")
  w("set rmargin at screen 0.78")
  w("set style fill transparent solid 0.2 noborder")
  for _, st in ipairs(data.stages) do
    w("set arrow from %.17g, graph 0 to %.17g, graph 1 nohead dt 2 lc rgb '#555555'", st.sweep,
      st.sweep)
  end
  for pi, p in ipairs(shown) do
    w("set ylabel %s", q(p.title))
    if pi == #shown then w("set xlabel 'sweep'") else w("unset xlabel") end
    local plots = {}
    for ci, c in ipairs(p.columns) do
      local k
      for j, a in ipairs(all) do if a == c then k = j end end
      local m, sd = 2 * k, 2 * k + 1
      for gi, g in ipairs(data.groups) do
        local file = string.format("'%s/g%d.dat'", work, gi)
        local name = #data.groups > 1 and (g.name .. " " .. c) or c
        local lc = (gi - 1) * #p.columns + ci
        if g.replicas > 1 then
          plots[#plots + 1] = string.format("%s using 1:($%d-$%d):($%d+$%d) with filledcurves " ..
                                            "lc %d notitle", file, m, sd, m, sd, lc)
        end
        plots[#plots + 1] = string.format("%s using 1:%d with lines lw 1.5 lc %d title %s", file,
                                          m, lc, q(name))
      end
    end
    w("plot %s", table.concat(plots, ", "))
  end
  w("unset multiplot")
  local script = work .. "/plot.gp"
  local f = assert(io.open(script, "w"))
  f:write(table.concat(gp, "\n"), "\n")
  f:close()
  if not os.execute("gnuplot " .. q(script)) then
    say("plot", "gnuplot failed on %s", script)
    return 1
  end
  os.execute("rm -rf " .. q(work))
  if not o.quiet then
    io.stdout:write(string.format("%s: %d panels, %d group(s)\n", out, #shown, #data.groups))
  end
  return 0
end

-- base64 of a string (RFC 4648, with padding)
local B64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/"
local function base64(data)
  local out = {}
  for i = 1, #data, 3 do
    local a, b, c = data:byte(i, i + 2)
    local n = a * 65536 + (b or 0) * 256 + (c or 0)
    local k = {n // 262144 % 64, n // 4096 % 64, n // 64 % 64, n % 64}
    out[#out + 1] = B64:sub(k[1] + 1, k[1] + 1) .. B64:sub(k[2] + 1, k[2] + 1) ..
                    (b and B64:sub(k[3] + 1, k[3] + 1) or "=") ..
                    (c and B64:sub(k[4] + 1, k[4] + 1) or "=")
  end
  return table.concat(out)
end
M.base64 = base64

local function slurp(path)
  local f = io.open(path, "rb")
  if not f then return nil end
  local d = f:read("a")
  f:close()
  return d
end

local function esc(s)
  return (tostring(s):gsub("&", "&amp;"):gsub("<", "&lt;"):gsub(">", "&gt;"):gsub('"', "&quot;"))
end

-- an <img> with the PNG or SVG file inlined (a data: URI), or nil
local function img(path, alt, cls)
  local d = slurp(path)
  if not d then return nil end
  local mime = path:match("%.svg$") and "image/svg+xml" or "image/png"
  return string.format('<img class="%s" alt="%s" src="data:%s;base64,%s">', cls or "pic", esc(alt),
                       mime, base64(d))
end

-- a number shown with 4 significant digits, its exact value in data-value
local function cell(key, v)
  if type(v) == "number" then
    local shown = math.type(v) == "integer" and tostring(v) or string.format("%.4g", v)
    return string.format('<td data-key="%s" data-value="%.17g">%s</td>', key, v, shown)
  end
  return string.format('<td data-key="%s" data-value="%s">%s</td>', key, esc(tostring(v)),
                       esc(tostring(v)))
end

local STYLE = [[
body { font-family: sans-serif; margin: 2em auto; max-width: 1100px; color: #222; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em; }
td, th { border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: right; }
th { background: #f0f0f0; }
td:first-child, th:first-child { text-align: left; }
img.pic { max-width: 48%; margin: 0.5%; border: 1px solid #ddd; }
img.plot { max-width: 100%; }
img.thumb { width: 220px; margin: 4px; border: 1px solid #ddd; }
.fig { display: inline-block; text-align: center; font-size: 0.85em; }
pre { background: #f7f7f7; padding: 0.5em; overflow-x: auto; font-size: 0.85em; }
]]

-- the rows of a CSV file as an HTML table (at most max rows), or nil
local function csv_table(path, max, id)
  local f = io.open(path, "r")
  if not f then return nil end
  local out, n, total = {string.format('<table id="%s">', id)}, 0, 0
  for line in f:lines() do
    local cells = {}
    for v in (line .. ","):gmatch("([^,]*),") do cells[#cells + 1] = esc(v) end
    if n == 0 then
      out[#out + 1] = "<tr><th>" .. table.concat(cells, "</th><th>") .. "</th></tr>"
    else
      total = total + 1
      if total <= max then out[#out + 1] = "<tr><td>" .. table.concat(cells, "</td><td>") .. "</td></tr>" end
    end
    n = n + 1
  end
  f:close()
  out[#out + 1] = "</table>"
  if total > max then
    out[#out + 1] = string.format("<p>%d of %d rows shown; all in %s.</p>", max, total,
                                  esc(path:match("[^/]+$")))
  end
  return table.concat(out, "\n")
end

-- the summary keys a report's table shows, in order
M.report_keys = {"protocol", "complete", "sweeps", "fraction", "tubes", "total_charge",
                 "e_total", "sweeps_per_second", "wall_seconds"}

local function summary_values(S)
  return {protocol = S.protocol, complete = S.complete, sweeps = S.sweeps,
          fraction = S.activity and S.activity.fraction, tubes = S.tubes and #S.tubes,
          total_charge = S.total_charge, e_total = S.energy and S.energy.total,
          sweeps_per_second = S.sweeps_per_second, wall_seconds = S.wall_seconds}
end

local function run_report(dir, H, work)
  local S = tentacle.read_json(dir .. "/summary.json")
  if not S then return nil, dir .. ": no summary.json (not a run directory, or not finished)" end
  local w = function(...) H[#H + 1] = string.format(...) end
  w("<h1>%s</h1>", esc((S.protocol or "run") .. ": " .. dir))
  w("<h2>Summary</h2>")
  w('<table id="summary">')
  local vals = summary_values(S)
  for _, k in ipairs(M.report_keys) do
    if vals[k] ~= nil then w("<tr><th>%s</th>%s</tr>", k, cell(k, vals[k])) end
  end
  w("</table>")
  w("<h2>Pictures</h2>")
  local frames = M.frames(dir)
  local figs = {}
  local fin = img(dir .. "/final.png", "final.png")
  if fin then figs[#figs + 1] = fin end
  if frames then
    local last = frames[#frames]
    local views = {{"side", "activity"}, {"top", "H"}}
    for i, v in ipairs(views) do
      local png = string.format("%s/view%d.png", work, i)
      local ok = tentacle.render_vtu(last, png, picture(last, {view = v[1], color = v[2],
                                                                width = 600, height = 600}))
      if ok then figs[#figs + 1] = img(png, v[1] .. " view, " .. v[2]) end
    end
  end
  for _, f in ipairs(figs) do w("%s", f) end
  if exists(dir .. "/movie.mp4") then
    w("<h2>Movie</h2>")
    w('<video id="movie" controls width="600" src="movie.mp4"></video>')
  end
  if M.plot({dir, "out=" .. work .. "/plot.png", "quiet=1"}) == 0 then
    w("<h2>Series</h2>")
    w("%s", img(work .. "/plot.png", "series against sweeps", "plot"))
  end
  if S.tubes then
    w("<h2>Tubes</h2>")
    w('<table id="tubes"><tr><th>tube</th><th>length (a0)</th><th>radius (a0)</th>' ..
      "<th>tip charge</th><th>base charge</th><th>vertices</th></tr>")
    for i, t in ipairs(S.tubes) do
      w("<tr><td>%d</td>%s%s%s%s%s</tr>", i, cell("length", t.length), cell("radius", t.radius),
        cell("tip_charge", t.tip_charge), cell("base_charge", t.base_charge),
        cell("vertices", t.vertices))
    end
    w("</table>")
  end
  local log = csv_table(dir .. "/events.csv", 300, "events")
  if log then
    w("<h2>Defect log (events.csv)</h2>")
    w("%s", log)
  end
  return S
end

local function sweep_report(dir, H, work)
  local w = function(...) H[#H + 1] = string.format(...) end
  local manifest = tentacle.read_json(dir .. "/sweep.json")
  w("<h1>sweep: %s</h1>", esc(dir))
  w("<p>protocol %s, %d tasks</p>", esc(manifest.protocol and manifest.protocol.name or "?"),
    #(manifest.tasks or {}))
  local agg = csv_table(dir .. "/aggregate.csv", 1000, "aggregate")
  if agg then w("<h2>Per grid point (aggregate.csv)</h2>\n%s", agg) end
  local res = csv_table(dir .. "/results.csv", 1000, "results")
  if res then w("<h2>Per task (results.csv)</h2>\n%s", res) end
  if M.plot({dir, "out=" .. work .. "/plot.png", "quiet=1"}) == 0 then
    w("<h2>Series: mean and one standard deviation over replicas</h2>")
    w("%s", img(work .. "/plot.png", "series against sweeps", "plot"))
  end
  w("<h2>Final pictures</h2>")
  for _, t in ipairs(manifest.tasks or {}) do
    local pic = img(dir .. "/" .. t.name .. "/final.png", t.name, "thumb")
    if pic then w('<div class="fig">%s<br>%s</div>', pic, esc(t.name)) end
  end
  return manifest
end

--[[ tentacle report RUN_DIR|SWEEP_DIR [out=FILE.html]: one HTML page
(default DIR/report.html) with every picture and plot inlined, so that
it opens from disk anywhere; a run's movie.mp4, when there, is linked
beside it ]]
function M.report(args)
  local dir = args[1]
  if not dir then say("report", "wrong number of arguments (RUN_DIR|SWEEP_DIR [out=FILE.html])") return 2 end
  local o, err = parse({table.unpack(args, 2)}, {out = "string"})
  if not o then say("report", "%s", err) return 2 end
  local out = o.out or (dir .. "/report.html")
  local work = out .. ".d"
  os.execute("rm -rf " .. q(work) .. " && mkdir -p " .. q(work))
  local H = {"<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
             "<title>tentacle report: " .. esc(dir) .. "</title>",
             "<style>" .. STYLE .. "</style></head><body>"}
  local ok, rerr
  if exists(dir .. "/sweep.json") then ok, rerr = sweep_report(dir, H, work)
  else ok, rerr = run_report(dir, H, work) end
  os.execute("rm -rf " .. q(work))
  if not ok then say("report", "%s", rerr) return 1 end
  H[#H + 1] = string.format("<p><small>tentacle %s</small></p></body></html>",
                            esc(tentacle.version or ""))
  local tmp = out .. ".tmp"
  local f = io.open(tmp, "w")
  if not f then say("report", "%s: cannot write", out) return 1 end
  f:write(table.concat(H, "\n"), "\n")
  f:close()
  local moved, merr = os.rename(tmp, out)
  if not moved then say("report", "%s: %s", out, merr) return 1 end
  io.stdout:write(out .. "\n")
  return 0
end

return M
