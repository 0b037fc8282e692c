-- test_rundir_safety.lua: regression cases of issue 16 for run
-- directories through the host: a failed write ends the run without loss
-- (4), the lock and overwrite=1 (5), checkpoints tied to their run (6),
-- and the smaller ones (7)
local tspec = require "tentacle.spec"
local E = require "testenv"
local tentacle = require "tentacle"

describe("rundir_safety", function()
  it("keeps run directories safe (issue 16 cases 4 to 7)", function()
    local H = "'" .. tspec.host .. "'"
    local proto = E.src .. "/protocols/"
    local tmp = E.tmp .. "/safety"
    os.execute("rm -rf '" .. tmp .. "' && mkdir -p '" .. tmp .. "'")

    -- background runs, killed at the end even when a check fails
    local background = {}
    local function start(cmd)
      local h = io.popen("exec " .. cmd .. " >/dev/null 2>&1 & echo $!")
      local pid = h:read("l")
      h:close()
      background[#background + 1] = pid
      return pid
    end
    local function wait_for(path)
      for _ = 1, 200 do
        if tspec.read(path) then return true end
        os.execute("sleep 0.05")
      end
      return false
    end
    local main  -- the checks below, run protected

    local function run(p, args, prefix)
      return tspec.sh((prefix or "") .. H .. " run '" .. proto .. p .. ".lua' " .. args)
    end

    function main()
    -- 4. a write that fails (here: the file size limit, which fails the
    -- write like a full disk does) ends the run with a message, exit 1, a
    -- summary saying so and a valid checkpoint; resumed, the run equals an
    -- uninterrupted one byte for byte (no row lost or spliced)
    local small = "n=200 equilibrate=0 sweeps=1200 sample_every=1 frame_every=0 " ..
                  "checkpoint_every=300 checkpoint_seconds=0 picture_size=32 quiet=1"
    local rc, out = run("aster", small .. " out=" .. tmp .. "/full")
    assert.are.equal(0, rc, "uninterrupted run\n" .. out)
    local full = tspec.read(tmp .. "/full/series.csv")
    assert.is_truthy(#full > 200 * 1024,
      "the series outgrows the limit below (" .. #full .. " bytes)")
    -- ulimit -f in KiB; SIGXFSZ ignored so the write returns EFBIG
    rc, out = run("aster", small .. " out=" .. tmp .. "/limited", "trap '' XFSZ; ulimit -f 200; ")
    assert.are.equal(1, rc, "a failed write is an error\n" .. out)
    assert.is_truthy(out:find("series.csv: write failed", 1, true),
      "the message names the file\n" .. out)
    assert.is_truthy(out:find("resume=" .. tmp .. "/limited", 1, true),
      "and says what to do\n" .. out)
    local sm = tentacle.read_json(tmp .. "/limited/summary.json")
    assert.is_truthy(sm and sm.complete == false and sm.failed:find("series.csv", 1, true),
      "summary: incomplete")
    assert.is_truthy(sm.last_checkpoint and sm.last_checkpoint > 0 and sm.last_checkpoint % 300 == 0,
      "summary: the last checkpoint")
    rc, out = run("aster", "resume=" .. tmp .. "/limited")
    assert.are.equal(0, rc, "resumed after the limit is gone\n" .. out)
    assert.is_truthy(tspec.read(tmp .. "/limited/series.csv") == full,
      "series.csv identical to the uninterrupted run")
    assert.is_truthy(tentacle.read_json(tmp .. "/limited/summary.json").complete,
      "complete after the resume")
    -- the writer itself, on a device that is always full
    local hydra = require "tentacle.run"
    assert.error_contains(function() hydra.series("/dev/full", {"a", "b"}) end,
      "/dev/full: flush failed")

    -- 5. the lock and overwrite=1
    local long = "nu=3 sweeps=100000000 checkpoint_every=0 checkpoint_seconds=0 frame_every=0 quiet=1"
    local dir = tmp .. "/locked"
    local pid = start(H .. " run '" .. proto .. "vesicle.lua' " .. long .. " out=" .. dir)
    assert.is_truthy(wait_for(dir .. "/checkpoint.tt"), "the long run checkpointed at its start")
    -- its last record before the end: the estimate's rate, after its first second
    local before
    for _ = 1, 200 do
      before = tspec.read(dir .. "/params.json")
      if before and before:find('"sweeps_per_second"', 1, true) then break end
      os.execute("sleep 0.05")
    end
    assert.is_truthy(before:find('"sweeps_per_second"', 1, true), "the long run's estimate")
    rc, out = run("vesicle", "nu=3 sweeps=10 quiet=1 overwrite=1 out=" .. dir)
    assert.are.equal(1, rc, "a second run is refused\n" .. out)
    assert.is_truthy(out:find("is in use by another run (pid " .. pid .. ")", 1, true),
      "names the pid\n" .. out)
    rc, out = run("vesicle", "resume=" .. dir)
    assert.is_truthy(rc == 1 and out:find("(pid " .. pid .. ")", 1, true),
      "a second resume is refused\n" .. out)
    assert.are.equal(before, tspec.read(dir .. "/params.json"),
      "the running run's params.json untouched")
    -- a kill -9 leaves no stale lock: the run resumes at once
    os.execute("kill -9 " .. pid)
    os.execute("sleep 0.2")
    rc, out = run("vesicle", "resume=" .. dir .. " stop_after=20")
    assert.are.equal(0, rc, "resume after kill -9\n" .. out)
    local rec = tentacle.read_json(dir .. "/params.json")
    assert.is_truthy(rec.resumed and #rec.resumed == 1, "params.json lists the resume")
    -- a fresh run into a directory holding a run
    local vdir = tmp .. "/ves"
    rc, out = run("vesicle", "nu=2 sweeps=40 frame_every=10 quiet=1 seed=3 out=" .. vdir)
    assert.are.equal(0, rc, "first run\n" .. out)
    local params1 = tspec.read(vdir .. "/params.json")
    rc, out = run("vesicle", "nu=2 sweeps=20 quiet=1 out=" .. vdir)
    assert.are.equal(1, rc, "a fresh run into it is refused\n" .. out)
    assert.is_truthy(out:find("holds another run", 1, true) and out:find("overwrite=1", 1, true) and
         not out:find("traceback", 1, true), "one line naming overwrite=1\n" .. out)
    assert.are.equal(params1, tspec.read(vdir .. "/params.json"), "the old run untouched")
    rc, out = run("vesicle", "nu=2 sweeps=10 quiet=1 resume=" .. vdir .. " overwrite=1")
    assert.is_truthy(rc == 1 and out:find("cannot be combined with resume", 1, true),
      "resume + overwrite\n" .. out)
    local notes = io.open(vdir .. "/notes.txt", "w") notes:write("mine\n") notes:close()
    assert.is_truthy(tspec.read(vdir .. "/frames/frame_00000040.vtu"),
      "the old run has a frame at 40")
    rc, out = run("vesicle", "nu=2 sweeps=20 frame_every=10 quiet=1 overwrite=1 out=" .. vdir)
    assert.are.equal(0, rc, "overwrite=1 runs\n" .. out)
    assert.are.equal(nil, tspec.read(vdir .. "/frames/frame_00000040.vtu"),
      "the old frames are gone, not mixed")
    assert.is_truthy(tspec.read(vdir .. "/frames/frame_00000020.vtu"), "the new frames are there")
    assert.are.equal("mine\n", tspec.read(vdir .. "/notes.txt"),
      "files that are no output are kept")
    assert.is_truthy(tspec.read(vdir .. "/run.pvd"):find("frame_00000020", 1, true) and
         not tspec.read(vdir .. "/run.pvd"):find("frame_00000040", 1,
           true), "run.pvd of the new run")

    -- 6. a checkpoint belongs to its run
    local a, b = tmp .. "/idA", tmp .. "/idB"
    rc = run("vesicle", "nu=2 sweeps=200 kappa=10 seed=1 quiet=1 stop_after=50 out=" .. a)
    assert.are.equal(0, rc, "run A")
    rc = run("vesicle", "nu=2 sweeps=200 kappa=20 seed=2 quiet=1 stop_after=50 out=" .. b)
    assert.are.equal(0, rc, "run B")
    os.execute("cp '" .. b .. "/checkpoint.tt' '" .. a .. "/checkpoint.tt'")
    rc, out = run("vesicle", "resume=" .. a)
    assert.are.equal(1, rc, "another run's checkpoint is refused\n" .. out)
    assert.is_truthy(out:find("belongs to another run", 1, true) and out:find("kappa 20 there, 10 here", 1, true)
         and out:find("seed 2 there, 1 here", 1, true), "the message names the difference\n" .. out)
    -- params.json values are range-checked on resume
    local pj = tspec.read(b .. "/params.json")
    local f = io.open(b .. "/params.json", "w")
    f:write((pj:gsub('("kappa": {[^}]-"value": )20', "%1-1.0")))
    f:close()
    rc, out = run("vesicle", "resume=" .. b)
    assert.are.equal(1, rc, "a negative kappa in params.json\n" .. out)
    assert.is_truthy(out:find("its params.json: parameter 'kappa' must be in [0, inf], got -1", 1, true), out)

    -- 7. the smaller ones
    local short = "n=200 equilibrate=0 sweeps=20 sample_every=10 frame_every=0 picture_size=32 quiet=1"
    for _, bad in ipairs{"kappa=1e308", "c_perp=1e308", "eps_ll=1e308"} do
      rc, out = run("aster", short .. " " .. bad .. " overwrite=1 out=" .. tmp .. "/huge")
      assert.are.equal(1, rc, bad .. " is refused\n" .. out)
      assert.is_truthy(out:find("is not finite", 1, true) and not out:find("traceback", 1, true),
        bad .. ": one line naming the cause\n" .. out)
    end
    rc, out = run("aster", short .. " sigma_phi=3.1415926535898 out=" .. tmp .. "/sphi")
    assert.are.equal(0, rc, "sigma_phi at the printed upper bound\n" .. out)
    rc, out = run("aster", "n=200 length_ratio=10 sweeps=10 equilibrate=0 out=" .. tmp .. "/lr")
    assert.are.equal(1, rc, "n=200 length_ratio=10")
    assert.is_truthy(out:find("leaves no vertex for the activity zone", 1, true) and
         out:find("give a larger n", 1, true), "a clear message\n" .. out)
    assert.is_truthy(tentacle.read_json(tmp .. "/sphi/summary.json").complete,
      "sigma_phi run complete")
    assert.is_truthy(tspec.read(tmp .. "/sphi/summary.json"):find('"tubes": [', 1, true),
      "tubes is a list")
    assert.is_truthy(tspec.read(tmp .. "/sphi/summary.json"):find('"defects": [', 1, true),
      "defects is a list")
    rc, out = run("calibrate", "sweeps=100 sample_every=30 measure=0.01 out=" .. tmp .. "/cal")
    assert.is_truthy(rc == 1 and out:find("parameter 'measure': 0.01 of 100 sweeps holds no sample", 1, true),
      "calibrate: a measured part without samples is refused (its mean was -nan)\n" .. out)
    -- a run killed before any periodic checkpoint can be resumed, and a
    -- directory without a checkpoint says to start over
    local kdir = tmp .. "/early"
    pid = start(H .. " run '" .. proto .. "aster.lua' n=200 sweeps=100000000 " ..
                "checkpoint_every=0 checkpoint_seconds=0 frame_every=0 quiet=1 out=" .. kdir)
    assert.is_truthy(wait_for(kdir .. "/checkpoint.tt"), "a checkpoint at the start")
    os.execute("kill -9 " .. pid)
    os.execute("sleep 0.2")
    rc, out = run("aster", "resume=" .. kdir .. " stop_after=1020")
    assert.are.equal(0, rc, "an early kill resumes\n" .. out)
    os.remove(kdir .. "/checkpoint.tt")
    rc, out = run("aster", "resume=" .. kdir)
    assert.is_truthy(rc == 1 and out:find("start it again with the same parameters and overwrite=1", 1, true), out)
    -- stock lua5.4: an interrupted run exits 130 like the host
    local lua = "lua5.4 '" .. proto .. "vesicle.lua' "
    rc = tspec.sh("cd '" .. tmp .. "' && (" .. lua .. long .. " overwrite=1 out=" .. tmp .. "/stock2 & " ..
              "c=$!; i=0; while [ ! -f '" .. tmp .. "/stock2/checkpoint.tt' ] && [ $i -lt 200 ]; " ..
              "do sleep 0.05; i=$((i+1)); done; " ..
              "sleep 0.2; kill -INT $c; wait $c)")
    assert.are.equal(130, rc, "stock lua: exit status 130")
    sm = tentacle.read_json(tmp .. "/stock2/summary.json")
    assert.is_truthy(sm and sm.interrupted, "stock lua: the interrupted run finished its outputs")

    end

    local ok, err = pcall(main)
    for _, pid in ipairs(background) do os.execute("kill -9 " .. pid .. " 2>/dev/null") end
    if not ok then error(err, 0) end
  end)
end)
