-- test_rundir.lua: the run directory of a hydra protocol (hydra.run):
-- params.json, series.csv (header, one row per sample, every column a
-- number where it should be), frames and run.pvd, summary.json,
-- final.png, checkpoint.tt. The run is made in this process (stock lua),
-- so the values the kernel holds at the end are dumped from Lua into a
-- sidecar of the final frame, and VTK's own reader (/usr/bin/python3
-- with vtk, when present) must find exactly them in the file; a second
-- run through the host writes ASCII frames, which VTK must read too.
local tspec = require "tentacle.spec"
local E = require "testenv"
local tentacle = require "tentacle"
local hydra = require "tentacle.run"

describe("rundir", function()
  it("writes the run directory of a hydra protocol", function()
    local dir = E.tmp .. "/rundir"
    os.execute("rm -rf '" .. dir .. "' '" .. dir .. "-ascii'")
    local path = E.src .. "/protocols/aster.lua"
    _G.arg = {[0] = path, "n=300", "equilibrate=40", "sweeps=160", "sample_every=20",
           "frame_every=50", "checkpoint_every=100", "quiet=1", "picture_size=200", "out=" .. dir}
    local sim, _, P = dofile(path)
    assert.are.equal(200, sim:sweeps(), "sweeps done")

    -- params.json: every parameter with value and unit, seed, version, file
    local rec = assert(tentacle.read_json(dir .. "/params.json"))
    assert.are.equal("aster", rec.protocol, "protocol") assert.are.equal(1, rec.seed, "seed")
    assert.are.equal(tentacle.version, rec.version, "version")
    assert.are.equal(path, rec.file, "protocol file")
    for _, name in ipairs{"n", "sweeps", "fraction", "kappa", "frame_every", "checkpoint_every",
                          "checkpoint_seconds", "stop_after", "quiet", "seed", "out"} do
      local p = rec.params[name]
      assert.is_truthy(p and p.value ~= nil and p.unit ~= nil and p.type and p.description,
        "params.json: " .. name .. " with value, unit, type, description")
    end
    for name, p in pairs(rec.params) do
      assert.are.equal(P[name], p.value, "params.json value of " .. name)
    end
    assert.are.equal("kT", rec.params.kappa.unit, "a unit")

    -- series.csv: header and a row per sample_every sweeps of each stage
    local rows = hydra.read_series(dir .. "/series.csv")
    assert.are.equal(2 + 8, #rows, "rows: 40/20 + 160/20")
    local header = tspec.read(dir .. "/series.csv"):match("^[^\n]*")
    assert.are.equal(table.concat(hydra.COLUMNS, ","), header, "header")
    for _, c in ipairs{"sweep", "e_bend", "e_par", "e_perp", "e_ll", "e_volume", "e_pressure",
                       "e_total", "nplus", "A", "acc_shift", "acc_rotate", "acc_flip", "area",
                       "volume", "tubes", "defects", "charge"} do
      for i, r in ipairs(rows) do
        assert.is_truthy(type(r[c]) == "number",
          string.format("row %d column %s is a number", i, c))
      end
    end
    for i, r in ipairs(rows) do
      assert.are.equal(20 * i, r.sweep, "sweep column")
      assert.are.equal(i <= 2 and "equilibrate" or "grow", r.stage, "stage column")
      assert.near(r.e_bend + r.e_par + r.e_perp + r.e_ll + r.e_volume + r.e_pressure, r.e_total,
        1e-9 * math.abs(r.e_total), "total = sum of the terms")
    end
    local last = rows[#rows]
    local e = sim:energy()
    assert.are.equal(e.total, last.e_total, "last row's energy is the final energy (17 digits)")
    assert.are.equal(sim:activity_info().nplus, last.nplus, "last row's N+")
    assert.are.equal(sim:area(), last.area, "last row's area")

    -- frames: the start, every 50 sweeps of a stage, each stage end; each
    -- frame's surface in part 0 and its defect points in part 1
    local want = {0, 40, 90, 140, 190, 200}
    local pvd = tspec.read(dir .. "/run.pvd")
    local listed = {}
    for t, p, f in pvd:gmatch('timestep="([%d.]+)"[^>]-part="(%d+)"[^>]-file="([^"]+)"') do
      listed[#listed + 1] = {tonumber(t), tonumber(p), f}
    end
    assert.are.equal(2 * #want, #listed, "frames listed")
    for i, sw in ipairs(want) do
      local name = string.format("frames/frame_%08d.vtu", sw)
      local vtp = string.format("frames/defects_%08d.vtp", sw)
      assert.are.same({sw, 0, name}, listed[2 * i - 1], "surface " .. i)
      assert.are.same({sw, 1, vtp}, listed[2 * i], "defects " .. i)
      assert.is_truthy(tspec.read(dir .. "/" .. name), name .. " exists")
      assert.is_truthy(tspec.read(dir .. "/" .. vtp):find('<VTKFile type="PolyData"', 1, true),
                       vtp .. " is PolyData")
    end
    -- the last frame's points: the charged defects the summary lists, then
    -- each tube's tip and base
    local last_vtp = tspec.read(dir .. "/frames/defects_00000200.vtp")
    local npts = tonumber(last_vtp:match('NumberOfPoints="(%d+)"'))
    local S = assert(tentacle.read_json(dir .. "/summary.json"))
    assert.are.equal(#S.defects + 2 * #S.tubes, npts, "points = defects + 2 x tubes")
    assert.is_truthy(tspec.read(dir .. "/frames/frame_00000200.vtu"):find('format="appended"', 1, true) or
         tspec.read(dir .. "/frames/frame_00000200.vtu"):find("AppendedData", 1,
           true), "binary frames")

    -- summary.json
    local sm = assert(tentacle.read_json(dir .. "/summary.json"))
    assert.are.equal(true, sm.complete, "complete")
    assert.are.equal(false, sm.interrupted, "not interrupted")
    assert.are.equal(200, sm.sweeps, "summary sweeps")
    for _, k in ipairs{"bend", "par", "perp", "ll", "volume", "pressure", "total"} do
      assert.are.equal(e[k], sm.energy[k], "summary energy " .. k)
    end
    local acc = sim:acceptance()
    assert.are.equal(acc.shift, sm.acceptance.shift, "summary acceptance")
    assert.is_truthy(sm.wall_seconds > 0 and sm.sweeps_per_second > 0, "timing")
    assert.is_truthy(type(sm.tubes) == "table" and type(sm.defects) == "table",
      "tubes and defects listed")
    local defects, tubes, charge = hydra.analyse(sim, P.c_perp)
    assert.are.equal(charge, sm.total_charge, "total charge")
    assert.are.equal(2, charge, "a closed surface carries +2")
    assert.are.equal(#defects, #(sm.defects[1] and sm.defects or {}), "defects in the summary")
    local qsum = 0
    for i, d in ipairs(sm.defects) do
      assert.are.equal(defects[i].charge, d.charge, "defect charge")
      assert.are.equal(3, #d.position, "defect position")
      qsum = qsum + d.charge
    end
    assert.are.equal(charge, qsum, "the charged defects carry the total")
    assert.are.equal(#tubes, #(sm.tubes[1] and sm.tubes or {}), "tubes in the summary")
    assert.are.equal(#tubes, last.tubes, "series tube count")
    assert.are.equal(#defects, last.defects, "series defect count")

    -- final.png and the checkpoint
    local rc, out = tspec.sh("/usr/bin/python3 '" .. E.src .. "/tests/png_stats.py' '" .. dir .. "/final.png'")
    assert.are.equal(0, rc, "final.png decodes\n" .. out)
    local w, h, ink, yellow, blue = out:match("(%d+) (%d+) ([%d.]+) ([%d.]+) ([%d.]+)")
    assert.are.equal(200, tonumber(w), "final.png width")
    assert.are.equal(200, tonumber(h), "final.png height")
    assert.is_truthy(tonumber(ink) > 0.1 and tonumber(ink) < 0.8,
      "the body covers a plausible part: " .. ink)
    assert.is_truthy(tonumber(yellow) > 0.005 and tonumber(blue) > 0.02,
      "both activity colours: " .. out)
    local fresh = tentacle.hydra{n = 300}
    fresh:set_terms{aniso = true, ll = true}
    fresh:activity{zone = fresh:tag("cap"), fraction = 0.5}
    assert.is_truthy(fresh:restore(dir .. "/checkpoint.tt"), "the final checkpoint loads")
    assert.are.equal(e.total, fresh:energy().total, "the checkpoint holds the final state")
    assert.are.equal(200, fresh:sweeps(), "the checkpoint's sweeps")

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
    dump(f, "point:activity_zone", 1, sim:values("member"), b01)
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
    rc, out = tspec.sh("'" .. tspec.host .. "' run '" .. path .. "' n=300 equilibrate=0 sweeps=40 " ..
                   "sample_every=20 frame_every=20 frame_format=ascii quiet=1 out=" .. dir .. "-ascii")
    assert.are.equal(0, rc, "ascii run\n" .. out)
    assert.is_truthy(tspec.read(dir .. "-ascii/frames/frame_00000040.vtu"):find('format="ascii"', 1, true),
      "ascii frame")

    if os.execute("/usr/bin/python3 -c 'import vtk' 2>/dev/null") then
      rc, out = tspec.sh("/usr/bin/python3 '" .. E.src .. "/tests/vtk_rundir.py' '" .. dir .. "' '" ..
                     dir .. "-ascii'")
      assert.are.equal(0, rc, "VTK reads the run's frames\n" .. out)
      assert.is_truthy(out:find("1 compared value by value", 1, true),
        "the final frame was compared\n" .. out)
      io.write(out)
    else
      print("skip: /usr/bin/python3 cannot import vtk (Debian python3-paraview or python3-vtk9)")
    end
  end)
end)
