--[[
sweep.lua: `tentacle sweep` (docs/sweep.md), compiled into the host
program. Called with the host's helper table (bindings/host/sweep.c) and the
command-line arguments after "sweep":

  PROTOCOL.lua name=v1,v2 name=a:b:step ... seeds=1-5 out=DIR
      [engine=parallel|serial|slurm] [jobs=N] [quiet=1] [wait=1] [dry=1]
      [slurm_partition=P] [slurm_time=T] [slurm_mem=M] [slurm_max=K]
      [slurm_args="..."]
  DIR status | DIR merge | DIR run [options] | DIR task I

A sweep is a grid (the product of the axes, first axis slowest) times the
seeds; each task is an ordinary run directory DIR/<task>/ made by
`tentacle run PROTOCOL.lua name=value ... seed=S out=DIR/<task>` (or
resume=DIR/<task>). DIR/sweep.json is the manifest. Returns the exit
status.
]]
local host = ...
local argv = table.pack(select(2, ...))
local tentacle = require "tentacle"
local fmt_time = require("tentacle.run").fmt_time  -- the progress lines' ETA

local FORMAT = 1  -- of sweep.json

-- a user error: printed as "tentacle: sweep: message", exit status given
local function fail(msg, status) error({msg = msg, status = status or 1}, 0) end

local function say(quiet, ...)
  if not quiet then io.stdout:write(...) io.stdout:flush() end
end

local function exists(path)
  local f = io.open(path, "rb")
  if f then f:close() return true end
  return false
end

local function shell_quote(s) return "'" .. s:gsub("'", "'\\''") .. "'" end

local function in_path(cmd)
  for d in (os.getenv("PATH") or ""):gmatch("[^:]+") do
    if exists(d .. "/" .. cmd) then return true end
  end
  return false
end

local function iso(t) return os.date("!%Y-%m-%dT%H:%M:%SZ", math.floor(t)) end

local function boolean_arg(name, v)
  if v == "1" or v == "true" then return true end
  if v == "0" or v == "false" then return false end
  fail(string.format("option '%s': 0 or 1 expected, got '%s'", name, v))
end

-- ======================================================================
-- the spec: axes, seeds, options

local OPTIONS = {seeds = true, out = true, engine = true, jobs = true, quiet = true, wait = true,
                 dry = true, slurm_partition = true, slurm_time = true, slurm_mem = true,
                 slurm_max = true, slurm_args = true}

-- the canonical text of a number of a range
local function num_text(x)
  if math.type(x) == "integer" then return string.format("%d", x) end
  local s = string.format("%.12g", x)
  if s == "-0" then s = "0" end
  return s
end

-- the values of an axis: a:b:step (inclusive, step > 0) or v1,v2,...
local function axis_values(name, text)
  local a, b, step = text:match("^([^:,]+):([^:,]+):([^:,]+)$")
  local values = {}
  if a then
    local x, y, s = tonumber(a), tonumber(b), tonumber(step)
    if not (x and y and s) then
      fail(string.format("axis '%s': range a:b:step of numbers expected, got '%s'", name, text))
    end
    if not (s > 0) or y < x then
      fail(string.format("axis '%s': range %s needs step > 0 and a <= b", name, text))
    end
    local count = math.floor((y - x) / s * (1 + 1e-12) + 1e-9) + 1
    if count > 100000 then fail(string.format("axis '%s': %s gives %d values", name, text, count)) end
    local ints = math.type(x) == "integer" and math.type(y) == "integer" and
                 math.type(s) == "integer"
    for i = 0, count - 1 do
      values[#values + 1] = num_text(ints and x + i * s or x + i * s + 0.0)
    end
  else
    for v in (text .. ","):gmatch("([^,]*),") do
      if v == "" then fail(string.format("axis '%s': empty value in '%s'", name, text)) end
      values[#values + 1] = v
    end
  end
  local seen = {}
  for _, v in ipairs(values) do
    if seen[v] then fail(string.format("axis '%s': value '%s' given twice", name, v)) end
    seen[v] = true
  end
  return values
end

-- seeds=1-5 | 1,3,7 | 4
local function seed_values(text)
  local seeds = {}
  local a, b = text:match("^(%d+)%-(%d+)$")
  if a then
    a, b = math.tointeger(tonumber(a)), math.tointeger(tonumber(b))
    if not (a and b) or b < a then fail("option 'seeds': range a-b with a <= b expected, got '" .. text .. "'") end
    if b - a >= 100000 then fail("option 'seeds': too many seeds in '" .. text .. "'") end
    for s = a, b do seeds[#seeds + 1] = s end
  else
    for v in (text .. ","):gmatch("([^,]*),") do
      local s = math.tointeger(tonumber(v))
      if not s or not v:match("^%d+$") then
        fail("option 'seeds': integers (1-5 or 1,3,7) expected, got '" .. text .. "'")
      end
      seeds[#seeds + 1] = s
    end
  end
  local seen = {}
  for _, s in ipairs(seeds) do
    if seen[s] then fail(string.format("option 'seeds': seed %d given twice", s)) end
    seen[s] = true
  end
  return seeds
end

local function sanitize(v) return (v:gsub("[^%w%.%+%-]", "_")) end

-- the tasks of a spec: {id (0-based), name, seed, params = {name = text}, args}
local function expand(spec)
  local tasks = {}
  local varying = {}
  for _, ax in ipairs(spec.axes) do varying[ax.name] = #ax.values > 1 end
  local total = #spec.seeds
  for _, ax in ipairs(spec.axes) do total = total * #ax.values end
  if total > 1000000 then fail(string.format("the sweep has %d tasks (at most 1000000)", total)) end
  local width = #tostring(math.max(total - 1, 0))
  local function rec(i, chosen)
    if i > #spec.axes then
      for _, seed in ipairs(spec.seeds) do
        local id = #tasks
        local parts = {string.format("%0" .. width .. "d", id)}
        local params, args = {}, {}
        for k, ax in ipairs(spec.axes) do
          local v = chosen[k]
          params[ax.name] = v
          args[#args + 1] = ax.name .. "=" .. v
          if varying[ax.name] then parts[#parts + 1] = ax.name .. "-" .. sanitize(v) end
        end
        args[#args + 1] = "seed=" .. seed
        parts[#parts + 1] = "seed-" .. seed
        tasks[#tasks + 1] = {id = id, name = table.concat(parts, "_"), seed = seed,
                             params = params, args = args}
      end
      return
    end
    for _, v in ipairs(spec.axes[i].values) do
      chosen[i] = v
      rec(i + 1, chosen)
    end
  end
  rec(1, {})
  return tasks
end

local function parse_spec(list)
  local protocol = list[1]
  if not exists(protocol) then fail("cannot read protocol '" .. protocol .. "'") end
  local file = assert(host.realpath(protocol))
  local spec = {axes = {}, seeds = nil}
  local opts = {}
  local given = {}
  for i = 2, #list do
    local a = list[i]
    local name, value = a:match("^([%a_][%w_]*)=(.*)$")
    if not name then fail("argument '" .. a .. "': expected name=value") end
    if given[name] then fail("'" .. name .. "' given twice") end
    given[name] = true
    if name == "seed" then
      fail("argument 'seed': a sweep takes seeds=LIST (1-5, 1,3,7 or 4)")
    elseif name == "resume" then
      fail("argument 'resume': rerun the same sweep command instead (complete tasks are skipped)")
    elseif OPTIONS[name] then
      opts[name] = value
    else
      if value == "" then fail("axis '" .. name .. "': no value given") end
      spec.axes[#spec.axes + 1] = {name = name, values = axis_values(name, value)}
    end
  end
  spec.seeds = seed_values(opts.seeds or "1")
  if not opts.out or opts.out == "" then fail("option 'out=DIR' is required") end
  local o = {out = opts.out}
  o.engine = opts.engine or (in_path("parallel") and "parallel" or "serial")
  if o.engine ~= "parallel" and o.engine ~= "serial" and o.engine ~= "slurm" then
    fail("option 'engine' must be one of parallel, serial, slurm, got '" .. o.engine .. "'")
  end
  if o.engine == "parallel" and not in_path("parallel") then
    fail("engine=parallel: GNU parallel is not installed (apt-get install parallel), or use engine=serial")
  end
  if o.engine == "slurm" and not in_path("sbatch") then
    fail("engine=slurm: sbatch not found (is Slurm installed?)")
  end
  if opts.jobs then
    o.jobs = math.tointeger(tonumber(opts.jobs))
    if not o.jobs or o.jobs < 1 then fail("option 'jobs' must be an integer >= 1, got '" .. opts.jobs .. "'") end
  else
    o.jobs = host.ncpu()
  end
  o.quiet = opts.quiet and boolean_arg("quiet", opts.quiet) or false
  o.wait = opts.wait and boolean_arg("wait", opts.wait) or false
  o.dry = opts.dry and boolean_arg("dry", opts.dry) or false
  for _, k in ipairs{"slurm_partition", "slurm_time", "slurm_mem", "slurm_args", "slurm_max"} do
    o[k] = opts[k]
    if o[k] and o.engine ~= "slurm" then fail("option '" .. k .. "' needs engine=slurm") end
  end
  if o.slurm_max then
    local m = math.tointeger(tonumber(o.slurm_max))
    if not m or m < 1 then fail("option 'slurm_max' must be an integer >= 1, got '" .. o.slurm_max .. "'") end
  end
  if o.wait and o.engine ~= "slurm" then fail("option 'wait' needs engine=slurm (the others always wait)") end
  local name = file:match("([^/]+)$"):gsub("%.lua$", "")
  return {protocol = {name = name, file = file}, spec = spec}, o
end

-- ======================================================================
-- the manifest

local function manifest_path(dir) return dir .. "/sweep.json" end

local function load_manifest(dir)
  local m, err = tentacle.read_json(manifest_path(dir))
  if not m then fail("cannot read the sweep manifest: " .. err) end
  if m.format ~= FORMAT or type(m.tasks) ~= "table" or type(m.spec) ~= "table" then
    fail(manifest_path(dir) .. ": not a tentacle sweep manifest (format " .. FORMAT .. ")")
  end
  m.spec.axes = m.spec.axes or {}
  for _, ax in ipairs(m.spec.axes) do ax.values = ax.values or {} end
  for _, t in ipairs(m.tasks) do t.params = t.params or {} end
  return m
end

local function seeds_text(s)
  local t = {}
  for i, x in ipairs(s) do t[i] = tostring(x) end
  return table.concat(t, ",")
end

-- nil when the same sweep, else what differs
local function spec_difference(old, new)
  if old.protocol.file ~= new.protocol.file then
    return string.format("protocol %s there, %s here", old.protocol.file, new.protocol.file)
  end
  local a, b = old.spec.axes, new.spec.axes
  for i = 1, math.max(#a, #b) do
    if not a[i] then return string.format("axis '%s' is new here", b[i].name) end
    if not b[i] then return string.format("axis '%s' is missing here", a[i].name) end
    if a[i].name ~= b[i].name then
      return string.format("axis %d is '%s' there, '%s' here", i, a[i].name, b[i].name)
    end
    local va, vb = table.concat(a[i].values, ","), table.concat(b[i].values, ",")
    if va ~= vb then return string.format("'%s' = %s there, %s here", a[i].name, va, vb) end
  end
  local sa, sb = seeds_text(old.spec.seeds), seeds_text(new.spec.seeds)
  if sa ~= sb then return string.format("seeds %s there, %s here", sa, sb) end
  return nil
end

-- ======================================================================
-- one task: what to do with it, and doing it (the task runner)

local function task_dir(dir, t) return dir .. "/" .. t.name end
local function state_path(dir, t) return dir .. "/state/" .. t.name .. ".json" end
local function log_path(dir, t) return dir .. "/logs/" .. t.name .. ".log" end

local function read_state(dir, t)
  return (tentacle.read_json(state_path(dir, t)))
end

local function summary_of(dir, t)
  return (tentacle.read_json(task_dir(dir, t) .. "/summary.json"))
end

--[[ plan(dir, t) -> "skip" | "resume" | "fresh", run arguments. The
one place that decides how a task (re)starts: complete (its summary.json
says so) -> skip; an unfinished run with a checkpoint that did not end in
a script error -> resume=DIR/<task>; anything else (never run, killed
before its first checkpoint, failed) -> its directory is emptied and the
run starts afresh. ]]
local function plan(dir, t)
  local d = task_dir(dir, t)
  local s = summary_of(dir, t)
  if s and s.complete == true then return "skip" end
  local st = read_state(dir, t)
  local failed = st and st.state == "exited" and st.code == 1
  if not failed and exists(d .. "/checkpoint.tt") and exists(d .. "/params.json") then
    return "resume", {"resume=" .. d, "quiet=true"}
  end
  local args = {}
  for i, a in ipairs(t.args) do args[i] = a end
  args[#args + 1] = "out=" .. d
  args[#args + 1] = "quiet=true"
  return "fresh", args
end

local function ensure_dir(path)
  local ok, err = tentacle.mkdir(path)
  if not ok then fail(err) end
end

local function write_state(dir, t, st)
  local ok, err = tentacle.write_json(state_path(dir, t), st)
  if not ok then fail(err) end
end

-- tentacle sweep DIR task I: run task I (0-based) as its plan says
local function run_task(dir, idtext)
  local m = load_manifest(dir)
  local id = math.tointeger(tonumber(idtext))
  local t = id and m.tasks[id + 1]
  if not t then fail(string.format("task '%s': %s has tasks 0 to %d", idtext, dir, #m.tasks - 1)) end
  host.orphan_signal()
  ensure_dir(dir .. "/state")
  ensure_dir(dir .. "/logs")
  local how, args = plan(dir, t)
  if how == "skip" then return 0 end
  local d = task_dir(dir, t)
  if how == "fresh" then
    ensure_dir(d)
    local ok, err = host.clear(d)
    if not ok then fail(err) end
  end
  local pid, pstart = host.pid()
  local st = {state = "running", how = how, host = host.hostname(), pid = pid, pid_start = pstart,
              started = host.now(), slurm_job = os.getenv("SLURM_JOB_ID"),
              slurm_array_job = os.getenv("SLURM_ARRAY_JOB_ID")}
  write_state(dir, t, st)
  local log = io.open(log_path(dir, t), "a")
  if log then
    log:write(string.format("== %s %s task %d on %s: %s\n", iso(st.started), how, t.id, st.host,
                            table.concat(args, " ")))
    log:close()
  end
  local code = host.run(m.protocol.file, args, log_path(dir, t))
  st.state, st.code, st.ended = "exited", code, host.now()
  write_state(dir, t, st)
  return code
end

-- ======================================================================
-- status

-- squeue's view of the sweep's Slurm jobs: array index -> state
local function slurm_states(dir)
  local jobs = tentacle.read_json(dir .. "/slurm.json")
  local states = {}
  if not jobs or #jobs == 0 or not in_path("squeue") then return states, jobs end
  local ids = {}
  for i, j in ipairs(jobs) do ids[i] = tostring(j.job) end
  local p = io.popen("squeue -h -r -j " .. table.concat(ids, ",") .. " -o '%i %K %T' 2>/dev/null")
  if p then
    for line in p:lines() do
      local _, k, state = line:match("^(%S+)%s+(%S+)%s+(%S+)")
      local idx = k and math.tointeger(tonumber(k))
      if idx then states[idx] = state end
    end
    p:close()
  end
  return states, jobs
end

local SLURM_RUNNING = {RUNNING = true, CONFIGURING = true, COMPLETING = true, SUSPENDED = true,
                       STOPPED = true, RESIZING = true, SIGNALING = true, STAGE_OUT = true}

--[[ status(dir, m [, cache]) -> list of {task, state, detail}: state is
done, running, pending (never started, or queued in Slurm), interrupted
(a checkpoint to resume from) or failed. cache (task name -> true) keeps
the done ones between calls. ]]
local function status(dir, m, cache)
  local sl = slurm_states(dir)
  local me = host.hostname()
  local out = {}
  for _, t in ipairs(m.tasks) do
    local state, detail
    if cache and cache[t.name] then
      state = "done"
    else
      local s = summary_of(dir, t)
      local st = read_state(dir, t)
      local q = sl[t.id]
      if s and s.complete == true then
        state = "done"
        if cache then cache[t.name] = true end
      elseif q and SLURM_RUNNING[q] then
        state, detail = "running", "slurm " .. q
      elseif q then
        state, detail = "pending", "slurm " .. q
      elseif st and st.state == "running" and st.host == me and host.alive(st.pid, st.pid_start) then
        state, detail = "running", "pid " .. tostring(st.pid)
      elseif exists(task_dir(dir, t) .. "/checkpoint.tt") and
             not (st and st.state == "exited" and st.code == 1) then
        state = "interrupted"
        detail = s and s.sweeps and string.format("checkpoint, %d sweeps done", s.sweeps)
                 or "checkpoint"
      elseif st then
        state = "failed"
        if st.state == "exited" then
          detail = string.format("exit %d, see %s", st.code, log_path(dir, t))
        else
          detail = "killed before its first checkpoint"
        end
      else
        state = "pending"
      end
    end
    out[#out + 1] = {task = t, state = state, detail = detail}
  end
  return out
end

local function count_states(list)
  local c = {done = 0, running = 0, pending = 0, interrupted = 0, failed = 0}
  for _, e in ipairs(list) do c[e.state] = c[e.state] + 1 end
  return c
end

local function show_status(dir)
  local m = load_manifest(dir)
  local list = status(dir, m)
  local c = count_states(list)
  print(string.format("sweep %s: protocol %s, %d tasks: %d done, %d running, %d pending, "
                      .. "%d interrupted, %d failed", dir, m.protocol.name, #m.tasks, c.done,
                      c.running, c.pending, c.interrupted, c.failed))
  local w = 4
  for _, e in ipairs(list) do w = math.max(w, #e.task.name) end
  print(string.format("  %4s  %-" .. w .. "s  %-11s  %s", "id", "task", "state", "detail"))
  for _, e in ipairs(list) do
    print(string.format("  %4d  %-" .. w .. "s  %-11s  %s", e.task.id, e.task.name, e.state,
                        e.detail or ""))
  end
  return 0
end

-- ======================================================================
-- merge

-- summary keys that are not results (bookkeeping, or different after a
-- resume: times, this invocation)
local SKIP = {protocol = true, version = true, invocation = true, wall_seconds = true,
              cpu_seconds = true, sweeps_per_second = true, interrupted = true, stopped = true,
              stage = true, stage_sweep = true, complete = true}
-- lists: their length is the result
local COUNT = {tubes = true, defects = true}
-- first in the tables, when present
local HEADLINE = {"tubes", "total_charge", "fraction_mean", "activity_fraction"}

local function flatten(summary)
  local r = {}
  local function walk(prefix, v)
    for k, x in pairs(v) do
      local key = prefix and (prefix .. "_" .. k) or k
      if not (prefix == nil and SKIP[k]) then
        if type(x) == "number" then
          r[key] = x
        elseif type(x) == "table" then
          if (prefix == nil and COUNT[k]) or #x > 0 then r[key] = #x
          else walk(key, x) end
        end
      end
    end
  end
  walk(nil, summary)
  return r
end

local function num_out(x)
  if x == nil then return "" end
  if math.type(x) == "integer" then return string.format("%d", x) end
  if x ~= x or x == math.huge or x == -math.huge then return "" end
  return string.format("%.17g", x)
end

local function csv_field(s)
  s = tostring(s)
  if s:find('[,"\n]') then return '"' .. s:gsub('"', '""') .. '"' end
  return s
end

local function write_csv(path, header, rows)
  local f, err = io.open(path .. ".tmp", "w")
  if not f then fail("cannot write " .. path .. ": " .. err) end
  local h = {}
  for i, c in ipairs(header) do h[i] = csv_field(c) end
  f:write(table.concat(h, ","), "\n")
  for _, row in ipairs(rows) do
    local t = {}
    for i, v in ipairs(row) do t[i] = csv_field(v) end
    f:write(table.concat(t, ","), "\n")
  end
  f:close()
  local ok, e = os.rename(path .. ".tmp", path)
  if not ok then fail("cannot write " .. path .. ": " .. e) end
end

local function result_columns(per_task)
  local all, seen = {}, {}
  for _, r in pairs(per_task) do
    for k in pairs(r) do
      if not seen[k] then seen[k] = true all[#all + 1] = k end
    end
  end
  table.sort(all)
  local cols = {}
  for _, k in ipairs(HEADLINE) do if seen[k] then cols[#cols + 1] = k end end
  local head = {}
  for _, k in ipairs(HEADLINE) do head[k] = true end
  for _, k in ipairs(all) do if not head[k] then cols[#cols + 1] = k end end
  return cols
end

--[[ merge(dir [, quiet]) -> complete, total: results.csv (a row per task:
id, task, the axes, seed, status, the scalar results of summary.json;
results empty unless complete), aggregate.csv (a row per grid point:
the axes, count (complete replicas), missing, then mean, sd, sem of each
result over the complete replicas) and sweep.md ]]
local function merge(dir, quiet)
  local m = load_manifest(dir)
  local list = status(dir, m)
  local per_task = {}
  for _, e in ipairs(list) do
    if e.state == "done" then
      local s = summary_of(dir, e.task)
      if s then per_task[e.task.id] = flatten(s) end
    end
  end
  local axes, is_axis = {}, {}
  for i, ax in ipairs(m.spec.axes) do axes[i] = ax.name is_axis[ax.name] = true end
  -- a result named like an axis (sweeps) becomes summary_<name>
  for _, r in pairs(per_task) do
    for k in pairs(is_axis) do
      if r[k] ~= nil then r["summary_" .. k], r[k] = r[k], nil end
    end
  end
  local cols = result_columns(per_task)
  local header = {"id", "task"}
  for _, a in ipairs(axes) do header[#header + 1] = a end
  header[#header + 1] = "seed"
  header[#header + 1] = "status"
  for _, c in ipairs(cols) do header[#header + 1] = c end
  local rows = {}
  local points, order = {}, {}
  local incomplete = {}
  for _, e in ipairs(list) do
    local t = e.task
    local row = {tostring(t.id), t.name}
    local key = {}
    for _, a in ipairs(axes) do row[#row + 1] = t.params[a] key[#key + 1] = t.params[a] end
    row[#row + 1] = tostring(t.seed)
    row[#row + 1] = e.state
    local r = per_task[t.id]
    for _, c in ipairs(cols) do row[#row + 1] = r and num_out(r[c]) or "" end
    rows[#rows + 1] = row
    local k = table.concat(key, "\0")
    if not points[k] then
      points[k] = {values = key, results = {}, missing = {}}
      order[#order + 1] = k
    end
    if r then
      table.insert(points[k].results, r)
    else
      table.insert(points[k].missing, t)
      incomplete[#incomplete + 1] = e
    end
  end
  write_csv(dir .. "/results.csv", header, rows)

  -- the aggregate
  local ah = {}
  for _, a in ipairs(axes) do ah[#ah + 1] = a end
  ah[#ah + 1] = "count"
  ah[#ah + 1] = "missing"
  for _, c in ipairs(cols) do
    ah[#ah + 1] = c .. "_mean"
    ah[#ah + 1] = c .. "_sd"
    ah[#ah + 1] = c .. "_sem"
  end
  local arows = {}
  local stats = {}
  for pi, k in ipairs(order) do
    local p = points[k]
    local row = {}
    for _, v in ipairs(p.values) do row[#row + 1] = v end
    row[#row + 1] = tostring(#p.results)
    row[#row + 1] = tostring(#p.missing)
    stats[pi] = {}
    for _, c in ipairs(cols) do
      local n, sum = 0, 0.0
      for _, r in ipairs(p.results) do
        if r[c] then n, sum = n + 1, sum + r[c] end
      end
      local mean, sd, sem
      if n > 0 then
        mean = sum / n
        if n > 1 then
          local ss = 0.0
          for _, r in ipairs(p.results) do if r[c] then ss = ss + (r[c] - mean) ^ 2 end end
          sd = math.sqrt(ss / (n - 1))
          sem = sd / math.sqrt(n)
        end
      end
      stats[pi][c] = {mean = mean, sd = sd, sem = sem, n = n}
      row[#row + 1] = num_out(mean)
      row[#row + 1] = num_out(sd)
      row[#row + 1] = num_out(sem)
    end
    arows[#arows + 1] = row
  end
  write_csv(dir .. "/aggregate.csv", ah, arows)

  -- sweep.md: the headline results per grid point
  local show = {}
  for _, c in ipairs(HEADLINE) do
    for _, x in ipairs(cols) do if x == c then show[#show + 1] = c end end
  end
  if #show == 0 then
    for _, c in ipairs{"energy_total", "area", "volume"} do
      for _, x in ipairs(cols) do if x == c then show[#show + 1] = c end end
    end
  end
  if #show == 0 then
    for i = 1, math.min(3, #cols) do show[i] = cols[i] end
  end
  -- the table's columns: the axes with more than one value
  local vary = {}
  for i, ax in ipairs(m.spec.axes) do vary[i] = #ax.values > 1 end
  local md = {}
  md[#md + 1] = string.format("# Sweep %s\n", m.protocol.name)
  local spec = {}
  for _, ax in ipairs(m.spec.axes) do spec[#spec + 1] = ax.name .. " = " .. table.concat(ax.values, ", ") end
  spec[#spec + 1] = "seeds " .. seeds_text(m.spec.seeds)
  md[#md + 1] = string.format("Protocol `%s`; %s; %d tasks, %d complete. Mean +- standard error "
                              .. "over the complete replicas (results.csv, aggregate.csv).\n",
                              m.protocol.file:match("[^/]*$"), table.concat(spec, "; "), #m.tasks,
                              #m.tasks - #incomplete)
  local h1, h2 = {}, {}
  for i, a in ipairs(axes) do if vary[i] then h1[#h1 + 1] = a h2[#h2 + 1] = "---" end end
  h1[#h1 + 1] = "replicas" h2[#h2 + 1] = "---:"
  for _, c in ipairs(show) do h1[#h1 + 1] = c h2[#h2 + 1] = "---:" end
  md[#md + 1] = "| " .. table.concat(h1, " | ") .. " |"
  md[#md + 1] = "| " .. table.concat(h2, " | ") .. " |"
  for pi, k in ipairs(order) do
    local p = points[k]
    local cells = {}
    for i, v in ipairs(p.values) do if vary[i] then cells[#cells + 1] = v end end
    cells[#cells + 1] = #p.missing > 0 and string.format("%d of %d", #p.results,
                                                         #p.results + #p.missing)
                        or tostring(#p.results)
    for _, c in ipairs(show) do
      local s = stats[pi][c]
      if not s.mean then cells[#cells + 1] = "-"
      elseif s.sem then cells[#cells + 1] = string.format("%.4g +- %.2g", s.mean, s.sem)
      else cells[#cells + 1] = string.format("%.4g", s.mean) end
    end
    md[#md + 1] = "| " .. table.concat(cells, " | ") .. " |"
  end
  if #incomplete > 0 then
    md[#md + 1] = "\nIncomplete tasks (not in the means):\n"
    for _, e in ipairs(incomplete) do
      md[#md + 1] = string.format("- %s: %s%s", e.task.name, e.state,
                                  e.detail and (" (" .. e.detail .. ")") or "")
    end
  end
  local f = io.open(dir .. "/sweep.md", "w")
  if not f then fail("cannot write " .. dir .. "/sweep.md") end
  f:write(table.concat(md, "\n"), "\n")
  f:close()
  say(quiet, string.format("merge: %s/results.csv (%d tasks, %d complete), aggregate.csv "
                           .. "(%d points), sweep.md\n", dir, #m.tasks, #m.tasks - #incomplete,
                           #order))
  if #incomplete > 0 then
    local names = {}
    for i, e in ipairs(incomplete) do
      if i > 10 then names[#names + 1] = "..." break end
      names[#names + 1] = e.task.name .. " (" .. e.state .. ")"
    end
    say(quiet, "merge: incomplete, not averaged: " .. table.concat(names, ", ") .. "\n")
  end
  return #m.tasks - #incomplete, #m.tasks
end

-- ======================================================================
-- progress

local function progress_line(c, n, rate, left)
  local eta = rate > 0 and fmt_time(left / rate) or "?"
  return string.format("sweep: %d/%d done, %d running, %d failed%s, ETA %s", c.done, n, c.running,
                       c.failed, c.interrupted > 0 and string.format(", %d interrupted",
                                                                     c.interrupted) or "", eta)
end

-- a progress printer: p(list, final)
local function progress(quiet, n)
  local t0 = tentacle.clock()
  local done0
  local last, last_t = nil, -1e9
  local tty = host.isatty()
  return function(list, final)
    if quiet then return end
    local c = count_states(list)
    done0 = done0 or c.done
    local dt = tentacle.clock() - t0
    local rate = dt > 0 and (c.done - done0) / dt or 0
    local line = progress_line(c, n, rate, n - c.done - c.failed)
    if tty then
      io.stdout:write("\r", line, "\27[K", final and "\n" or "")
    else
      local key = string.format("%d %d %d %d", c.done, c.running, c.failed, c.interrupted)
      if final or key ~= last or tentacle.clock() - last_t > 60 then
        io.stdout:write(line, "\n")
        last, last_t = key, tentacle.clock()
      end
    end
    io.stdout:flush()
  end
end

-- ======================================================================
-- engines

local POLL = 0.25  -- seconds between looks at the task directories

local function todo_ids(dir, m)
  local ids = {}
  for _, e in ipairs(status(dir, m)) do
    if e.state ~= "done" then ids[#ids + 1] = e.task.id end
  end
  return ids
end

-- watch a child process (pid) until it ends, showing progress; signals
-- to the sweep are passed on once as fwd (unless the terminal sent them
-- to the whole group already). -> exit status, caught signal
local function watch(dir, m, pid, fwd, show, cache)
  local forwarded = false
  local pause = 0.01  -- short tasks end at once; long ones are looked at every POLL
  while true do
    local code = host.wait(pid, false)
    local sig, tty = host.caught()
    if sig and not forwarded then
      forwarded = true
      if not tty then host.signal(pid, fwd) end
    end
    if code then return code, sig end
    show(status(dir, m, cache))
    host.sleep(pause)
    pause = math.min(POLL, 2 * pause)
  end
end

local function engine_parallel(dir, m, o, ids, show, cache)
  local cmd = {"parallel", "--will-cite", "--jobs", tostring(o.jobs), "--joblog",
               "+" .. dir .. "/parallel.joblog", "--termseq", "TERM,60000,KILL,25", "--halt",
               "never", "-q", host.exe(), "sweep", dir, "task", "{}", ":::"}
  for _, id in ipairs(ids) do cmd[#cmd + 1] = tostring(id) end
  local pid, err = host.spawn(cmd, dir .. "/logs/parallel.out")
  if not pid then fail(err) end
  local code, sig = watch(dir, m, pid, "INT", show, cache)
  return sig and 130 or code
end

local function engine_serial(dir, m, _, ids, show, cache)
  local worst = 0
  for _, id in ipairs(ids) do
    if host.caught() then return 130 end
    local pid, err = host.spawn({host.exe(), "sweep", dir, "task", tostring(id)})
    if not pid then fail(err) end
    local code, sig = watch(dir, m, pid, "TERM", show, cache)
    if sig then return 130 end
    if code ~= 0 then worst = 1 end
  end
  return worst
end

-- "0-2,5,7-9" from sorted ids
local function array_ranges(ids)
  local parts = {}
  local i = 1
  while i <= #ids do
    local j = i
    while j < #ids and ids[j + 1] == ids[j] + 1 do j = j + 1 end
    parts[#parts + 1] = i == j and tostring(ids[i]) or (ids[i] .. "-" .. ids[j])
    i = j + 1
  end
  return table.concat(parts, ",")
end

local function slurm_jobs_alive(jobs)
  local ids = {}
  for i, j in ipairs(jobs) do ids[i] = tostring(j) end
  local p = io.popen("squeue -h -r -j " .. table.concat(ids, ",") .. " -o '%i' 2>/dev/null")
  local n = 0
  if p then
    for _ in p:lines() do n = n + 1 end
    p:close()
  end
  return n > 0
end

local function engine_slurm(dir, m, o, ids, show, cache)
  local script = dir .. "/sweep.sbatch"
  local lines = {"#!/bin/sh",
                 "# tentacle sweep: one array task per sweep task (its index is the task id)",
                 "#SBATCH --job-name=tentacle-" .. m.protocol.name,
                 "#SBATCH --array=" .. array_ranges(ids) .. (o.slurm_max and ("%" .. o.slurm_max) or ""),
                 "#SBATCH --output=" .. dir .. "/logs/slurm-%A_%a.out",
                 "#SBATCH --ntasks=1"}
  if o.slurm_partition then lines[#lines + 1] = "#SBATCH --partition=" .. o.slurm_partition end
  if o.slurm_time then lines[#lines + 1] = "#SBATCH --time=" .. o.slurm_time end
  if o.slurm_mem then lines[#lines + 1] = "#SBATCH --mem=" .. o.slurm_mem end
  lines[#lines + 1] = "exec " .. shell_quote(host.exe()) .. " sweep " .. shell_quote(dir) ..
                      " task \"$SLURM_ARRAY_TASK_ID\""
  local f = io.open(script, "w")
  if not f then fail("cannot write " .. script) end
  f:write(table.concat(lines, "\n"), "\n")
  f:close()
  local cmd = "sbatch --parsable " .. (o.slurm_args or "") .. " " .. shell_quote(script) .. " 2>&1"
  local p = io.popen(cmd)
  local text = p:read("a")
  local ok = p:close()
  local job = text:match("^(%d+)")
  if not ok or not job then fail("sbatch failed: " .. text:gsub("%s+$", "")) end
  local jobs = tentacle.read_json(dir .. "/slurm.json") or {}
  jobs[#jobs + 1] = {job = math.tointeger(tonumber(job)), tasks = array_ranges(ids),
                     submitted = iso(host.now()), script = script, args = o.slurm_args}
  local okw, err = tentacle.write_json(dir .. "/slurm.json", jobs)
  if not okw then fail(err) end
  say(o.quiet, string.format("sweep: submitted Slurm job %s (array %s); tentacle sweep %s status\n",
                             job, array_ranges(ids), dir))
  if not o.wait then return nil end
  while slurm_jobs_alive({job}) do
    if host.caught() then
      say(o.quiet, "\nsweep: stopped waiting; the Slurm job goes on (tentacle sweep " .. dir ..
                   " status)\n")
      return 130
    end
    show(status(dir, m, cache))
    host.sleep(1)
  end
  return 0
end

-- ======================================================================
-- tentacle sweep PROTOCOL.lua ...

--[[ every task's values checked as `tentacle check` does. Parameters are
checked one by one (type, range, choices), so a task passes when its grid
point passes with a good seed and its seed passes with a good grid point:
one check per grid point and one per seed once a good pair is found (the
first task's, usually). The failing tasks are counted exactly and the
first one is named with its own check's message. ]]
local function check_tasks(new, dir, tasks)
  local cache = {}
  local function check(values, seed)
    local args = {}
    for i = 1, #values do args[i] = values[i] end
    args[#args + 1] = "seed=" .. seed
    args[#args + 1] = "out=" .. dir .. "/check"
    args[#args + 1] = "quiet=true"
    local key = table.concat(args, "\0")
    if not cache[key] then
      local ok, err = host.check(new.protocol.file, args)
      cache[key] = {ok = ok, err = err}
    end
    return cache[key].ok, cache[key].err
  end
  -- the grid points (the task's values without seed=) and the seeds, in
  -- task order
  local points, seeds, point_of, by_key, seed_seen = {}, {}, {}, {}, {}
  for _, t in ipairs(tasks) do
    local values = {table.unpack(t.args, 1, #t.args - 1)}
    local key = table.concat(values, "\0")
    if not by_key[key] then by_key[key] = values points[#points + 1] = values end
    point_of[t] = by_key[key]
    if not seed_seen[t.seed] then seed_seen[t.seed] = true seeds[#seeds + 1] = t.seed end
  end
  -- a good pair: along the first seed, then along the first point, then anywhere
  local gp, gs
  local function try(p, s)
    if not gp and check(p, s) then gp, gs = p, s end
  end
  for _, p in ipairs(points) do try(p, seeds[1]) end
  for _, s in ipairs(seeds) do try(points[1], s) end
  for _, p in ipairs(points) do for _, s in ipairs(seeds) do try(p, s) end end
  local bad, first = 0, nil
  for _, t in ipairs(tasks) do
    local ok, err = false, nil
    if gp then
      ok, err = check(point_of[t], gs)
      if ok then ok, err = check(gp, t.seed) end
    end
    if not ok then
      bad = bad + 1
      if not first then
        local own_ok, own_err = check(point_of[t], t.seed)
        if not own_ok then err = own_err end
        err = (err:match("^(.-)\nstack traceback:") or err):gsub("^[^\n]-:%d+: ", "")
        local vals = {}
        for _, ax in ipairs(new.spec.axes) do vals[#vals + 1] = ax.name .. "=" .. t.params[ax.name] end
        vals[#vals + 1] = "seed=" .. t.seed
        first = string.format("task %d (%s): %s", t.id, table.concat(vals, " "), err)
      end
    end
  end
  if bad > 0 then
    fail(string.format("%s%s; nothing started", first,
                       bad > 1 and string.format(" (and %d more tasks fail the check)", bad - 1)
                       or ""))
  end
end

local function run_sweep(list)
  local new, o = parse_spec(list)
  local tasks = expand(new.spec)
  local dir = o.out:gsub("/+$", "")
  if dir == "" then dir = "/" end
  check_tasks(new, dir, tasks)
  -- an existing DIR: the same sweep, or refused
  local old
  if exists(manifest_path(dir)) then
    old = load_manifest(dir)
    local diff = spec_difference(old, new)
    if diff then
      fail(string.format("%s holds another sweep (%s): use another out=DIR, or remove it",
                         manifest_path(dir), diff))
    end
  elseif host.isdir(dir) then
    local p = io.popen("ls -A " .. shell_quote(dir))
    local any = p:read("l")
    p:close()
    if any then fail(dir .. " exists and is not a sweep directory (no sweep.json): use another out=DIR") end
  end
  if o.dry then
    print(string.format("sweep: %d tasks of %s%s (dry run: nothing written)", #tasks,
                        new.protocol.name, old and (", " .. dir .. " holds this sweep") or ""))
    for _, t in ipairs(tasks) do print(string.format("  %4d  %s  %s", t.id, t.name, table.concat(t.args, " "))) end
    return 0
  end
  ensure_dir(dir)
  dir = assert(host.realpath(dir))
  if not old then
    local manifest = {format = FORMAT, protocol = new.protocol, spec = new.spec, args = list,
                      created = iso(host.now()), version = tentacle.version, tasks = tasks}
    local ok, err = tentacle.write_json(manifest_path(dir), manifest)
    if not ok then fail(err) end
  end
  local m = load_manifest(dir)
  ensure_dir(dir .. "/state")
  ensure_dir(dir .. "/logs")
  local list0 = status(dir, m)
  local running = {}
  for _, e in ipairs(list0) do
    if e.state == "running" or (e.state == "pending" and e.detail) then
      running[#running + 1] = e.task.name .. " (" .. (e.detail or e.state) .. ")"
    end
  end
  if #running > 0 then
    fail(string.format("%d tasks of %s are still running or queued: %s%s; wait for them "
                       .. "(tentacle sweep %s status)", #running, dir, running[1],
                       #running > 1 and ", ..." or "", dir))
  end
  local c = count_states(list0)
  local ids = todo_ids(dir, m)
  say(o.quiet, string.format("sweep: %d tasks of %s in %s: %d done, %d to run (engine=%s%s)\n",
                             #m.tasks, m.protocol.name, dir, c.done, #ids, o.engine,
                             o.engine == "slurm" and "" or (", jobs=" .. (o.engine == "serial" and 1 or o.jobs))))
  local code = 0
  local cache = {}
  local show = progress(o.quiet, #m.tasks)
  if #ids > 0 then
    host.catch()
    if o.engine == "parallel" then code = engine_parallel(dir, m, o, ids, show, cache)
    elseif o.engine == "serial" then code = engine_serial(dir, m, o, ids, show, cache)
    else
      code = engine_slurm(dir, m, o, ids, show, cache)
      if code == nil then return 0 end  -- submitted, not waiting
    end
  end
  local final = status(dir, m, cache)
  show(final, true)
  merge(dir, o.quiet)
  local fc = count_states(final)
  if code == 130 then
    say(o.quiet, "sweep: interrupted; run the same command again to continue\n")
    return 130
  end
  if fc.done < #m.tasks then
    io.stderr:write(string.format("tentacle: sweep: %d of %d tasks not complete (tentacle sweep %s status)\n",
                                  #m.tasks - fc.done, #m.tasks, dir))
    return 1
  end
  return 0
end

-- ======================================================================

local function main()
  local list = {}
  for i = 1, argv.n do list[i] = argv[i] end
  if #list >= 2 and host.isdir(list[1]) and not list[2]:find("=") then
    local dir = list[1]:gsub("/+$", "")
    local cmd = list[2]
    if cmd == "run" then
      -- the manifest's spec again, with the options of its first command
      -- (engine, jobs, slurm_*, ...) unless given here (all of them when
      -- engine= is given)
      local m = load_manifest(dir)
      local again = {m.protocol.file}
      for _, ax in ipairs(m.spec.axes) do
        again[#again + 1] = ax.name .. "=" .. table.concat(ax.values, ",")
      end
      again[#again + 1] = "seeds=" .. seeds_text(m.spec.seeds)
      again[#again + 1] = "out=" .. dir
      local given = {}
      for i = 3, #list do
        local name = list[i]:match("^([%w_]+)=")
        if not name or not OPTIONS[name] or name == "out" or name == "seeds" then
          fail("tentacle sweep DIR run: only options may be given (engine, jobs, quiet, wait, "
               .. "dry, slurm_*), got '" .. list[i] .. "'")
        end
        given[name] = true
        again[#again + 1] = list[i]
      end
      for _, a in ipairs(given.engine and {} or m.args or {}) do
        local name = a:match("^([%w_]+)=")
        if name and OPTIONS[name] and name ~= "out" and name ~= "seeds" and name ~= "dry" and
           not given[name] then
          again[#again + 1] = a
        end
      end
      return run_sweep(again)
    end
    if cmd == "status" and #list == 2 then return show_status(dir)
    elseif cmd == "merge" and #list == 2 then merge(dir) return 0
    elseif cmd == "task" and #list == 3 then return run_task(dir, list[3])
    end
    fail("usage: tentacle sweep DIR status | merge | run [options] | task I", 2)
  end
  return run_sweep(list)
end

local ok, res = xpcall(main, function(e)
  if type(e) == "table" and e.msg then return e end
  return debug.traceback(tostring(e), 2)
end)
if ok then return res end
if type(res) == "table" then
  io.stderr:write("tentacle: sweep: ", res.msg, "\n")
  return res.status
end
io.stderr:write("tentacle: sweep: internal error: ", res, "\n")
return 1
