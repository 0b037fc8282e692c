-- test_sweep.lua: tentacle sweep on tiny runs (vesicle, nu = 4: 162
-- vertices). Grid expansion (lists, ranges, seeds), the parameter check
-- before anything starts, the manifest and each task's params.json, merge
-- and aggregate (means, sd, sem against a recomputation from the tasks'
-- summary.json), skipping complete tasks, refusing a changed spec,
-- rerunning a failed task (identical to its first run), engine=parallel
-- against engine=serial (identical results), and a parallel sweep killed
-- with SIGKILL (every process, mid-run) then rerun: every task's final
-- state, series and frames identical to the uninterrupted sweep's.
local tspec = require "tentacle.spec"
local E = require "testenv"
local tentacle = require "tentacle"

describe("sweep", function()
  it("runs tentacle sweep on tiny runs: grid, replicas, merge, resume", function()
    local H = "'" .. tspec.host .. "'"
    local ves = "'" .. E.src .. "/protocols/vesicle.lua'"
    local tmp = E.tmp .. "/sweep"
    os.execute("rm -rf '" .. tmp .. "' && mkdir -p '" .. tmp .. "'")

    local function sweep(args) return tspec.sh(H .. " sweep " .. args) end

    -- a CSV file as {header = {...}, rows = {{name = text}}}
    local function read_csv(path)
      local text = tspec.read(path)
      assert.is_truthy(text, path .. " written")
      local header, rows = nil, {}
      for line in text:gmatch("([^\n]*)\n") do
        local f = {}
        for v in (line .. ","):gmatch("([^,]*),") do f[#f + 1] = v end
        if not header then header = f
        else
          local r = {}
          for i, c in ipairs(header) do r[c] = f[i] end
          rows[#rows + 1] = r
        end
      end
      return {header = header, rows = rows}
    end

    local state = E.checkpoint_state  -- the state sections of a checkpoint

    -- 1. grid expansion (dry run: nothing written)
    local rc, out = sweep("'" .. E.src .. "/protocols/calibrate.lua' fraction=0.1:0.9:0.1 " ..
                          "seeds=1-5 dry=1 out=" .. tmp .. "/dry")
    assert.are.equal(0, rc, "dry run\n" .. out)
    assert.is_truthy(out:find("45 tasks of calibrate", 1, true), "9 fractions x 5 seeds\n" .. out)
    for k = 1, 9 do
      assert.is_truthy(out:find(string.format("fraction=0.%d seed=5", k), 1, true),
        "fraction 0." .. k .. " listed")
    end
    assert.is_truthy(out:find(" 44  44_fraction-0.9_seed-5 ", 1, true),
      "last task: the last fraction, seed 5\n" .. out)
    assert.is_truthy(not out:find("fraction=1", 1, true) and not out:find("fraction=0.30000", 1, true),
      "range values are the decimal steps")
    assert.are.equal(nil, tspec.read(tmp .. "/dry/sweep.json"), "dry run writes nothing")
    rc, out = sweep(ves .. " nu=3:5:1 kappa=1:2:0.5 seeds=2,7 dry=1 out=" .. tmp .. "/dry")
    assert.are.equal(0, rc, "integer and float ranges\n" .. out)
    assert.is_truthy(out:find("18 tasks", 1, true), "3 x 3 x 2 tasks")
    assert.is_truthy(out:find("  0  00_nu-3_kappa-1_seed-2  nu=3 kappa=1 seed=2", 1, true),
      "first task\n" .. out)
    assert.is_truthy(out:find("17_nu-5_kappa-2_seed-7  nu=5 kappa=2 seed=7", 1, true),
      "last task\n" .. out)
    assert.is_truthy(out:find("kappa=1.5 seed=7", 1, true), "kappa 1.5")

    -- 2. every task is checked before anything starts; the offender is named
    rc, out = sweep(ves .. " kappa=5,-1 nu=4 seeds=1-2 out=" .. tmp .. "/bad")
    assert.are.equal(1, rc, "a bad value\n" .. out)
    assert.is_truthy(out:find("task 2 (kappa=-1 nu=4 seed=1): parameter 'kappa' must be in [0, inf], got -1", 1,
                  true), "the first offending task and value named\n" .. out)
    assert.is_truthy(out:find("and 1 more tasks fail", 1, true), "the others counted")
    assert.are.equal(nil, tspec.read(tmp .. "/bad/sweep.json"), "nothing written")
    rc, out = sweep(ves .. " kapa=5,10 out=" .. tmp .. "/bad")
    assert.is_truthy(rc == 1 and out:find("unknown parameter 'kapa'", 1, true),
      "an unknown name\n" .. out)
    rc, out = sweep(ves .. " kappa=5 seed=3 out=" .. tmp .. "/bad")
    assert.is_truthy(rc == 1 and out:find("seeds=", 1, true), "seed= refused for seeds=\n" .. out)
    rc, out = sweep(ves .. " kappa=2:1:0.5 out=" .. tmp .. "/bad")
    assert.is_truthy(rc == 1 and out:find("a <= b", 1, true), "an empty range\n" .. out)
    rc, out = sweep(ves .. " kappa=5,5 out=" .. tmp .. "/bad")
    assert.is_truthy(rc == 1 and out:find("value '5' given twice", 1, true),
      "a repeated value\n" .. out)

    -- tentacle check: the same check for one set of values, nothing written
    rc, out = tspec.sh(H .. " check " .. ves .. " kappa=3 nu=4 out=" .. tmp .. "/checked")
    assert.are.equal(0, rc, "check of good values\n" .. out)
    assert.are.equal("", out, "check prints nothing when the values are good")
    rc, out = tspec.sh(H .. " check " .. ves .. " nu=0 out=" .. tmp .. "/checked")
    assert.is_truthy(rc == 1 and out:find("parameter 'nu' must be in [1, 100], got 0", 1, true),
      "check of a bad value\n" .. out)
    assert.are.equal(nil, tspec.read(tmp .. "/checked/params.json"),
      "check creates no run directory")

    -- 3. a serial sweep: 2 kappas x 2 seeds
    local spec = ves .. " kappa=5,10 nu=4 seeds=1-2 sweeps=1500 sample_every=100 " ..
                 "checkpoint_every=150 frame_every=100000 picture_size=16"
    local S = tmp .. "/serial"
    rc, out = sweep(spec .. " engine=serial out=" .. S)
    assert.are.equal(0, rc, "serial sweep\n" .. out)
    assert.is_truthy(out:find("4/4 done, 0 running, 0 failed, ETA ", 1, true),
      "progress line\n" .. out)
    assert.is_truthy(out:find("1/4 done, %d running, 0 failed, ETA %d[%dhms]*\n"),
      "an ETA once a task is done\n" .. out)
    local m = assert(tentacle.read_json(S .. "/sweep.json"))
    assert.are.equal(4, #m.tasks, "manifest: 4 tasks")
    assert.are.equal("kappa", m.spec.axes[1].name, "manifest: first axis")
    assert.are.equal("5,10", table.concat(m.spec.axes[1].values, ","), "manifest: its values")
    assert.are.equal("1,2", table.concat(m.spec.seeds, ","), "manifest: seeds")
    local want = {{"5", 1}, {"5", 2}, {"10", 1}, {"10", 2}}
    local summaries = {}
    for i, t in ipairs(m.tasks) do
      assert.are.equal(i - 1, t.id, "task id")
      assert.are.equal(want[i][1], t.params.kappa, "task kappa")
      assert.are.equal(want[i][2], t.seed, "task seed")
      local rec = assert(tentacle.read_json(S .. "/" .. t.name .. "/params.json"), t.name)
      assert.are.equal(tonumber(want[i][1]), rec.params.kappa.value,
        t.name .. ": params.json kappa")
      assert.are.equal(want[i][2], rec.seed, t.name .. ": params.json seed")
      assert.are.equal(1500, rec.params.sweeps.value, t.name .. ": params.json sweeps")
      summaries[i] = assert(tentacle.read_json(S .. "/" .. t.name .. "/summary.json"))
      assert.is_truthy(summaries[i].complete, t.name .. " complete")
    end
    assert.is_truthy(summaries[1].energy.total ~= summaries[2].energy.total,
      "different seeds, different runs")
    local res = read_csv(S .. "/results.csv")
    assert.are.equal(4, #res.rows, "results.csv: a row per task")
    for i, r in ipairs(res.rows) do
      assert.are.equal("done", r.status, "results: status")
      assert.are.equal(want[i][1], r.kappa, "results: kappa")
      assert.are.equal(summaries[i].energy.total, tonumber(r.energy_total), "results: energy_total")
      assert.are.equal(summaries[i].area, tonumber(r.area), "results: area")
    end
    -- aggregate: mean, sd (n - 1), sem of each point over its two seeds,
    -- recomputed from the summaries; the same two doubles, so equal to a few
    -- rounding errors (relative 1e-13)
    local agg = read_csv(S .. "/aggregate.csv")
    assert.are.equal(2, #agg.rows, "aggregate: a row per kappa")
    for p, r in ipairs(agg.rows) do
      assert.are.equal("2", r.count, "aggregate: count")
      assert.are.equal("0", r.missing, "aggregate: missing")
      for _, q in ipairs{{"energy_total", function(s) return s.energy.total end},
                         {"volume", function(s) return s.volume end}} do
        local a, b = q[2](summaries[2 * p - 1]), q[2](summaries[2 * p])
        local mean = (a + b) / 2
        local sd = math.abs(a - b) / math.sqrt(2)
        assert.near(mean, tonumber(r[q[1] .. "_mean"]), 1e-13 * math.abs(mean), q[1] .. " mean")
        assert.near(sd, tonumber(r[q[1] .. "_sd"]), 1e-12 * sd, q[1] .. " sd")
        assert.near(sd / math.sqrt(2), tonumber(r[q[1] .. "_sem"]), 1e-12 * sd, q[1] .. " sem")
      end
    end
    assert.is_truthy(tspec.read(S .. "/sweep.md"):find("| kappa | replicas | energy_total |", 1, true),
      "sweep.md table")

    -- 4. the same command again: every task skipped
    local started = {}
    for i, t in ipairs(m.tasks) do started[i] = tentacle.read_json(S .. "/" .. t.name .. "/params.json").started end
    local series1 = tspec.read(S .. "/" .. m.tasks[2].name .. "/series.csv")
    rc, out = sweep(spec .. " engine=serial out=" .. S)
    assert.are.equal(0, rc, "second run\n" .. out)
    assert.is_truthy(out:find("4 done, 0 to run", 1, true), "nothing to run\n" .. out)
    -- the task runner itself (what the engines call) skips a complete task
    rc, out = sweep(S .. " task 0")
    assert.are.equal(0, rc, "task runner on a complete task\n" .. out)
    for i, t in ipairs(m.tasks) do
      local rec = tentacle.read_json(S .. "/" .. t.name .. "/params.json")
      assert.are.equal(started[i], rec.started, "not rerun")
      assert.are.equal(nil, rec.resumed, "not resumed either")
    end

    -- tentacle sweep DIR run: the manifest's spec again (nothing to do here)
    rc, out = sweep(S .. " run")
    assert.are.equal(0, rc, "sweep DIR run\n" .. out)
    assert.is_truthy(out:find("4 done, 0 to run (engine=serial", 1, true),
      "the same sweep, its engine\n" .. out)
    rc, out = sweep(S .. " run kappa=3")
    assert.is_truthy(rc == 1 and out:find("only options may be given", 1, true),
      "no spec with run\n" .. out)

    -- 5. a changed spec is refused, naming the difference
    rc, out = sweep(ves .. " kappa=5,20 nu=4 seeds=1-2 sweeps=1500 sample_every=100 " ..
                    "checkpoint_every=150 frame_every=100000 picture_size=16 out=" .. S)
    assert.is_truthy(rc == 1 and out:find("'kappa' = 5,10 there, 5,20 here", 1, true),
      "changed values\n" .. out)
    rc, out = sweep(spec:gsub("seeds=1%-2", "seeds=1-3") .. " out=" .. S)
    assert.is_truthy(rc == 1 and out:find("seeds 1,2 there, 1,2,3 here", 1, true),
      "changed seeds\n" .. out)

    -- 6. a failed task: listed by merge and not averaged; rerun afresh
    local t2 = S .. "/" .. m.tasks[2].name
    os.remove(t2 .. "/summary.json")
    os.remove(t2 .. "/checkpoint.tt")
    local junk = assert(io.open(t2 .. "/junk.txt", "w")) junk:write("x\n") junk:close()
    assert(tentacle.write_json(S .. "/state/" .. m.tasks[2].name .. ".json",
                               {state = "exited", code = 1, host = "elsewhere", pid = 1}))
    rc, out = sweep(S .. " status")
    assert.is_truthy(rc == 0 and out:find(m.tasks[2].name:gsub("%p", "%%%0") .. "%s+failed%s+exit 1"),
      "status: failed\n" .. out)
    assert.is_truthy(out:find("3 done, 0 running, 0 pending, 0 interrupted, 1 failed", 1, true),
      "status counts")
    rc, out = sweep(S .. " merge")
    assert.is_truthy(rc == 0 and out:find("incomplete, not averaged: " .. m.tasks[2].name .. " (failed)", 1, true),
      "merge names the incomplete task\n" .. out)
    agg = read_csv(S .. "/aggregate.csv")
    assert.are.equal("1", agg.rows[1].count, "aggregate: one complete replica")
    assert.are.equal("1", agg.rows[1].missing, "aggregate: one missing")
    assert.are.equal(summaries[1].energy.total, tonumber(agg.rows[1].energy_total_mean),
      "mean of the one left")
    assert.are.equal("", agg.rows[1].energy_total_sd, "no sd from one replica")
    assert.is_truthy(tspec.read(S .. "/sweep.md"):find("- " .. m.tasks[2].name .. ": failed", 1, true),
      "sweep.md lists it")
    rc, out = sweep(spec .. " engine=serial out=" .. S)
    assert.are.equal(0, rc, "rerun\n" .. out)
    assert.is_truthy(out:find("3 done, 1 to run", 1, true), "one task to run\n" .. out)
    assert.are.equal(nil, tspec.read(t2 .. "/junk.txt"),
      "the failed task's directory emptied first")
    assert.are.equal(series1, tspec.read(t2 .. "/series.csv"),
      "the rerun task: series.csv as before")
    local res2 = tspec.read(S .. "/results.csv")

    -- 7. engine=parallel: the same results
    local Pd = tmp .. "/parallel"
    rc, out = sweep(spec .. " engine=parallel jobs=2 out=" .. Pd)
    assert.are.equal(0, rc, "parallel sweep\n" .. out)
    assert.are.equal(res2, tspec.read(Pd .. "/results.csv"), "results.csv: parallel = serial")
    local joblog = tspec.read(Pd .. "/parallel.joblog")
    local jobs = 0
    for _ in joblog:gmatch("sweep [^\n]* task %d+\n") do jobs = jobs + 1 end
    assert.are.equal(4, jobs, "the joblog lists the four tasks")

    -- 8. kill everything mid-way (SIGSTOP then SIGKILL: the sweep's process
    -- group, GNU parallel, and the tasks, which parallel runs in their own
    -- groups), then rerun: identical to the uninterrupted sweep
    -- The tasks are short: on a loaded machine the watch can miss every one
    -- of them mid-way; then the experiment (still checked for identical
    -- results) is repeated in a fresh directory, up to four times.
    local function kill_and_rerun(K)
      local p = io.popen("setsid " .. H .. " sweep " .. spec .. " engine=parallel jobs=2 out=" .. K ..
                         " >" .. tmp .. "/killed.out 2>&1 & echo $!")
      local pgid = tonumber(p:read("l"))
      p:close()
      -- a task is mid-way when it has a checkpoint and no complete summary;
      -- everything whose command line names K (the task runners, which run
      -- the protocols in-process) is stopped, and the check repeated while
      -- nothing can move: a task that finished meanwhile lets everything go on
      -- and the watch continue (the bracket keeps the pattern from matching
      -- pkill's own shell)
      local pattern = "[" .. K:sub(1, 1) .. "]" .. K:sub(2)
      local function mid_now()
        local mk = tentacle.read_json(K .. "/sweep.json")
        for _, t in ipairs(mk and mk.tasks or {}) do
          local d = K .. "/" .. t.name
          local sm = tentacle.read_json(d .. "/summary.json")
          if tspec.read(d .. "/checkpoint.tt") and not (sm and sm.complete) then return true end
        end
        return false
      end
      local clock = tentacle.clock
      local t0 = clock()
      local mid = false
      while clock() - t0 < 20 and not mid do
        if mid_now() then
          os.execute("kill -STOP -" .. pgid .. "; pkill -STOP -f '" .. pattern .. "'")
          mid = mid_now()
          if not mid then os.execute("pkill -CONT -f '" .. pattern .. "'; kill -CONT -" .. pgid) end
        end
        if not mid then os.execute("sleep 0.005") end
      end
      local function children(pid)
        local q = io.popen("ps -o pid= --ppid " .. pid)
        local list = {}
        for line in q:lines() do list[#list + 1] = line:match("%d+") end
        q:close()
        return list
      end
      local pids = {}
      for _, par in ipairs(children(pgid)) do
        for _, c in ipairs(children(par)) do pids[#pids + 1] = c end
      end
      if mid then assert.is_truthy(#pids >= 1, "running tasks found") end
      local all = table.concat(pids, " ")
      os.execute((#pids > 0 and ("kill -STOP " .. all .. "; ") or "") .. "pkill -KILL -f '" ..
                 pattern .. "'; " .. (#pids > 0 and ("kill -KILL " .. all .. "; ") or "") ..
                 "kill -KILL -" .. pgid)
      local mk = assert(tentacle.read_json(K .. "/sweep.json"))
      os.execute("sleep 0.2")
      rc, out = sweep(K .. " status")
      assert.is_truthy(rc == 0 and out:find(" 0 running,", 1, true),
        "nothing left running\n" .. out)
      if mid then assert.is_truthy(out:find("interrupted", 1, true),
        "an interrupted task\n" .. out) end
      rc, out = sweep(spec .. " engine=parallel jobs=2 out=" .. K)
      assert.are.equal(0, rc, "rerun after the kill\n" .. out)
      for _, t in ipairs(mk.tasks) do
        local a, b = S .. "/" .. t.name, K .. "/" .. t.name
        assert.is_truthy(state(a .. "/checkpoint.tt") == state(b .. "/checkpoint.tt"),
          t.name .. ": final state")
        assert.are.equal(tspec.read(a .. "/series.csv"), tspec.read(b .. "/series.csv"),
          t.name .. ": series.csv")
        assert.are.equal(tspec.read(a .. "/frames/frame_00001500.vtu"),
          tspec.read(b .. "/frames/frame_00001500.vtu"), t.name .. ": final frame")
      end
      assert.are.equal(res2, tspec.read(K .. "/results.csv"), "results.csv after kill and rerun")
      -- the interrupted tasks continued from their checkpoints (params.json
      -- lists the resume), the others ran once
      local resumed = 0
      for _, t in ipairs(mk.tasks) do
        local rec = tentacle.read_json(K .. "/" .. t.name .. "/params.json")
        if rec.resumed then resumed = resumed + 1 end
      end
      return resumed
    end
    local resumed = 0
    for attempt = 1, 4 do
      resumed = kill_and_rerun(tmp .. "/killed" .. attempt)
      if resumed >= 1 then break end
    end
    assert.is_truthy(resumed >= 1, "an interrupted task resumed from its checkpoint")
  end)
end)
