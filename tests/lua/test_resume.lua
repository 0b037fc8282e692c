-- test_resume.lua: checkpoints and resume through the host. A run of S1 +
-- S2 sweeps equals, bit for bit (every section of the final checkpoint
-- but the host's blob: mesh, parameters, directors, activity, generator,
-- counters) and row for row (series.csv and the observables' logs
-- events.csv, defects.csv, tubes.csv byte for byte), the same run
-- stopped part-way (stop_after, in either stage; also with threads=2),
-- interrupted by SIGTERM, or killed with SIGKILL (twice) and resumed with
-- resume=DIR. Corrupted
-- and truncated checkpoints are refused with the kernel's message and exit
-- status 1, never a crash; resume rejects parameters that would change
-- the run; resuming a finished run changes nothing.
local tspec = require "tentacle.spec"
local E = require "testenv"

describe("resume", function()
  it("resumes from checkpoints through the host bit for bit", function()
    local H = "'" .. tspec.host .. "'"
    local proto = "'" .. E.src .. "/protocols/aster.lua'"
    local tmp = E.tmp .. "/resume"
    os.execute("rm -rf '" .. tmp .. "' && mkdir -p '" .. tmp .. "'")

    -- the state sections of a checkpoint (everything but XTRA), and the blob
    local function state(path)
      local d = tspec.read(path)
      assert.is_truthy(d and #d > 40, path .. " exists")
      local nsect = string.unpack("=I4", d, 17)
      local p, parts, blob = 41, {}, nil
      for _ = 1, nsect do
        local tag, es, n = string.unpack("=c4I4I8", d, p)
        local bytes = es * n
        if tag == "XTRA" then blob = d:sub(p + 16, p + 15 + bytes)
        else parts[#parts + 1] = d:sub(p, p + 15 + bytes) end
        p = p + 16 + bytes + (8 - bytes % 8) % 8
      end
      assert.are.equal(#d + 1, p, path .. ": sections cover the file")
      return table.concat(parts), blob
    end

    local function same_run(a, b, what)
      local sa, sb = state(a .. "/checkpoint.tt"), state(b .. "/checkpoint.tt")
      assert.is_truthy(#sa > 1000, "state sections")
      assert.is_truthy(sa == sb, what .. ": final state bit-identical")
      assert.are.equal(tspec.read(a .. "/series.csv"), tspec.read(b .. "/series.csv"),
        what .. ": series.csv identical")
      for _, log in ipairs{"events", "defects", "tubes"} do
        assert.are.equal(tspec.read(a .. "/" .. log .. ".csv"),
          tspec.read(b .. "/" .. log .. ".csv"), what .. ": " .. log .. ".csv identical")
      end
      assert.are.equal(tspec.read(a .. "/run.pvd"), tspec.read(b .. "/run.pvd"),
        what .. ": run.pvd identical")
      local sm = require("tentacle").read_json(b .. "/summary.json")
      assert.is_truthy(sm and sm.complete, what .. ": summary says complete")
    end

    local function run(args, out, prefix)
      return tspec.sh((prefix or "") .. H .. " run " .. proto .. " " .. args .. " out=" .. out)
    end

    -- 1. stop_after in the production stage and in the equilibration stage
    local small = "n=200 equilibrate=50 sweeps=450 sample_every=10 frame_every=100 " ..
                  "checkpoint_every=60 quiet=1 picture_size=64"
    local rc, out = run(small, tmp .. "/full")
    assert.are.equal(0, rc, "full run\n" .. out)
    for _, S in ipairs{250, 30} do
      local dir = tmp .. "/stop" .. S
      rc, out = run(small .. " stop_after=" .. S, dir)
      assert.are.equal(0, rc, "stopped run\n" .. out)
      local sm = require("tentacle").read_json(dir .. "/summary.json")
      assert.is_truthy(sm.stopped and not sm.complete and sm.sweeps == S, "stopped at " .. S)
      local _, blob = state(dir .. "/checkpoint.tt")
      assert.is_truthy(blob:find("rows " .. (S // 10) .. "\n", 1, true),
        "the blob counts the series rows\n" .. blob)
      rc, out = tspec.sh(H .. " run " .. proto .. " resume=" .. dir .. " quiet=1")
      assert.are.equal(0, rc, "resumed run\n" .. out)
      same_run(tmp .. "/full", dir, "stop_after=" .. S .. " + resume")
      assert.are.equal(tspec.read(tmp .. "/full/frames/frame_00000500.vtu"),
        tspec.read(dir .. "/frames/frame_00000500.vtu"), "final frames byte-identical")
      local rec = require("tentacle").read_json(dir .. "/params.json")
      assert.is_truthy(rec.resumed and #rec.resumed == 1 and rec.resume == dir,
        "params.json records the resume")
    end

    -- the same with split sweeps (threads=2): the second thread's generator is
    -- seeded from the sim's every sweep, so the checkpoint holds all there is
    rc, out = run(small .. " threads=2", tmp .. "/full2")
    assert.are.equal(0, rc, "full run, two threads\n" .. out)
    assert.is_truthy(state(tmp .. "/full2/checkpoint.tt") ~= state(tmp .. "/full/checkpoint.tt"),
      "two threads: another chain")
    rc, out = run(small .. " threads=2 stop_after=250", tmp .. "/stop2")
    assert.are.equal(0, rc, "stopped run, two threads\n" .. out)
    rc, out = tspec.sh(H .. " run " .. proto .. " resume=" .. tmp .. "/stop2 quiet=1")
    assert.are.equal(0, rc, "resumed run, two threads\n" .. out)
    same_run(tmp .. "/full2", tmp .. "/stop2", "threads=2: stop_after=250 + resume")

    -- resuming a finished run changes nothing
    local before = tspec.read(tmp .. "/stop250/series.csv")
    rc, out = tspec.sh(H .. " run " .. proto .. " resume=" .. tmp .. "/stop250")
    assert.is_truthy(rc == 0 and out:find("already complete", 1, true), "finished run\n" .. out)
    assert.are.equal(before, tspec.read(tmp .. "/stop250/series.csv"), "nothing rewritten")

    -- 2. SIGTERM and SIGKILL part-way through a longer run
    local long = "n=200 equilibrate=50 sweeps=8000 sample_every=50 checkpoint_every=200 " ..
                 "frame_every=2000 quiet=1 picture_size=64"
    local clock = require("tentacle").clock
    local t0 = clock()
    rc, out = run(long, tmp .. "/long")
    assert.are.equal(0, rc, "long run\n" .. out)
    -- the signals come at fractions of the run's own duration, so they land
    -- part-way through on a fast machine as on a slow one (a checkpoint is due
    -- every 2.5% of it)
    local dur = clock() - t0
    local function at(f) return string.format("%.2f", math.max(0.1, f * dur)) end
    -- --foreground: timeout signals the run once (without it, the process group
    -- again: a second signal, which kills at once by design)
    rc, out = run(long, tmp .. "/term",
      "timeout --foreground --preserve-status -s TERM " .. at(0.4) .. " ")
    assert.are.equal(130, rc, "SIGTERM: exit 130\n" .. out)
    local sm = require("tentacle").read_json(tmp .. "/term/summary.json")
    assert.is_truthy(sm.interrupted and not sm.complete and sm.sweeps < 8050, "interrupted summary")
    rc, out = tspec.sh(H .. " run " .. proto .. " resume=" .. tmp .. "/term quiet=1")
    assert.are.equal(0, rc, "resume after SIGTERM\n" .. out)
    same_run(tmp .. "/long", tmp .. "/term", "SIGTERM + resume")

    rc, out = run(long, tmp .. "/kill", "timeout -s KILL " .. at(0.35) .. " ")
    assert.are.equal(137, rc, "killed\n" .. out)
    assert.is_truthy(tspec.read(tmp .. "/kill/checkpoint.tt"), "a checkpoint survived kill -9")
    assert.are.equal(nil, tspec.read(tmp .. "/kill/summary.json"), "no summary after kill -9")
    -- the second time with checkpoints on the clock too (a runtime parameter):
    -- the last one before the kill is then at an arbitrary sweep
    rc, out = tspec.sh("timeout -s KILL " .. at(0.35) .. " " .. H .. " run " .. proto .. " resume=" .. tmp ..
                   "/kill quiet=1 checkpoint_seconds=0.05")
    assert.is_truthy(rc == 137 or rc == 0, "resumed, killed again\n" .. out)
    rc, out = tspec.sh(H .. " run " .. proto .. " resume=" .. tmp .. "/kill quiet=1")
    assert.are.equal(0, rc, "resume after kill -9\n" .. out)
    same_run(tmp .. "/long", tmp .. "/kill", "kill -9 (twice) + resume")

    -- 3. damaged checkpoints: refused by name, exit 1, files left as they were
    local good = tspec.read(tmp .. "/stop30/checkpoint.tt")
    local dmg = tmp .. "/damaged"
    local function damaged(bytes, what)
      os.execute("rm -rf '" .. dmg .. "' && mkdir -p '" .. dmg .. "'")
      rc, out = run(small .. " stop_after=30", dmg)
      assert.are.equal(0, rc, "stopped run for damage\n" .. out)
      local f = assert(io.open(dmg .. "/checkpoint.tt", "wb")) f:write(bytes) f:close()
      local series = tspec.read(dmg .. "/series.csv")
      rc, out = tspec.sh(H .. " run " .. proto .. " resume=" .. dmg)
      assert.are.equal(1, rc, what .. ": exit status 1 (not a crash)\n" .. out)
      assert.is_truthy(out:find("cannot resume: ", 1, true) and out:find("corrupt checkpoint", 1, true),
        what .. ": the message says so\n" .. out)
      assert.are.equal(series, tspec.read(dmg .. "/series.csv"), what .. ": series.csv untouched")
      return out
    end
    local stopped = tspec.read(tmp .. "/stop30/checkpoint.tt")
    assert.is_truthy(stopped == good, "copy")
    -- run once to get this directory's own checkpoint, then damage it
    os.execute("rm -rf '" .. dmg .. "'")
    run(small .. " stop_after=30", dmg)
    good = tspec.read(dmg .. "/checkpoint.tt")
    math.randomseed(5)
    local offsets = {0, 8, 39, 40, 41, #good // 2, #good - 1}
    for _ = 1, 3 do offsets[#offsets + 1] = math.random(41, #good - 1) end
    for _, n in ipairs(offsets) do
      damaged(good:sub(1, n), "truncated at " .. n)
    end
    for _, pos in ipairs{1, 13, 30, 38, 60, #good // 3, #good - 5, math.random(41, #good)} do
      local b = good:byte(pos)
      local bad = good:sub(1, pos - 1) .. string.char(b ~ 0x10) .. good:sub(pos + 1)
      damaged(bad, "byte " .. pos .. " flipped")
    end
    out = damaged(good:sub(1, #good - 100), "truncated payload")
    assert.is_truthy(out:find("truncated", 1, true), "a truncation is named\n" .. out)
    out = damaged(good:sub(1, 100) .. string.char(good:byte(101) ~ 1) .. good:sub(102), "flipped")
    assert.is_truthy(out:find("checksum", 1, true), "a bad checksum is named\n" .. out)
    -- the intact file resumes
    local f = assert(io.open(dmg .. "/checkpoint.tt", "wb")) f:write(good) f:close()
    rc, out = tspec.sh(H .. " run " .. proto .. " resume=" .. dmg .. " quiet=1")
    assert.are.equal(0, rc, "the intact checkpoint resumes after failed attempts\n" .. out)
    same_run(tmp .. "/full", dmg, "resume after refused attempts")

    -- 3b. a calibration point (fraction_mean: the mean of the measured part of
    -- the whole series.csv, written into summary.json) resumes exactly: the
    -- stopped run's summary, after the resume, holds the uninterrupted value
    local cal = E.src .. "/protocols/calibrate.lua"
    local cargs = "n=200 sweeps=200 sample_every=10 fraction=0.8"
    rc, out = tspec.sh(H .. " run '" .. cal .. "' " .. cargs .. " out=" .. tmp .. "/cal-full")
    assert.are.equal(0, rc, "calibration\n" .. out)
    rc, out = tspec.sh(H .. " run '" .. cal .. "' " .. cargs .. " stop_after=120 out=" .. tmp .. "/cal-part")
    assert.are.equal(0, rc, "stopped calibration\n" .. out)
    rc, out = tspec.sh(H .. " run '" .. cal .. "' resume=" .. tmp .. "/cal-part")
    assert.are.equal(0, rc, "resumed calibration\n" .. out)
    same_run(tmp .. "/cal-full", tmp .. "/cal-part", "calibration point")
    local sf = assert(require("tentacle").read_json(tmp .. "/cal-full/summary.json"))
    local sp = assert(require("tentacle").read_json(tmp .. "/cal-part/summary.json"))
    assert.are.equal(10, sp.fraction_samples, "the measured half: 10 samples")
    assert.are.equal(string.pack("d", sf.fraction_mean), string.pack("d", sp.fraction_mean),
      "fraction_mean after the resume")

    -- 4. what resume refuses
    rc, out = tspec.sh(H .. " run " .. proto .. " resume=" .. tmp .. "/full n=300")
    assert.is_truthy(rc == 1 and out:find("parameter 'n' cannot be given with resume=DIR", 1, true) and
         out:find("(only checkpoint_seconds, stop_after, force, quiet may be given)", 1,
           true), "a parameter with resume\n" .. out)
    rc, out = tspec.sh(H .. " run " .. proto .. " resume=" .. tmp .. "/nowhere")
    assert.is_truthy(rc == 1 and out:find("cannot resume from '" .. tmp .. "/nowhere'", 1, true),
      "no run there\n" .. out)
    rc, out = tspec.sh(H .. " run '" .. E.src .. "/protocols/ring.lua' resume=" .. tmp .. "/full")
    assert.is_truthy(rc == 1 and out:find("of protocol 'aster', not 'ring'", 1, true),
      "another protocol\n" .. out)
    os.execute("rm -f '" .. tmp .. "/stop250/checkpoint.tt'")
    rc, out = tspec.sh(H .. " run " .. proto .. " resume=" .. tmp .. "/stop250")
    assert.is_truthy(rc == 1 and out:find("checkpoint.tt does not exist", 1, true),
      "no checkpoint\n" .. out)
  end)
end)
