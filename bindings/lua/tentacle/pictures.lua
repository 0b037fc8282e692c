--[[
pictures.lua: the host's commands that look at a run (docs/pictures.md).

  tentacle render FRAME.vtu OUT.png [name=value ...]   one picture
  tentacle movie RUN_DIR [name=value ...]              every frame, encoded
  tentacle plot RUN_DIR|SWEEP_DIR [out=FILE.png|svg]   the series, gnuplot

Each command is M.<name>(args) -> exit status (0 ok, 1 failed, 2 bad
arguments), messages on stderr. The library calls are M.caption(frame),
M.frames(run_dir), M.camera(frame, opts) and M.series_plot(...).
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

--[[ M.caption(frame) -> the caption of a run's frame: protocol and sweep,
N+/N, tubes and total charge from the run's series.csv row of that sweep
(the last row before it when there is none); nil for a frame outside a
run directory. ]]
function M.caption(frame)
  local dir = dirname(dirname(frame))
  local params = exists(dir .. "/params.json") and tentacle.read_json(dir .. "/params.json")
  if not params then return nil end
  local sweep = frame_sweep(frame)
  local row
  if exists(dir .. "/series.csv") then
    local ok, rows = pcall(series.read, dir .. "/series.csv")
    for _, r in ipairs(ok and rows or {}) do
      if type(r.sweep) == "number" and (sweep == nil or r.sweep <= sweep) then row = r end
    end
    if sweep == nil and row then sweep = row.sweep end
  end
  local head = string.format("%s  sweep %s", params.protocol or "run", sweep or "?")
  local parts = {}
  if row and type(row.fraction) == "number" then
    parts[#parts + 1] = string.format("N+/N %.2f", row.fraction)
  end
  if row and type(row.tubes) == "number" then parts[#parts + 1] = "tubes " .. row.tubes end
  if row and type(row.charge) == "number" then
    parts[#parts + 1] = string.format("total charge %+g", row.charge)
  end
  if #parts == 0 then return head end
  return head .. "\n" .. table.concat(parts, "  ")
end

-- whether a frame carries directors and charges (the first bytes' names)
local function frame_has(frame, name)
  local f = io.open(frame, "rb")
  if not f then return false end
  local head = f:read(4096) or ""
  f:close()
  return head:find('Name="' .. name .. '"', 1, true) ~= nil
end

--[[ the options for tentacle.render_vtu from the command line's: a run's
frame gets its caption unless caption= is given (caption=none: none),
markers when it has charges unless defects=0 ]]
local function picture(frame, o)
  local r = {}
  for k, v in pairs(o) do r[k] = v end
  if r.caption == nil then r.caption = M.caption(frame)
  elseif r.caption == "none" then r.caption = nil end
  if r.caption then r.caption = r.caption:gsub("\\n", "\n") end
  if r.defects == nil then r.defects = frame_has(frame, "charge") end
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

--[[ M.frames(run_dir) -> the run's frame files in time order (run.pvd's
list, else frames/*.vtu sorted), or nil and a message ]]
function M.frames(dir)
  local list = {}
  local f = io.open(dir .. "/run.pvd", "r")
  if f then
    for file in f:read("a"):gmatch('file="([^"]+)"') do list[#list + 1] = dir .. "/" .. file end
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
  for i, frame in ipairs(frames) do
    local p = picture(frame, cam)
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

return M
