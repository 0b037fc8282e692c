--[[
writers/frames.lua: the frames of a run (require "tentacle.writers.frames").

  frames(P) -> writer: frames/frame_<sweep>.vtu at the start, every
      P.frame_every sweeps of a stage and at each stage end, and run.pvd,
      the collection by sweep (rewritten after each frame); P.frame_format
      the encoding. With directors each frame also has
      frames/defects_<sweep>.vtp: the charged defects and the tubes' tips
      and bases as points (arrays charge, kind 0 defect, 1 tip, 2 base,
      and tube, the tube's number in that frame or 0), run.pvd's part 1.
      Its checkpoint entry "frames" lists the sweeps written, so a resumed
      run's collection names the frames before it (a finished run
      extended drops its stage-end frame when the longer schedule has
      none there).
]]
local tentacle = require "tentacle"
local analyse = require("tentacle.run").analyse

--[[ the points of a frame's defects and tubes as VTK PolyData (ASCII),
atomically: each point a vertex cell ]]
local function write_points(path, pts)
  local n = #pts
  local o = {'<?xml version="1.0"?>',
             '<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian">',
             "  <PolyData>",
             string.format('    <Piece NumberOfPoints="%d" NumberOfVerts="%d" NumberOfLines="0" ' ..
                           'NumberOfStrips="0" NumberOfPolys="0">', n, n),
             '      <PointData Scalars="charge">'}
  local function array(ty, name, ncomp, f)
    o[#o + 1] = string.format('        <DataArray type="%s" Name="%s"%s format="ascii">', ty, name,
                              ncomp > 1 and string.format(' NumberOfComponents="%d"', ncomp) or "")
    local t = {}
    for i, p in ipairs(pts) do t[i] = f(p) end
    o[#o + 1] = "          " .. table.concat(t, " ")
    o[#o + 1] = "        </DataArray>"
  end
  array("Float64", "charge", 1, function(p) return string.format("%.17g", p.charge) end)
  array("Int32", "kind", 1, function(p) return tostring(p.kind) end)
  array("Int32", "tube", 1, function(p) return tostring(p.tube) end)
  o[#o + 1] = "      </PointData>"
  o[#o + 1] = "      <Points>"
  array("Float64", "Points", 3, function(p)
    return string.format("%.17g %.17g %.17g", p.x[1], p.x[2], p.x[3])
  end)
  o[#o + 1] = "      </Points>"
  o[#o + 1] = "      <Verts>"
  local conn, offs = {}, {}
  for i = 1, n do conn[i], offs[i] = tostring(i - 1), tostring(i) end
  o[#o + 1] = '        <DataArray type="Int64" Name="connectivity" format="ascii">'
  o[#o + 1] = "          " .. table.concat(conn, " ")
  o[#o + 1] = "        </DataArray>"
  o[#o + 1] = '        <DataArray type="Int64" Name="offsets" format="ascii">'
  o[#o + 1] = "          " .. table.concat(offs, " ")
  o[#o + 1] = "        </DataArray>"
  o[#o + 1] = "      </Verts>"
  o[#o + 1] = "    </Piece>"
  o[#o + 1] = "  </PolyData>"
  o[#o + 1] = "</VTKFile>"
  local tmp = path .. ".tmp"
  local f, err = io.open(tmp, "w")
  if not f then return nil, err end
  local ok, werr = f:write(table.concat(o, "\n"), "\n")
  if ok then ok, werr = f:close() else f:close() end
  if not ok then os.remove(tmp) return nil, tmp .. ": " .. tostring(werr) end
  local moved, merr = os.rename(tmp, path)
  if not moved then return nil, merr end
  return true
end

--[[ the defects and tube ends of the sim now, as points; nil without
directors ]]
local function points(sim, c_ref)
  local defects, tubes = analyse(sim, c_ref)
  if not defects then return nil end
  local pts = {}
  for _, d in ipairs(defects) do pts[#pts + 1] = {x = d.x, charge = d.charge, kind = 0, tube = 0} end
  for i, t in ipairs(tubes) do
    pts[#pts + 1] = {x = t.tip, charge = t.tip_charge, kind = 1, tube = i}
    pts[#pts + 1] = {x = t.base, charge = t.base_charge, kind = 2, tube = i}
  end
  return pts
end

return function(P)
  local R, out
  local sweeps, names, times, parts = {}, {}, {}, {}
  local w = {key = "frames"}
  local function exists(path)
    local f = io.open(path, "r")
    if f then f:close() end
    return f ~= nil
  end

  local function list(sweep)
    names[#names + 1] = string.format("frames/frame_%08d.vtu", sweep)
    times[#times + 1] = sweep
    parts[#parts + 1] = 0
    local vtp = string.format("frames/defects_%08d.vtp", sweep)
    if exists(out .. "/" .. vtp) then
      names[#names + 1] = vtp
      times[#times + 1] = sweep
      parts[#parts + 1] = 1
    end
  end
  local function write_pvd()
    local ok, err = tentacle.write_pvd(out .. "/run.pvd", names, times, parts)
    if not ok then return R.fail(err) end
    return true
  end
  local function frame(s)
    if P.frame_every == 0 or R.failure then return not R.failure end
    local sw = s:sweeps()
    if sweeps[#sweeps] == sw then return true end
    local ok, err = s:write_vtu(out .. "/" .. string.format("frames/frame_%08d.vtu", sw),
                                {ascii = P.frame_format == "ascii"})
    if not ok then return R.fail(err) end
    local pts = points(s, R.c_ref)
    if pts then
      ok, err = write_points(out .. "/" .. string.format("frames/defects_%08d.vtp", sw), pts)
      if not ok then return R.fail(err) end
    end
    sweeps[#sweeps + 1] = sw
    list(sw)
    return write_pvd()
  end

  function w.open(run)
    R, out = run, run.out
    if P.frame_every > 0 then
      local ok, err = tentacle.mkdir(out .. "/frames")
      if not ok then error(out .. "/frames: " .. tostring(err), 0) end
    end
    for _, sw in ipairs(run.saved.frames or {}) do sweeps[#sweeps + 1] = sw end
    local from = run.extended_from
    if from and P.frame_every > 0 and from % P.frame_every ~= 0 and
       sweeps[#sweeps] == run.sim:sweeps() then
      -- a finished run extended: its stage-end frame is not one the longer
      -- run writes
      os.remove(out .. "/" .. string.format("frames/frame_%08d.vtu", sweeps[#sweeps]))
      os.remove(out .. "/" .. string.format("frames/defects_%08d.vtp", sweeps[#sweeps]))
      sweeps[#sweeps] = nil
    end
    for _, sw in ipairs(sweeps) do list(sw) end
    if run.resumed and (P.frame_every > 0 or #names > 0) then write_pvd() end
  end
  w.start = frame
  w.stage_end = frame
  if P.frame_every > 0 then w.every, w.fn = P.frame_every, frame end
  function w.state() return sweeps end
  function w.close(_, summary) summary.frames = #sweeps end
  return w
end
