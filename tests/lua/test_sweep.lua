-- test_sweep.lua: tentacle sweep on tiny runs (vesicle, nu = 4: 162
-- vertices). Grid expansion (lists, ranges, seeds), the parameter check
-- before anything starts, the manifest and each task's params.json, merge
-- and aggregate (means, sd, sem against a recomputation from the tasks'
-- summary.json), skipping complete tasks, refusing a changed spec,
-- rerunning a failed task (identical to its first run), engine=parallel
-- against engine=serial (identical results), and a parallel sweep killed
-- with SIGKILL (every process, mid-run) then rerun: every task's final
-- state, series and frames identical to the uninterrupted sweep's.
local T = require "check"
local tentacle = require "tentacle"
local H = "'" .. T.host .. "'"
local ves = "'" .. T.src .. "/protocols/vesicle.lua'"
local tmp = T.tmp .. "/sweep"
os.execute("rm -rf '" .. tmp .. "' && mkdir -p '" .. tmp .. "'")

local function sweep(args) return T.sh(H .. " sweep " .. args) end

-- a CSV file as {header = {...}, rows = {{name = text}}}
local function read_csv(path)
  local text = T.read(path)
  T.ok(text, path .. " written")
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

-- the state sections of a checkpoint (everything but the host's blob)
local function state(path)
  local d = T.read(path)
  T.ok(d and #d > 40, path .. " exists")
  local nsect = string.unpack("=I4", d, 17)
  local p, parts = 41, {}
  for _ = 1, nsect do
    local tag, es, n = string.unpack("=c4I4I8", d, p)
    local bytes = es * n
    if tag ~= "XTRA" then parts[#parts + 1] = d:sub(p, p + 15 + bytes) end
    p = p + 16 + bytes + (8 - bytes % 8) % 8
  end
  return table.concat(parts)
end

-- 1. grid expansion (dry run: nothing written)
local rc, out = sweep("'" .. T.src .. "/protocols/calibrate.lua' fraction=0.1:0.9:0.1 " ..
                      "seeds=1-5 dry=1 out=" .. tmp .. "/dry")
T.eq(rc, 0, "dry run\n" .. out)
T.ok(out:find("45 tasks of calibrate", 1, true), "9 fractions x 5 seeds\n" .. out)
for k = 1, 9 do
  T.ok(out:find(string.format("fraction=0.%d seed=5", k), 1, true), "fraction 0." .. k .. " listed")
end
T.ok(out:find(" 44  44_fraction-0.9_seed-5 ", 1, true), "last task: the last fraction, seed 5\n" .. out)
T.ok(not out:find("fraction=1", 1, true) and not out:find("fraction=0.30000", 1, true),
     "range values are the decimal steps")
T.eq(T.read(tmp .. "/dry/sweep.json"), nil, "dry run writes nothing")
rc, out = sweep(ves .. " nu=3:5:1 kappa=1:2:0.5 seeds=2,7 dry=1 out=" .. tmp .. "/dry")
T.eq(rc, 0, "integer and float ranges\n" .. out)
T.ok(out:find("18 tasks", 1, true), "3 x 3 x 2 tasks")
T.ok(out:find("  0  00_nu-3_kappa-1_seed-2  nu=3 kappa=1 seed=2", 1, true), "first task\n" .. out)
T.ok(out:find("17_nu-5_kappa-2_seed-7  nu=5 kappa=2 seed=7", 1, true), "last task\n" .. out)
T.ok(out:find("kappa=1.5 seed=7", 1, true), "kappa 1.5")

-- 2. every task is checked before anything starts; the offender is named
rc, out = sweep(ves .. " kappa=5,-1 nu=4 seeds=1-2 out=" .. tmp .. "/bad")
T.eq(rc, 1, "a bad value\n" .. out)
T.ok(out:find("task 2 (kappa=-1 nu=4 seed=1): parameter 'kappa' must be in [0, inf], got -1", 1,
              true), "the first offending task and value named\n" .. out)
T.ok(out:find("and 1 more tasks fail", 1, true), "the others counted")
T.eq(T.read(tmp .. "/bad/sweep.json"), nil, "nothing written")
rc, out = sweep(ves .. " kapa=5,10 out=" .. tmp .. "/bad")
T.ok(rc == 1 and out:find("unknown parameter 'kapa'", 1, true), "an unknown name\n" .. out)
rc, out = sweep(ves .. " kappa=5 seed=3 out=" .. tmp .. "/bad")
T.ok(rc == 1 and out:find("seeds=", 1, true), "seed= refused for seeds=\n" .. out)
rc, out = sweep(ves .. " kappa=2:1:0.5 out=" .. tmp .. "/bad")
T.ok(rc == 1 and out:find("a <= b", 1, true), "an empty range\n" .. out)
rc, out = sweep(ves .. " kappa=5,5 out=" .. tmp .. "/bad")
T.ok(rc == 1 and out:find("value '5' given twice", 1, true), "a repeated value\n" .. out)

-- tentacle check: the same check for one set of values, nothing written
rc, out = T.sh(H .. " check " .. ves .. " kappa=3 nu=4 out=" .. tmp .. "/checked")
T.eq(rc, 0, "check of good values\n" .. out)
T.eq(out, "", "check prints nothing when the values are good")
rc, out = T.sh(H .. " check " .. ves .. " nu=0 out=" .. tmp .. "/checked")
T.ok(rc == 1 and out:find("parameter 'nu' must be in [1, 100], got 0", 1, true), "check of a bad value\n" .. out)
T.eq(T.read(tmp .. "/checked/params.json"), nil, "check creates no run directory")

-- 3. a serial sweep: 2 kappas x 2 seeds
local spec = ves .. " kappa=5,10 nu=4 seeds=1-2 sweeps=1500 sample_every=100 " ..
             "checkpoint_every=150 frame_every=100000 picture_size=16"
local S = tmp .. "/serial"
rc, out = sweep(spec .. " engine=serial out=" .. S)
T.eq(rc, 0, "serial sweep\n" .. out)
T.ok(out:find("4/4 done, 0 running, 0 failed, ETA ", 1, true), "progress line\n" .. out)
T.ok(out:find("1/4 done, %d running, 0 failed, ETA %d[%dhms]*\n"), "an ETA once a task is done\n" .. out)
local m = assert(tentacle.read_json(S .. "/sweep.json"))
T.eq(#m.tasks, 4, "manifest: 4 tasks")
T.eq(m.spec.axes[1].name, "kappa", "manifest: first axis")
T.eq(table.concat(m.spec.axes[1].values, ","), "5,10", "manifest: its values")
T.eq(table.concat(m.spec.seeds, ","), "1,2", "manifest: seeds")
local want = {{"5", 1}, {"5", 2}, {"10", 1}, {"10", 2}}
local summaries = {}
for i, t in ipairs(m.tasks) do
  T.eq(t.id, i - 1, "task id")
  T.eq(t.params.kappa, want[i][1], "task kappa")
  T.eq(t.seed, want[i][2], "task seed")
  local rec = assert(tentacle.read_json(S .. "/" .. t.name .. "/params.json"), t.name)
  T.eq(rec.params.kappa.value, tonumber(want[i][1]), t.name .. ": params.json kappa")
  T.eq(rec.seed, want[i][2], t.name .. ": params.json seed")
  T.eq(rec.params.sweeps.value, 1500, t.name .. ": params.json sweeps")
  summaries[i] = assert(tentacle.read_json(S .. "/" .. t.name .. "/summary.json"))
  T.ok(summaries[i].complete, t.name .. " complete")
end
T.ok(summaries[1].energy.total ~= summaries[2].energy.total, "different seeds, different runs")
local res = read_csv(S .. "/results.csv")
T.eq(#res.rows, 4, "results.csv: a row per task")
for i, r in ipairs(res.rows) do
  T.eq(r.status, "done", "results: status")
  T.eq(r.kappa, want[i][1], "results: kappa")
  T.eq(tonumber(r.energy_total), summaries[i].energy.total, "results: energy_total")
  T.eq(tonumber(r.area), summaries[i].area, "results: area")
end
-- aggregate: mean, sd (n - 1), sem of each point over its two seeds,
-- recomputed from the summaries; the same two doubles, so equal to a few
-- rounding errors (relative 1e-13)
local agg = read_csv(S .. "/aggregate.csv")
T.eq(#agg.rows, 2, "aggregate: a row per kappa")
for p, r in ipairs(agg.rows) do
  T.eq(r.count, "2", "aggregate: count")
  T.eq(r.missing, "0", "aggregate: missing")
  for _, q in ipairs{{"energy_total", function(s) return s.energy.total end},
                     {"volume", function(s) return s.volume end}} do
    local a, b = q[2](summaries[2 * p - 1]), q[2](summaries[2 * p])
    local mean = (a + b) / 2
    local sd = math.abs(a - b) / math.sqrt(2)
    T.near(tonumber(r[q[1] .. "_mean"]), mean, 1e-13 * math.abs(mean), q[1] .. " mean")
    T.near(tonumber(r[q[1] .. "_sd"]), sd, 1e-12 * sd, q[1] .. " sd")
    T.near(tonumber(r[q[1] .. "_sem"]), sd / math.sqrt(2), 1e-12 * sd, q[1] .. " sem")
  end
end
T.ok(T.read(S .. "/sweep.md"):find("| kappa | n | energy_total |", 1, true), "sweep.md table")

-- 4. the same command again: every task skipped
local started = {}
for i, t in ipairs(m.tasks) do started[i] = tentacle.read_json(S .. "/" .. t.name .. "/params.json").started end
local series1 = T.read(S .. "/" .. m.tasks[2].name .. "/series.csv")
rc, out = sweep(spec .. " engine=serial out=" .. S)
T.eq(rc, 0, "second run\n" .. out)
T.ok(out:find("4 done, 0 to run", 1, true), "nothing to run\n" .. out)
-- the task runner itself (what the engines call) skips a complete task
rc, out = sweep(S .. " task 0")
T.eq(rc, 0, "task runner on a complete task\n" .. out)
for i, t in ipairs(m.tasks) do
  local rec = tentacle.read_json(S .. "/" .. t.name .. "/params.json")
  T.eq(rec.started, started[i], "not rerun")
  T.eq(rec.resumed, nil, "not resumed either")
end

-- tentacle sweep DIR run: the manifest's spec again (nothing to do here)
rc, out = sweep(S .. " run")
T.eq(rc, 0, "sweep DIR run\n" .. out)
T.ok(out:find("4 done, 0 to run (engine=serial", 1, true), "the same sweep, its engine\n" .. out)
rc, out = sweep(S .. " run kappa=3")
T.ok(rc == 1 and out:find("only options may be given", 1, true), "no spec with run\n" .. out)

-- 5. a changed spec is refused, naming the difference
rc, out = sweep(ves .. " kappa=5,20 nu=4 seeds=1-2 sweeps=1500 sample_every=100 " ..
                "checkpoint_every=150 frame_every=100000 picture_size=16 out=" .. S)
T.ok(rc == 1 and out:find("'kappa' = 5,10 there, 5,20 here", 1, true), "changed values\n" .. out)
rc, out = sweep(spec:gsub("seeds=1%-2", "seeds=1-3") .. " out=" .. S)
T.ok(rc == 1 and out:find("seeds 1,2 there, 1,2,3 here", 1, true), "changed seeds\n" .. out)

-- 6. a failed task: listed by merge and not averaged; rerun afresh
local t2 = S .. "/" .. m.tasks[2].name
os.remove(t2 .. "/summary.json")
os.remove(t2 .. "/checkpoint.tt")
local junk = assert(io.open(t2 .. "/junk.txt", "w")) junk:write("x\n") junk:close()
assert(tentacle.write_json(S .. "/state/" .. m.tasks[2].name .. ".json",
                           {state = "exited", code = 1, host = "elsewhere", pid = 1}))
rc, out = sweep(S .. " status")
T.ok(rc == 0 and out:find(m.tasks[2].name:gsub("%p", "%%%0") .. "%s+failed%s+exit 1"),
     "status: failed\n" .. out)
T.ok(out:find("3 done, 0 running, 0 pending, 0 interrupted, 1 failed", 1, true), "status counts")
rc, out = sweep(S .. " merge")
T.ok(rc == 0 and out:find("incomplete, not averaged: " .. m.tasks[2].name .. " (failed)", 1, true),
     "merge names the incomplete task\n" .. out)
agg = read_csv(S .. "/aggregate.csv")
T.eq(agg.rows[1].count, "1", "aggregate: one complete replica")
T.eq(agg.rows[1].missing, "1", "aggregate: one missing")
T.eq(tonumber(agg.rows[1].energy_total_mean), summaries[1].energy.total, "mean of the one left")
T.eq(agg.rows[1].energy_total_sd, "", "no sd from one replica")
T.ok(T.read(S .. "/sweep.md"):find("- " .. m.tasks[2].name .. ": failed", 1, true), "sweep.md lists it")
rc, out = sweep(spec .. " engine=serial out=" .. S)
T.eq(rc, 0, "rerun\n" .. out)
T.ok(out:find("3 done, 1 to run", 1, true), "one task to run\n" .. out)
T.eq(T.read(t2 .. "/junk.txt"), nil, "the failed task's directory emptied first")
T.eq(T.read(t2 .. "/series.csv"), series1, "the rerun task: series.csv as before")
local res2 = T.read(S .. "/results.csv")

-- 7. engine=parallel: the same results
local Pd = tmp .. "/parallel"
rc, out = sweep(spec .. " engine=parallel jobs=2 out=" .. Pd)
T.eq(rc, 0, "parallel sweep\n" .. out)
T.eq(T.read(Pd .. "/results.csv"), res2, "results.csv: parallel = serial")
local joblog = T.read(Pd .. "/parallel.joblog")
local jobs = 0
for _ in joblog:gmatch("sweep [^\n]* task %d+\n") do jobs = jobs + 1 end
T.eq(jobs, 4, "the joblog lists the four tasks")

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
      if T.read(d .. "/checkpoint.tt") and not (sm and sm.complete) then return true end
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
  if mid then T.ok(#pids >= 1, "running tasks found") end
  local all = table.concat(pids, " ")
  os.execute((#pids > 0 and ("kill -STOP " .. all .. "; ") or "") .. "pkill -KILL -f '" ..
             pattern .. "'; " .. (#pids > 0 and ("kill -KILL " .. all .. "; ") or "") ..
             "kill -KILL -" .. pgid)
  local mk = assert(tentacle.read_json(K .. "/sweep.json"))
  os.execute("sleep 0.2")
  rc, out = sweep(K .. " status")
  T.ok(rc == 0 and out:find(" 0 running,", 1, true), "nothing left running\n" .. out)
  if mid then T.ok(out:find("interrupted", 1, true), "an interrupted task\n" .. out) end
  rc, out = sweep(spec .. " engine=parallel jobs=2 out=" .. K)
  T.eq(rc, 0, "rerun after the kill\n" .. out)
  for _, t in ipairs(mk.tasks) do
    local a, b = S .. "/" .. t.name, K .. "/" .. t.name
    T.ok(state(a .. "/checkpoint.tt") == state(b .. "/checkpoint.tt"), t.name .. ": final state")
    T.eq(T.read(b .. "/series.csv"), T.read(a .. "/series.csv"), t.name .. ": series.csv")
    T.eq(T.read(b .. "/frames/frame_00001500.vtu"), T.read(a .. "/frames/frame_00001500.vtu"),
         t.name .. ": final frame")
  end
  T.eq(T.read(K .. "/results.csv"), res2, "results.csv after kill and rerun")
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
T.ok(resumed >= 1, "an interrupted task resumed from its checkpoint")
T.done("sweep")
