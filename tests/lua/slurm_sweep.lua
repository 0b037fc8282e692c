-- slurm_sweep.lua (ctest slurm_sweep): tentacle sweep engine=slurm on a
-- real single-node Slurm (scripts/slurm-local: munged, slurmctld, slurmd
-- on loopback, 2 CPUs). A 3-task array sweep, waited for, gives the
-- merged results of its three tasks; the same sweep submitted again in
-- another directory, one array task cancelled (scancel: SIGTERM, the run
-- stops with a checkpoint) while it runs, then the sweep command rerun,
-- completes with every task identical to the first sweep's (series.csv
-- and final frame byte for byte, results.csv identical). When Slurm
-- cannot start the test fails under CI (env CI set) and is pending
-- otherwise (ctest reports it skipped). The daemons are stopped at the
-- end, on failure too; a watchdog stops them after 240 s should this
-- process be killed.
local tspec = require "tentacle.spec"
local E = require "testenv"
local tentacle = require "tentacle"

describe("slurm_sweep", function()
  it("runs, cancels and resumes a sweep on a local Slurm", function()
    local H = "'" .. tspec.host .. "'"
    local local_slurm = "'" .. E.src .. "/scripts/slurm-local'"
    local tmp = E.tmp .. "/slurm"
    local sdir = tmp .. "/daemons"
    os.execute("rm -rf '" .. tmp .. "/a' '" .. tmp .. "/b' && mkdir -p '" .. tmp .. "'")
    local clock = tentacle.clock
    local t_start = clock()
    local LIMIT = 150  -- seconds for the whole test

    tspec.sh(local_slurm .. " stop '" .. sdir .. "'")  -- a leftover of a killed run
    local rc, out = tspec.sh(local_slurm .. " start '" .. sdir .. "'")
    if rc ~= 0 then
      local msg = "slurm_sweep: cannot start a local Slurm:\n" .. out
      if os.getenv("CI") and os.getenv("CI") ~= "" then
        error(msg .. "slurm_sweep: FAILED (CI is set: Slurm must start here)")
      end
      pending(msg .. "slurm_sweep: SKIPPED (not CI)")
      return
    end
    local conf = out:match("export SLURM_CONF=(%S+)")
    local env = "SLURM_CONF='" .. conf .. "' "
    local p = io.popen("sh -c 'sleep 240; exec " .. local_slurm:gsub("'", "") .. " stop " .. sdir ..
                       "' >/dev/null 2>&1 & echo $!")
    local watchdog = p:read("l")
    p:close()

    local function body()
      local spec = "'" .. E.src .. "/protocols/vesicle.lua' kappa=5,10,15 nu=4 sweeps=3000 " ..
                   "sample_every=100 checkpoint_every=200 frame_every=100000 picture_size=16 " ..
                   "engine=slurm"
      -- 1. the sweep, waited for
      local A = tmp .. "/a"
      -- partition, time limit and extra options pass through unchanged
      rc, out = tspec.sh(env .. H .. " sweep " .. spec .. " wait=1 slurm_partition=local " ..
                     "slurm_time=00:10:00 slurm_args=--comment=tentacle-test out=" .. A)
      assert.are.equal(0, rc, "slurm sweep\n" .. out)
      assert.is_truthy(out:find("submitted Slurm job %d+ %(array 0%-2%)"),
        "one array job of 3\n" .. out)
      local script = tspec.read(A .. "/sweep.sbatch")
      assert.is_truthy(script:find("#SBATCH --array=0-2\n", 1, true) and
           script:find("task \"$SLURM_ARRAY_TASK_ID\"", 1, true) and
           script:find("#SBATCH --partition=local\n#SBATCH --time=00:10:00\n", 1,
             true), "the array script\n" .. script)
      local jobs = assert(tentacle.read_json(A .. "/slurm.json"))
      assert.are.equal("--comment=tentacle-test", jobs[1].args,
        "slurm.json: the extra sbatch options")
      local m = assert(tentacle.read_json(A .. "/sweep.json"))
      local res = tspec.read(A .. "/results.csv")
      local rows = 0
      for line in res:gmatch("[^\n]+") do
        if rows > 0 then assert.is_truthy(line:find(",done,", 1, true),
          "result row done: " .. line) end
        rows = rows + 1
      end
      assert.are.equal(4, rows, "results.csv: header and 3 rows")
      for _, t in ipairs(m.tasks) do
        local s = assert(tentacle.read_json(A .. "/" .. t.name .. "/summary.json"), t.name)
        assert.is_truthy(s.complete, t.name .. " complete")
        assert.is_truthy(res:find("," .. string.format("%.17g", s.energy.total) .. ",", 1, true),
          t.name .. ": its energy in results.csv")
        local st = tentacle.read_json(A .. "/state/" .. t.name .. ".json")
        assert.is_truthy(st.slurm_job, t.name .. " ran as a Slurm job")
      end

      -- 2. the same sweep, one array task cancelled while it runs
      local B = tmp .. "/b"
      rc, out = tspec.sh(env .. H .. " sweep " .. spec .. " out=" .. B)
      assert.are.equal(0, rc, "slurm submit\n" .. out)
      local job = out:match("submitted Slurm job (%d+)")
      assert.is_truthy(job, "job id\n" .. out)
      rc, out = tspec.sh(H .. " sweep " .. B .. " status")
      assert.is_truthy(out:find("pending", 1, true) or out:find("running", 1, true),
        "status of a submitted sweep\n" .. out)
      local victim = m.tasks[2]
      local d = B .. "/" .. victim.name
      local caught = false
      while clock() - t_start < LIMIT do
        if tspec.read(d .. "/checkpoint.tt") then caught = not tspec.read(d .. "/summary.json") break end
        os.execute("sleep 0.02")
      end
      assert.is_truthy(caught, "task 1 caught between checkpoints")
      rc, out = tspec.sh(env .. "scancel " .. job .. "_1")
      assert.are.equal(0, rc, "scancel\n" .. out)
      while clock() - t_start < LIMIT do
        local q = io.popen(env .. "squeue -h -r -j " .. job .. " -o %K 2>/dev/null")
        local left = q:read("a")
        q:close()
        if left == "" then break end
        os.execute("sleep 0.2")
      end
      rc, out = tspec.sh(H .. " sweep " .. B .. " status")
      assert.is_truthy(out:find(victim.name:gsub("%p", "%%%0") .. "%s+interrupted"),
        "the cancelled task\n" .. out)
      assert.is_truthy(out:find("2 done", 1, true), "the others done\n" .. out)
      rc, out = tspec.sh(env .. H .. " sweep " .. spec .. " wait=1 out=" .. B)
      assert.are.equal(0, rc, "rerun\n" .. out)
      assert.is_truthy(out:find("array 1)", 1, true),
        "only the cancelled task resubmitted\n" .. out)
      assert.is_truthy(tentacle.read_json(d .. "/params.json").resumed,
        "it resumed from its checkpoint")
      for _, t in ipairs(m.tasks) do
        local a, b = A .. "/" .. t.name, B .. "/" .. t.name
        assert.are.equal(tspec.read(a .. "/series.csv"), tspec.read(b .. "/series.csv"),
          t.name .. ": series.csv")
        assert.are.equal(tspec.read(a .. "/frames/frame_00003000.vtu"),
          tspec.read(b .. "/frames/frame_00003000.vtu"), t.name .. ": final frame")
      end
      assert.are.equal(res, tspec.read(B .. "/results.csv"), "results.csv identical")
      assert.is_truthy(clock() - t_start < LIMIT, "within the time limit")
    end

    local ok, err = xpcall(body, debug.traceback)
    tspec.sh(local_slurm .. " stop '" .. sdir .. "'")
    if watchdog then os.execute("kill " .. watchdog .. " 2>/dev/null") end
    if not ok then error(err, 0) end
  end)
end)
