-- test_rundir.lua: the run directory of a hydra protocol (hydra.run):
-- params.json, series.csv (header, one row per sample, every column a
-- number where it should be), frames and run.pvd, summary.json,
-- final.png, checkpoint.tt. The run is made in this process (stock lua),
-- so the values the kernel holds at the end are dumped from Lua into a
-- sidecar of the final frame, and VTK's own reader (/usr/bin/python3
-- with vtk, when present) must find exactly them in the file; a second
-- run through the host writes ASCII frames, which VTK must read too.
local T = require "check"
local tentacle = require "tentacle"
local hydra = require "tentacle.run"

local dir = T.tmp .. "/rundir"
os.execute("rm -rf '" .. dir .. "' '" .. dir .. "-ascii'")
local path = T.src .. "/protocols/aster.lua"
arg = {[0] = path, "n=300", "equilibrate=40", "sweeps=160", "sample_every=20",
       "frame_every=50", "checkpoint_every=100", "quiet=1", "picture_size=200", "out=" .. dir}
local sim, Z, P = dofile(path)
T.eq(sim:sweeps(), 200, "sweeps done")

-- params.json: every parameter with value and unit, seed, version, file
local rec = assert(tentacle.read_json(dir .. "/params.json"))
T.eq(rec.protocol, "aster", "protocol") T.eq(rec.seed, 1, "seed")
T.eq(rec.version, tentacle.version, "version") T.eq(rec.file, path, "protocol file")
for _, name in ipairs{"n", "sweeps", "fraction", "kappa", "frame_every", "checkpoint_every",
                      "checkpoint_seconds", "stop_after", "quiet", "seed", "out"} do
  local p = rec.params[name]
  T.ok(p and p.value ~= nil and p.unit ~= nil and p.type and p.description,
       "params.json: " .. name .. " with value, unit, type, description")
end
for name, p in pairs(rec.params) do
  T.eq(p.value, P[name], "params.json value of " .. name)
end
T.eq(rec.params.kappa.unit, "kT", "a unit")

-- series.csv: header and a row per sample_every sweeps of each stage
local rows = hydra.read_series(dir .. "/series.csv")
T.eq(#rows, 2 + 8, "rows: 40/20 + 160/20")
local header = T.read(dir .. "/series.csv"):match("^[^\n]*")
T.eq(header, table.concat(hydra.COLUMNS, ","), "header")
for _, c in ipairs{"sweep", "e_bend", "e_par", "e_perp", "e_ll", "e_volume", "e_pressure",
                   "e_total", "nplus", "A", "acc_shift", "acc_rotate", "acc_flip", "area",
                   "volume", "tubes", "defects", "charge"} do
  for i, r in ipairs(rows) do
    T.ok(type(r[c]) == "number", string.format("row %d column %s is a number", i, c))
  end
end
for i, r in ipairs(rows) do
  T.eq(r.sweep, 20 * i, "sweep column")
  T.eq(r.stage, i <= 2 and "equilibrate" or "grow", "stage column")
  T.near(r.e_total, r.e_bend + r.e_par + r.e_perp + r.e_ll + r.e_volume + r.e_pressure,
         1e-9 * math.abs(r.e_total), "total = sum of the terms")
end
local last = rows[#rows]
local e = sim:energy()
T.eq(last.e_total, e.total, "last row's energy is the final energy (17 digits)")
T.eq(last.nplus, sim:activity_info().nplus, "last row's N+")
T.eq(last.area, sim:area(), "last row's area")

-- frames: the start, every 50 sweeps of a stage, each stage end
local want = {0, 40, 90, 140, 190, 200}
local pvd = T.read(dir .. "/run.pvd")
local listed = {}
for t, f in pvd:gmatch('timestep="([%d.]+)"[^>]-file="([^"]+)"') do
  listed[#listed + 1] = {tonumber(t), f}
end
T.eq(#listed, #want, "frames listed")
for i, sw in ipairs(want) do
  local name = string.format("frames/frame_%08d.vtu", sw)
  T.eq(listed[i][1], sw, "timestep " .. i) T.eq(listed[i][2], name, "file " .. i)
  T.ok(T.read(dir .. "/" .. name), name .. " exists")
end
T.ok(T.read(dir .. "/frames/frame_00000200.vtu"):find('format="appended"', 1, true) or
     T.read(dir .. "/frames/frame_00000200.vtu"):find("AppendedData", 1, true), "binary frames")

-- summary.json
local sm = assert(tentacle.read_json(dir .. "/summary.json"))
T.eq(sm.complete, true, "complete") T.eq(sm.interrupted, false, "not interrupted")
T.eq(sm.sweeps, 200, "summary sweeps")
for _, k in ipairs{"bend", "par", "perp", "ll", "volume", "pressure", "total"} do
  T.eq(sm.energy[k], e[k], "summary energy " .. k)
end
local acc = sim:acceptance()
T.eq(sm.acceptance.shift, acc.shift, "summary acceptance")
T.ok(sm.wall_seconds > 0 and sm.sweeps_per_second > 0, "timing")
T.ok(type(sm.tubes) == "table" and type(sm.defects) == "table", "tubes and defects listed")
local defects, tubes, charge = hydra.analyse(sim, P.c_perp)
T.eq(sm.total_charge, charge, "total charge") T.eq(charge, 2, "a closed surface carries +2")
T.eq(#(sm.defects[1] and sm.defects or {}), #defects, "defects in the summary")
local qsum = 0
for i, d in ipairs(sm.defects) do
  T.eq(d.charge, defects[i].charge, "defect charge") T.eq(#d.position, 3, "defect position")
  qsum = qsum + d.charge
end
T.eq(qsum, charge, "the charged defects carry the total")
T.eq(#(sm.tubes[1] and sm.tubes or {}), #tubes, "tubes in the summary")
T.eq(last.tubes, #tubes, "series tube count") T.eq(last.defects, #defects, "series defect count")

-- final.png and the checkpoint
local rc, out = T.sh("/usr/bin/python3 '" .. T.src .. "/tests/png_stats.py' '" .. dir .. "/final.png'")
T.eq(rc, 0, "final.png decodes\n" .. out)
local w, h, ink, yellow, blue = out:match("(%d+) (%d+) ([%d.]+) ([%d.]+) ([%d.]+)")
T.eq(tonumber(w), 200, "final.png width") T.eq(tonumber(h), 200, "final.png height")
T.ok(tonumber(ink) > 0.1 and tonumber(ink) < 0.8, "the body covers a plausible part: " .. ink)
T.ok(tonumber(yellow) > 0.005 and tonumber(blue) > 0.02, "both activity colours: " .. out)
local fresh = tentacle.hydra{n = 300}
fresh:set_terms{aniso = true, ll = true}
fresh:activity{zone = fresh:tag("cap"), fraction = 0.5}
T.ok(fresh:restore(dir .. "/checkpoint.tt"), "the final checkpoint loads")
T.eq(fresh:energy().total, e.total, "the checkpoint holds the final state")
T.eq(fresh:sweeps(), 200, "the checkpoint's sweeps")

-- a sidecar for the final frame: what the kernel holds, from Lua
local function dump(f, name, ncomp, t, conv)
  local v = {}
  for i = 1, #t do v[i] = string.format("%.17g", conv and conv(t[i]) or t[i]) end
  f:write(string.format("%s %d %d\n%s\n", name, ncomp, #t, table.concat(v, " ")))
end
local nv, _, nf = sim:size()
local f = assert(io.open(dir .. "/frames/frame_00000200.vtu.txt", "w"))
f:write(string.format("points %d cells %d\n", nv, nf))
dump(f, "Points", 3, sim:positions())
dump(f, "connectivity", 3, sim:faces(), function(i) return i - 1 end)
local b01 = function(b) return b and 1 or 0 end
dump(f, "point:activity", 1, sim:values("active"), b01)
dump(f, "point:zone", 1, sim:values("label"))
dump(f, "point:pinned", 1, sim:values("pinned"), b01)
dump(f, "point:kappa", 1, sim:values("kappa"))
dump(f, "point:cperp", 1, sim:values("cperp"))
local cv = sim:curvatures()
for _, k in ipairs{"H", "K", "c1", "c2"} do dump(f, "point:" .. k, 1, cv[k]) end
dump(f, "point:director", 3, sim:directors())
dump(f, "point:normal", 3, sim:normals())
dump(f, "cell:charge", 1, (sim:charges()))
f:close()

-- the host's ASCII frames
rc, out = T.sh("'" .. T.host .. "' run '" .. path .. "' n=300 equilibrate=0 sweeps=40 " ..
               "sample_every=20 frame_every=20 frame_format=ascii quiet=1 out=" .. dir .. "-ascii")
T.eq(rc, 0, "ascii run\n" .. out)
T.ok(T.read(dir .. "-ascii/frames/frame_00000040.vtu"):find('format="ascii"', 1, true), "ascii frame")

if os.execute("/usr/bin/python3 -c 'import vtk' 2>/dev/null") then
  rc, out = T.sh("/usr/bin/python3 '" .. T.src .. "/tests/vtk_rundir.py' '" .. dir .. "' '" ..
                 dir .. "-ascii'")
  T.eq(rc, 0, "VTK reads the run's frames\n" .. out)
  T.ok(out:find("1 compared value by value", 1, true), "the final frame was compared\n" .. out)
  io.write(out)
else
  print("skip: /usr/bin/python3 cannot import vtk (Debian python3-vtk9)")
end
T.done("rundir")
