--[[
run.lua: the run driver every protocol shares (require "tentacle.run").

  run.params() -> the declarations every run has (frame_every,
      frame_format, checkpoint_every, checkpoint_seconds, stop_after,
      picture_size, picture_view, and the observables' settings of
      tentacle.observe); a protocol appends them to its own
  run.run(sim, P [, Z] [, {stages =, hooks =, quiet =, on_sample =,
      summary =, c_ref =}]) -> result
      the stages (default: equilibrate with the activity off, then the
      production run with it on) and the whole run directory: series.csv,
      frames/ and run.pvd, checkpoint.tt (and resume=DIR), summary.json,
      final.png, the progress line
  run.sample(sim, stage, c_ref [, ctx]) -> one row of run.COLUMNS
      (with ctx, an observe.context, the observables' columns too)
  run.analyse(sim, c_ref) -> charged defects, tubes, total charge
  run.series(path, columns [, keep]) -> a CSV writer (tentacle.series)
  run.read_series(path) -> the rows of a series.csv
  run.fmt_time(seconds) -> "1h02m", "3m05s", "42s" (progress lines)

P is the table tentacle.params returned; the driver reads P.out,
P.equilibrate and P.sweeps (the default stages), P.sample_every, P.quiet,
the run.params() settings and, for the tube detector's curvature, P.c_perp
when it is positive (opts.c_ref instead when given). Z, when given, is the
body plan of tentacle.hydra (the observables' body frame and apex).
]]
local tentacle = require "tentacle"
local observe = require "tentacle.observe"
local csv = require "tentacle.series"

local run = {}

run.series = csv.writer
run.read_series = csv.read

-- series.csv: energies in kT, area a0^2, volume a0^3, acceptance ratios
-- since the start of the run (the counters travel in checkpoints); tubes,
-- defects (charged ones) and charge (their total, in units) are empty
-- without directors; then the observables of observe.COLUMNS
-- (docs/observables.md)
run.COLUMNS = {"sweep", "stage", "e_bend", "e_par", "e_perp", "e_ll", "e_volume",
               "e_pressure", "e_total", "nplus", "fraction", "A", "acc_shift", "acc_rotate",
               "acc_flip", "area", "volume", "tubes", "defects", "charge"}
for _, c in ipairs(observe.COLUMNS) do run.COLUMNS[#run.COLUMNS + 1] = c end

-- the charged defects and the tubes now (nil, nil without directors);
-- tubes are looked for at curvature c_ref (1/a0)
function run.analyse(sim, c_ref)
  local all, total = sim:defects()
  if not all then return nil, nil end
  local defects = {}
  for _, d in ipairs(all) do
    if d.charge ~= 0 then defects[#defects + 1] = d end
  end
  local tubes = sim:tubes{c_ref = c_ref or 1}
  return defects, tubes, total
end

-- one row of the standard columns; c_ref as for run.analyse; with ctx
-- (observe.context) also the observables' columns, and ctx logs events
function run.sample(sim, stage, c_ref, ctx)
  local e, a, act = sim:energy(), sim:acceptance(), sim:activity_info()
  local defects, tubes, charge, cols
  if ctx then
    local r
    r, cols = ctx:sample(sim, c_ref)
    defects, tubes, charge = r.defects, r.tubes, r.total_charge
    if not defects then tubes = nil end
  else
    defects, tubes, charge = run.analyse(sim, c_ref)
  end
  local row = {sweep = sim:sweeps(), stage = stage, e_bend = e.bend, e_par = e.par,
               e_perp = e.perp, e_ll = e.ll, e_volume = e.volume, e_pressure = e.pressure,
               e_total = e.total, nplus = act and act.nplus or 0,
               fraction = act and act.fraction or 0, A = act and act.A or 0,
               acc_shift = a.shift, acc_rotate = a.rotate, acc_flip = a.flip,
               area = sim:area(), volume = sim:volume(), tubes = tubes and #tubes,
               defects = defects and #defects, charge = charge}
  for k, v in pairs(cols or {}) do row[k] = v end
  return row
end

-- the output and checkpoint parameters every run has (tentacle.hydra's
-- declare adds them; other protocols append run.params() to their
-- declarations)
function run.params()
  local decl = {
    {"frame_every", "integer", 1000, "sweeps",
     "VTU frame interval within a stage (frames also at the start and at each stage end; 0: none)",
     min = 0},
    {"frame_format", "string", "binary", "", "VTU encoding (binary: appended, zlib-compressed)",
     choices = {"binary", "ascii"}},
    {"checkpoint_every", "integer", 10000, "sweeps", "checkpoint interval within a stage (0: off)",
     min = 0},
    {"checkpoint_seconds", "number", 600, "s", "also checkpoint after this much wall time (0: off)",
     min = 0, runtime = true},
    {"stop_after", "integer", 0, "sweeps",
     "end this invocation after this many sweeps of the run, with a checkpoint (0: run to the end)",
     min = 0, runtime = true},
    {"picture_size", "integer", 800, "px", "width and height of final.png", min = 16, max = 8192},
    {"picture_view", "string", "front", "", "viewpoint of final.png (front: along +y, z up)",
     choices = {"front", "side", "top", "iso"}},
  }
  for _, d in ipairs(observe.params()) do decl[#decl + 1] = d end
  return decl
end

-- the host's position in the run, as the checkpoint's blob: "key value"
-- lines (integers, or comma lists of integers; floats in %.17g)
local BLOB_VERSION = 1

local function encode_position(pos)
  local keys = {}
  for k in pairs(pos) do keys[#keys + 1] = k end
  table.sort(keys)
  local out = {}
  for _, k in ipairs(keys) do
    local v = pos[k]
    if type(v) == "table" then
      local t = {}
      for i, x in ipairs(v) do t[i] = string.format("%d", x) end
      v = "[" .. table.concat(t, ",") .. "]"
    elseif math.type(v) == "float" then
      v = string.format("%.17g", v)
    else
      v = tostring(v)
    end
    out[#out + 1] = k .. " " .. v
  end
  return table.concat(out, "\n") .. "\n"
end

local function decode_position(blob, path)
  local pos = {}
  for k, v in blob:gmatch("([%w_]+) ([^\n]*)\n") do
    if k:sub(1, 3) == "id_" then
      pos[k] = v  -- the run's identity: compared as text
    elseif v:sub(1, 1) == "[" then
      local t = {}
      for x in v:gmatch("%-?%d+") do t[#t + 1] = math.tointeger(tonumber(x)) end
      pos[k] = t
    else
      pos[k] = math.tointeger(tonumber(v)) or tonumber(v) or v
    end
  end
  if pos.blob ~= BLOB_VERSION or not pos.stage or not pos.k or not pos.rows then
    error(path .. ": the checkpoint does not hold a position of this run helper", 0)
  end
  return pos
end

-- the identity of the run (tentacle.run_info().identity: the protocol and
-- every parameter that changes the results) with P's values, as the
-- blob's id_<name> entries; a resume compares them with the checkpoint's
local function identity(P, info)
  local id = {}
  for k, text in pairs(info and info.identity or {}) do
    local v = P[k]
    if v == nil then v = text
    elseif math.type(v) == "float" then v = string.format("%.17g", v)
    else v = tostring(v) end
    id["id_" .. k] = (v:gsub("\n", "\\n"))
  end
  return id
end

local function check_identity(pos, id, path)
  local diff, have = {}, false
  for k in pairs(pos) do if k:sub(1, 3) == "id_" then have = true end end
  if not have then return end  -- a checkpoint from before identities were kept
  local keys, seen = {}, {}
  for k in pairs(id) do keys[#keys + 1] = k seen[k] = true end
  for k in pairs(pos) do if k:sub(1, 3) == "id_" and not seen[k] then keys[#keys + 1] = k end end
  table.sort(keys)
  for _, k in ipairs(keys) do
    if pos[k] ~= id[k] then
      diff[#diff + 1] = string.format("%s %s there, %s here", k:sub(4), pos[k] or "(none)",
                                      id[k] or "(none)")
    end
  end
  if #diff > 0 then
    tentacle.fatal(path .. ": the checkpoint belongs to another run (" .. table.concat(diff, "; ") ..
          "); it cannot continue this one")
  end
end

function run.fmt_time(t)
  if not (t >= 0 and t < 1e9) then return "?" end
  t = math.floor(t + 0.5)
  if t >= 3600 then return string.format("%dh%02dm", t // 3600, t % 3600 // 60) end
  if t >= 60 then return string.format("%dm%02ds", t // 60, t % 60) end
  return string.format("%ds", t)
end

--[[ run.run(sim, P [, Z] [, opts]) -> result. The stages (opts.stages, a
list of {name, sweeps, activity}; default 'equilibrate' (P.equilibrate
sweeps, activity off) then 'grow' (P.sweeps, activity on when there is
one)) with the full run directory in P.out:

  series.csv       a row every P.sample_every sweeps of a stage
  events.csv       the defect and tube events between those samples,
  defects.csv      each sample's tracked defects, each sample's tubes
  tubes.csv        (tentacle.observe; docs/observables.md)
  frames/*.vtu     frames at the start, every P.frame_every sweeps of a
  run.pvd          stage and at each stage end; the collection by sweep
  checkpoint.tt    every P.checkpoint_every sweeps of a stage, every
                   P.checkpoint_seconds, on SIGINT/SIGTERM, after
                   P.stop_after sweeps of the run, and at the end
  summary.json     at the end of the invocation
  final.png        the final surface (activity colours)

With resume=DIR (tentacle.run_info().resume) the sim, rebuilt by the
script, is replaced by the checkpoint in P.out (required when P.out is
DIR, optional in a sub-directory of it: a missing one starts afresh), the
completed stages are skipped and the current one continues where the
checkpoint left it; series.csv keeps its rows up to the checkpoint. A
progress line goes to stderr unless P.quiet. opts.hooks ({every =, fn =
fn(sim, k)} or {seconds =, fn =}) run in every stage before the run's
own (frames, checkpoints); opts.on_sample(row) sees every row;
opts.summary(summary, sim) may add to summary.json.
result: {sweeps (this invocation), total (sim:sweeps()), complete,
interrupted, stopped, seconds (wall, this invocation), summary}. ]]
function run.run(sim, P, Z, opts)
  opts = opts or {}
  local inv0 = tentacle.clock()
  local wall0, cpu0 = inv0, os.clock()
  local out = P.out
  local ckpt = out .. "/checkpoint.tt"
  local stages = opts.stages or {
    {name = "equilibrate", sweeps = P.equilibrate, activity = false},
    {name = "grow", sweeps = P.sweeps, activity = sim:activity_info() ~= nil},
  }
  local sweeps_list = {}
  for i, st in ipairs(stages) do sweeps_list[i] = st.sweeps end

  -- where the run stands: fresh, or the checkpoint's position
  local pos = {blob = BLOB_VERSION, stage = 1, k = 0, rows = 0, frames = {}, wall = 0.0,
               cpu = 0.0, sweeps = sweeps_list}
  local info = tentacle.run_info()
  local id = identity(P, info)
  for k, v in pairs(id) do pos[k] = v end
  local resumed = false
  if info and info.resume then
    local f = io.open(ckpt, "rb")
    if f then
      f:close()
      local blob, err = sim:restore(ckpt)
      if not blob then tentacle.fatal("cannot resume: " .. err) end
      pos = decode_position(blob, ckpt)
      check_identity(pos, id, ckpt)
      for k, v in pairs(id) do pos[k] = v end
      if #pos.sweeps ~= #stages then
        error(ckpt .. ": the checkpoint's run has " .. #pos.sweeps .. " stages, this one " ..
              #stages, 0)
      end
      for i = 1, #stages do
        if pos.sweeps[i] ~= stages[i].sweeps then
          error(string.format("%s: stage %d of the checkpoint's run has %d sweeps, this one %d",
                              ckpt, i, pos.sweeps[i], stages[i].sweeps), 0)
        end
      end
      resumed = true
    elseif out == info.resume then
      tentacle.fatal("cannot resume: " .. ckpt .. " does not exist (the run ended before its first " ..
            "checkpoint): start it again with the same parameters and overwrite=1")
    end
  end
  -- a non-finite energy (a coefficient such as kappa = 1e308) is refused
  -- before anything runs
  local function energy_problem(s)
    local e = s:energy()
    if e.total == e.total and e.total > -math.huge and e.total < math.huge then return nil end
    local bad = {}
    for _, k in ipairs{"bend", "par", "perp", "ll", "volume", "pressure"} do
      if not (e[k] == e[k] and e[k] > -math.huge and e[k] < math.huge) then
        bad[#bad + 1] = k .. " " .. tostring(e[k])
      end
    end
    return string.format("the energy is not finite at sweep %d (%s): a coefficient is too " ..
                         "large for double precision", s:sweeps(), table.concat(bad, ", "))
  end
  local bad_energy = energy_problem(sim)
  if bad_energy then tentacle.fatal("tentacle.run: " .. bad_energy) end

  local function result(extra)
    local r = {sweeps = 0, total = sim:sweeps(), complete = pos.stage > #stages,
               interrupted = false, stopped = false, seconds = tentacle.clock() - inv0}
    for k, v in pairs(extra or {}) do r[k] = v end
    return r
  end
  if resumed and pos.stage > #stages then
    local sm = tentacle.read_json(out .. "/summary.json")
    if sm and sm.complete then
      if not P.quiet then io.stderr:write(out .. ": the run is already complete\n") end
      return result()
    end
    -- the sweeps are done but an output after them failed: finish those
  end
  local sweeps0 = sim:sweeps()

  -- the first failed output (a full disk, an unwritable file) or bad
  -- energy ends the stage (a callback returning false) and the run: no
  -- checkpoint after it, a summary saying so, an error at the end
  local failure
  local function fail(msg)
    failure = failure or msg
    return false
  end
  local last_ckpt  -- sweep of the last checkpoint written (this invocation or the one resumed)
  if resumed then last_ckpt = sim:sweeps() end

  if P.frame_every > 0 then
    local ok, err = tentacle.mkdir(out .. "/frames")
    if not ok then error(out .. "/frames: " .. tostring(err), 0) end
  end
  local series = run.series(out .. "/series.csv", run.COLUMNS, resumed and pos.rows or nil)
  local ctx = observe.context(P, Z, out, resumed and pos.obs or nil)

  -- frames and the collection
  local frame_names, frame_times = {}, {}
  local function write_pvd()
    local ok, err = tentacle.write_pvd(out .. "/run.pvd", frame_names, frame_times)
    if not ok then return fail(err) end
    return true
  end
  local function list_frame(sweep)
    frame_names[#frame_names + 1] = string.format("frames/frame_%08d.vtu", sweep)
    frame_times[#frame_times + 1] = sweep
  end
  for _, sw in ipairs(pos.frames) do list_frame(sw) end
  local function frame(s)
    if P.frame_every == 0 or failure then return not failure end
    local sw = s:sweeps()
    if pos.frames[#pos.frames] == sw then return true end
    local name = string.format("frames/frame_%08d.vtu", sw)
    local ok, err = s:write_vtu(out .. "/" .. name, {ascii = P.frame_format == "ascii"})
    if not ok then return fail(err) end
    pos.frames[#pos.frames + 1] = sw
    list_frame(sw)
    return write_pvd()
  end
  if resumed and (P.frame_every > 0 or #frame_names > 0) then write_pvd() end

  -- checkpoints
  local function checkpoint(s)
    if failure then return false end
    pos.rows = series.rows
    pos.obs = ctx:rows()
    pos.wall = pos.wall + (tentacle.clock() - wall0)
    pos.cpu = pos.cpu + (os.clock() - cpu0)
    wall0, cpu0 = tentacle.clock(), os.clock()
    local ok, err = s:checkpoint(ckpt, encode_position(pos))
    if not ok then return fail(err) end
    last_ckpt = s:sweeps()
    return true
  end

  -- progress
  local quiet = P.quiet or opts.quiet
  local tty = tentacle.isatty()
  local last_row

  local c_ref = opts.c_ref or (P.c_perp or 0) > 0 and P.c_perp or 1
  local total_run, before = 0, {}
  for i, st in ipairs(stages) do before[i] = total_run; total_run = total_run + st.sweeps end
  local interrupted, stopped = false, false
  if not resumed then
    frame(sim)
    checkpoint(sim)  -- a kill from the first sweep on can be resumed
  end

  for i = pos.stage, #stages do
    local st = stages[i]
    local start = (i == pos.stage) and pos.k or 0
    pos.stage, pos.k = i, start
    local upto = st.sweeps
    if P.stop_after and P.stop_after > 0 then
      upto = math.max(start, math.min(st.sweeps, P.stop_after - before[i]))
    end
    local hooks = {}
    for _, h in ipairs(opts.hooks or {}) do hooks[#hooks + 1] = h end
    if P.frame_every > 0 then hooks[#hooks + 1] = {every = P.frame_every, fn = frame} end
    if P.checkpoint_every > 0 then
      hooks[#hooks + 1] = {every = P.checkpoint_every, fn = function(s, k)
        pos.k = k
        return checkpoint(s)
      end}
    end
    if P.checkpoint_seconds > 0 then
      hooks[#hooks + 1] = {seconds = P.checkpoint_seconds, fn = function(s, k)
        pos.k = k
        return checkpoint(s)
      end}
    end
    local t_stage, k_stage = tentacle.clock(), start
    local function progress(s, k, final)
      local dt = tentacle.clock() - t_stage
      local rate = dt > 0 and (k - k_stage) / dt or 0
      local act = s:activity_info()
      local line = string.format("%-11s %9d / %d sweeps  %7.1f sweeps/s  ETA %-7s  N+ %d",
        st.name, k, st.sweeps, rate, rate > 0 and run.fmt_time((st.sweeps - k) / rate) or "?",
        act and act.nplus or 0)
      if last_row and last_row.tubes then line = line .. string.format("  tubes %d", last_row.tubes) end
      if tty then
        io.stderr:write("\r", line, "\27[K", final and "\n" or "")
      else
        io.stderr:write(line, "\n")
      end
      io.stderr:flush()
    end
    if not quiet and upto > start then
      if tty then
        hooks[#hooks + 1] = {seconds = 0.5, fn = function(s, k) progress(s, k) end}
      else
        local step = math.max(1, -(-st.sweeps // 10))
        hooks[#hooks + 1] = {every = step, fn = function(s, k) if k < st.sweeps then progress(s, k) end end}
      end
    end
    local k, intr = start, false
    if failure then break end
    if upto > start then
      k, intr = sim:run{
        sweeps = upto, start = start, activity = st.activity, hooks = hooks,
        every = P.sample_every,
        sample = function(s)
          if failure then return false end
          local e_bad = energy_problem(s)
          if e_bad then return fail(e_bad) end
          local row = run.sample(s, st.name, c_ref, ctx)
          if opts.on_sample then opts.on_sample(row) end
          local ok, err = series:try_row(row)
          if not ok then return fail(err) end
          last_row = row
        end}
    end
    if not quiet and upto > start then progress(sim, k, true) end
    pos.k = k
    if failure then break end
    if intr then interrupted = true break end
    if k < st.sweeps then stopped = true break end
    frame(sim)  -- the end of the stage
    pos.stage, pos.k = i + 1, 0
    if i < #stages then checkpoint(sim) end  -- (the last one comes below)
  end
  if not interrupted and not stopped and not failure then pos.stage, pos.k = #stages + 1, 0 end
  checkpoint(sim)
  local closed, close_err = series:try_close()
  if not closed then fail(close_err) end
  ctx:close()

  -- the summary and the picture
  local wall = pos.wall  -- every invocation's, this one included (checkpoint added it)
  local done = sim:sweeps() - sweeps0
  local seconds = tentacle.clock() - inv0
  local e, a, act = sim:energy(), sim:acceptance(), sim:activity_info()
  local summary = {
    protocol = info and info.protocol or "?", version = tentacle.version,
    complete = pos.stage > #stages and not failure, interrupted = interrupted, stopped = stopped,
    failed = failure, last_checkpoint = last_ckpt,
    sweeps = sim:sweeps(), stage = pos.stage <= #stages and stages[pos.stage].name or nil,
    stage_sweep = pos.stage <= #stages and pos.k or nil,
    energy = e, acceptance = {shift = a.shift, rotate = a.rotate, flip = a.flip},
    area = sim:area(), volume = sim:volume(),
    activity = act and {nplus = act.nplus, n = act.n, fraction = act.fraction, A = act.A,
                        target = act.n0plus} or nil,
    wall_seconds = wall, cpu_seconds = pos.cpu,
    sweeps_per_second = seconds > 0 and done / seconds or 0,
    invocation = {sweeps = done, wall_seconds = seconds, resumed = resumed},
    frames = #pos.frames, series_rows = series.rows,
  }
  local defects, tubes, charge = run.analyse(sim, c_ref)
  if defects then
    -- lists even when empty (written [] rather than {})
    summary.defects = setmetatable({}, {__json = "array"})
    summary.tubes = setmetatable({}, {__json = "array"})
    summary.total_charge = charge
    for i, d in ipairs(defects) do
      summary.defects[i] = {charge = d.charge, faces = d.nfaces, position = d.x}
    end
    for i, t in ipairs(tubes) do
      summary.tubes[i] = {length = t.length, radius = t.radius, radius_c1 = t.radius_c1,
                          vertices = t.nv, tip = t.tip, base = t.base,
                          tip_charge = t.tip_charge, base_charge = t.base_charge,
                          parent = t.parent}
    end
    summary.tube_c_ref = c_ref
  end
  summary.observables = observe.summary(ctx, sim, c_ref, out)
  if opts.summary then opts.summary(summary, sim) end
  -- the picture and the record first: a summary saying complete is the
  -- last thing a run writes
  if not failure and tentacle.render_available then
    local ok, err = sim:render(out .. "/final.png", {color = "activity",
                                                     width = P.picture_size or 800,
                                                     height = P.picture_size or 800,
                                                     view = P.picture_view or "front"})
    if not ok then fail(err) end
  end
  if not failure then
    local ok, err = pcall(tentacle.record, {sweeps_done = sim:sweeps(), interrupted = interrupted,
                                            wall_seconds = wall, cpu_seconds = pos.cpu})
    if not ok then fail(tostring(err)) end
  end
  summary.complete = pos.stage > #stages and not failure
  summary.failed = failure
  local ok, err = tentacle.write_json(out .. "/summary.json", summary)
  if failure then
    -- the run stops here with the reason, what is valid and what to do
    local advice
    if last_ckpt then
      advice = string.format("the last checkpoint (sweep %d) in %s is valid: fix the cause " ..
                             "(free disk space) and continue with resume=%s", last_ckpt, out, out)
    else
      advice = "no checkpoint was written: fix the cause and start again with overwrite=1"
    end
    pcall(tentacle.record, {sweeps_done = sim:sweeps(), interrupted = interrupted,
                            failed = failure})
    tentacle.fatal("tentacle.run: the run stopped: " .. failure .. "; " .. advice ..
          (ok and "" or "; summary.json not written either: " .. tostring(err)))
  end
  if not ok then tentacle.fatal(err) end
  if interrupted and info and not info.host then
    -- stock lua5.4 has no host to exit 130 after an interrupted run
    io.stderr:write(out .. ": interrupted; outputs finished\n")
    os.exit(130, true)
  end
  return result{sweeps = done, interrupted = interrupted, stopped = stopped,
                complete = pos.stage > #stages, seconds = seconds, summary = summary}
end

return run
