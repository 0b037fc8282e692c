--[[
run.lua: the run driver every protocol shares (require "tentacle.run"):
the stage loop and resume; the outputs are writers
(bindings/lua/tentacle/writers/, one file each).

  run.params() -> the declarations every run has (frame_every,
      frame_format, checkpoint_every, checkpoint_seconds, stop_after, force,
      picture_size, picture_view, and the observables' settings of
      tentacle.observe); a protocol appends them to its own
  run.run(sim, {params =, out =, stages =, writers =, hooks =, quiet =,
      on_sample =, summary =, on_stage_start =, on_stage_end =, on_branch =,
      state =, c_ref =}) -> result
      the stages (default: equilibrate with the activity off, then the
      production run with it on), resume, branches (from=), and the writers (default
      run.standard_writers(P): series.csv, frames/ and run.pvd,
      checkpoint.tt, the progress line, summary.json and final.png)
  run.standard_writers(P) -> the default writers, in order
  run.sample(sim, stage, c_ref [, ctx]) -> one row of run.COLUMNS
      (with ctx, an observe.context, the observables' columns too)
  run.state_row(sim, stage) -> the row's columns of the sim's state
  run.analyse(sim, c_ref) -> charged defects, tubes, total charge
  run.series(path, columns [, keep]) -> a CSV writer (tentacle.series)
  run.read_series(path) -> the rows of a series.csv
  run.fmt_time(seconds) -> "1h02m", "3m05s", "42s" (progress lines)

P is the table tentacle.params returned; the loop reads P.out,
P.equilibrate and P.sweeps (the default stages), P.sample_every,
P.stop_after, P.quiet and, for the tube detector's curvature, P.c_perp
when it is positive (opts.c_ref instead when given); the writers read
the run.params() settings.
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

-- the columns of the sim's state (energies, activity, acceptance, area,
-- volume): a row of run.COLUMNS without tubes, defects, charge and the
-- observables'
function run.state_row(sim, stage)
  local e, a, act = sim:energy(), sim:acceptance(), sim:activity_info()
  return {sweep = sim:sweeps(), stage = stage, e_bend = e.bend, e_par = e.par,
          e_perp = e.perp, e_ll = e.ll, e_volume = e.volume, e_pressure = e.pressure,
          e_total = e.total, nplus = act and act.nplus or 0,
          fraction = act and act.fraction or 0, A = act and act.A or 0,
          acc_shift = a.shift, acc_rotate = a.rotate, acc_flip = a.flip,
          area = sim:area(), volume = sim:volume()}
end

-- one row of the standard columns; c_ref as for run.analyse; with ctx
-- (observe.context) also the observables' columns, and ctx logs events
function run.sample(sim, stage, c_ref, ctx)
  local defects, tubes, charge, cols
  if ctx then
    local r
    r, cols = ctx:sample(sim, c_ref)
    defects, tubes, charge = r.defects, r.tubes, r.total_charge
    if not defects then tubes = nil end
  else
    defects, tubes, charge = run.analyse(sim, c_ref)
  end
  local row = run.state_row(sim, stage)
  row.tubes, row.defects, row.charge = tubes and #tubes, defects and #defects, charge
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
     "end this invocation once the run has done this many sweeps in all (counted from the " ..
     "run's start, not this invocation's), with a checkpoint (0: run to the end)",
     min = 0, runtime = true},
    {"force", "boolean", false, "",
     "run even when the estimated disk use of the run exceeds the free disk", runtime = true},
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
    if k:sub(1, 3) == "id_" or k:sub(1, 6) == "state_" then
      pos[k] = v  -- the run's identity, opts.state's entries: kept as text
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

-- opts.state, the protocol's table kept in the checkpoint, as the blob's
-- state_<name> entries: a type letter and the value (b1, b0, i42,
-- f0.5, finf, sabc)
local function encode_state(S, pos)
  for k in pairs(pos) do
    if k:sub(1, 6) == "state_" then pos[k] = nil end
  end
  for k, v in pairs(S) do
    if type(k) ~= "string" or not k:match("^[%w_]+$") then
      error("tentacle.run: opts.state: key " .. tostring(k) .. " is not a name", 0)
    end
    local text
    if type(v) == "boolean" then text = v and "b1" or "b0"
    elseif math.type(v) == "integer" then text = string.format("i%d", v)
    elseif math.type(v) == "float" then
      text = v ~= v and "fnan" or v == math.huge and "finf" or v == -math.huge and "f-inf" or
             string.format("f%.17g", v)
    elseif type(v) == "string" and not v:find("\n") then text = "s" .. v
    else
      error(string.format("tentacle.run: opts.state.%s: a boolean, number or one-line string " ..
                          "expected, got %s", k, type(v)), 0)
    end
    pos["state_" .. k] = text
  end
end

-- the checkpoint's state_ entries back into S (which becomes exactly the
-- table the checkpoint kept)
local function decode_state(pos, S)
  for k in pairs(S) do S[k] = nil end
  for k, text in pairs(pos) do
    if k:sub(1, 6) == "state_" then
      local t, v = text:sub(1, 1), text:sub(2)
      local x
      if t == "b" then x = v == "1"
      elseif t == "i" then x = math.tointeger(tonumber(v))
      elseif t == "f" then
        x = v == "nan" and 0 / 0 or v == "inf" and math.huge or v == "-inf" and -math.huge or
            tonumber(v) + 0.0
      elseif t == "s" then x = v end
      S[k:sub(7)] = x
    end
  end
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

-- the parameters the protocol set on sim: its settings, terms, per-vertex
-- values (c_perp, and the activity's c_perp_on) and the activity's
-- parameters
local function parameters(sim)
  local p = {globals = sim:get(), terms = sim:terms(), values = {}, act = sim:activity_info()}
  local names = {"kappa"}
  if p.terms.aniso then
    names = {"kappa", "kpar", "kperp", "c_par", "c_perp"}
    if p.act then names[#names + 1] = "c_perp_on" end
  end
  for _, k in ipairs(names) do p.values[k] = sim:values(k) end
  return p
end

-- the parameters p back on sim (restored from another run's checkpoint),
-- each per-vertex value set on the group of vertices that share it
local function apply_parameters(sim, p, path)
  local now = sim:terms()
  for k, on in pairs(p.terms) do
    if now[k] ~= on then
      tentacle.fatal(string.format("cannot branch from %s: its run has the %s term %s, this one " ..
                                   "%s", path, k, now[k] and "on" or "off", on and "on" or "off"))
    end
  end
  local act = sim:activity_info()
  if (act ~= nil) ~= (p.act ~= nil) then
    tentacle.fatal(string.format("cannot branch from %s: its run has %s activity, this one %s",
                                 path, act and "an" or "no", p.act and "has" or "none"))
  end
  local g = p.globals
  sim:set{eps_ll = g.eps_ll, beta = g.beta, kv = g.kv, v0 = g.v0 > 0 and g.v0 or nil, dp = g.dp,
          sigma = g.sigma, sigma_phi = g.sigma_phi, moves = g.moves, threads = g.threads}
  local member = act and sim:values("member")
  for k, list in pairs(p.values) do
    local groups, order = {}, {}
    for i, x in ipairs(list) do
      -- c_perp belongs to the activity in its zone (its c_perp_on, set)
      if not (k == "c_perp" and member and member[i]) then
        if not groups[x] then groups[x] = {} order[#order + 1] = x end
        local grp = groups[x]
        grp[#grp + 1] = i
      end
    end
    for _, x in ipairs(order) do sim:set_vertex(sim:select(groups[x]), {[k] = x}) end
  end
  if act then
    sim:activity_set{n0plus = math.min(p.act.n0plus, act.n), mu = p.act.mu,
                     f_switch = p.act.f_switch, ["local"] = p.act["local"]}
  end
end

-- a branch (from=CHECKPOINT): the parent's state (sim:restore) with the
-- parameters the protocol set on sim from P, the generator seeded with
-- P.seed and the counters zeroed; params.json's parent gets the sweep and
-- the identity of the parent's run
local function branch(sim, P, path, opts)
  local p = parameters(sim)
  local blob, err = sim:restore(path)
  if not blob then tentacle.fatal("cannot branch: " .. err) end
  local parent = decode_position(blob, path)
  apply_parameters(sim, p, path)
  sim:reseed(P.seed)
  sim:reset_counters()
  if opts.on_branch then opts.on_branch(sim) end
  local id = {}
  for k, v in pairs(parent) do
    if k:sub(1, 3) == "id_" then id[k:sub(4)] = v end
  end
  tentacle.record_parent{sweep = sim:sweeps(), identity = id}
end

function run.fmt_time(t)
  if not (t >= 0 and t < 1e9) then return "?" end
  t = math.floor(t + 0.5)
  if t >= 3600 then return string.format("%dh%02dm", t // 3600, t % 3600 // 60) end
  if t >= 60 then return string.format("%dm%02ds", t // 60, t % 60) end
  return string.format("%ds", t)
end

--[[ run.standard_writers(P) -> the writers of every run, in order:
series, frames, checkpoint, estimate (the disk and time the run will
take, checked at its start), progress and summary (tentacle.writers.*).
The order is the order of their calls: a writer's sample sees the columns
the writers before it set, and the summary writer, last, sees the
others' entries (tentacle.hydra puts the observe writer first). ]]
function run.standard_writers(P)
  local list = {}
  for _, name in ipairs{"series", "frames", "checkpoint", "estimate", "progress", "summary"} do
    list[#list + 1] = require("tentacle.writers." .. name)(P)
  end
  return list
end

-- a writer's hooks in the stage: its own hook (every or seconds, fn)
-- and its hooks list
local function writer_hooks(w, into)
  if w.fn then into[#into + 1] = {every = w.every, seconds = w.seconds, fn = w.fn} end
  for _, h in ipairs(w.hooks or {}) do into[#into + 1] = h end
end

-- each writer's function name(...) in order; a false return or a
-- second value (nil, message) fails the run
local function each(writers, name, R, ...)
  for _, w in ipairs(writers) do
    if w[name] then
      local ok, err = w[name](...)
      if ok == nil and err then R.fail(err) end
    end
  end
end

--[[ run.run(sim, opts) -> result. opts: params (P, the table
tentacle.params returned), out (default P.out), stages (a list of {name,
sweeps, activity}; default 'equilibrate' (P.equilibrate sweeps, activity
off) then 'grow' (P.sweeps, activity on when there is one)), writers
(default run.standard_writers(P)), hooks ({every =, fn = fn(sim, k)} or
{seconds =, fn =}, in every stage before the writers'), on_sample(row)
(every series row), summary(summary, sim) (may add to summary.json),
on_stage_start(sim, st) (a stage begins at its sweep 0, before its
first sweep; not when a resumed run continues it: what it did to the sim
is in the checkpoint), on_stage_end(sim, st) (a stage is complete, after
its last frame and before the checkpoint that passes to the next one),
state (a table of the protocol's own: string keys, booleans, numbers or
one-line strings; kept in every checkpoint and, on resume=, filled back
in place with what the checkpoint kept before anything runs, so a
hook's flags survive), on_branch(sim) (a branch, from=CHECKPOINT
(tentacle.run_info().from): the sim holds the parent's state with this
run's parameters, before anything runs), quiet, c_ref (the tube detector's curvature:
default P.c_perp when positive, else 1). The loop reads P.sample_every,
P.stop_after and P.quiet. With resume=DIR (tentacle.run_info().resume) the sim, rebuilt by
the script, is replaced by the checkpoint in out (required when out is
DIR, optional in a sub-directory of it: a missing one starts afresh), the
completed stages are skipped and the current one continues where the
checkpoint left it; each writer gets its checkpoint entry back. An
extended run (resume=DIR more=K, or sweeps= larger than recorded:
tentacle.run_info().more) has its last stage longer by the extensions,
and a finished one continues it, as a run given the longer schedule from
the start would (its frame at the old end, off the frame_every grid,
removed; on_stage_end of the last stage runs again at the new end). A
branch (from=CHECKPOINT) restores another run's state (positions,
connectivity, directors, pins and held directors, activity states, sweep
count), puts back the parameters the script set on the sim (settings,
per-vertex values, the activity's rates and N0+), seeds the generator
with P.seed, zeroes the counters and runs its own stages from the start.

A writer is a table of optional fields, called in the order of the list:
  key, state()           its checkpoint entry: state() (an integer, a
                         float or a list of integers) is saved
                         under key (a name; not blob, stage, k, wall,
                         cpu, sweeps, started, id_*, state_*, nor
                         another writer's) at each checkpoint
  every | seconds, fn    a hook of sim:run in every stage (fn(sim, k), k
  hooks                  the stage's sweeps; false ends the stage); hooks,
                         a list of more (read at each stage start)
  open(R)                before the stages (R below; R.saved[key] its
                         entry when resumed)
  start(sim)             a fresh run, before the first sweep
  stage_start(sim, st)   st = {index, name, sweeps, activity, start, upto}
  sample(sim, row)       every P.sample_every sweeps of a stage: add to the
                         row or write it
  stage_done(sim, k)     sim:run returned (k the stage's sweeps reached)
  stage_end(sim, i)      stage i is complete (before opts.on_stage_end)
  after_stage(sim, i)    stage i is complete, its on_stage_end done
  finish(sim)            the invocation's sweeps are over
  close(sim, summary)    at the end; may add entries to summary
A function returning false, or nil and a message, fails the run: no
output after it, a summary saying so, an error at the end. R: sim, out,
params, stages, resumed, saved, pos ({stage, k, wall, cpu}: where the run
stands), extended_from (a finished run extended: the old length of its
last stage), stage (the current st), c_ref, quiet, opts, info
(tentacle.run_info()), last_row, last_checkpoint, failure, fail(msg) ->
false, blob([k]) -> the checkpoint's blob now (the position, time
counted, and every writer's entry; k the stage's sweeps), interrupted,
stopped, sweeps0, clock0, summary (after the summary writer).
result: {sweeps (this invocation), total (sim:sweeps()), complete,
interrupted, stopped, seconds (wall, this invocation), summary}. ]]
function run.run(sim, opts)
  local P = opts.params or {}
  local inv0 = tentacle.clock()
  local wall0, cpu0 = inv0, os.clock()
  local out = opts.out or P.out
  local ckpt = out .. "/checkpoint.tt"
  local stages = opts.stages or {
    {name = "equilibrate", sweeps = P.equilibrate, activity = false},
    {name = "grow", sweeps = P.sweeps, activity = sim:activity_info() ~= nil},
  }
  local info = tentacle.run_info()
  local more = info and info.more or 0
  if more > 0 then  -- an extended run: its last stage is longer by more
    local copy = {}
    for i, st in ipairs(stages) do copy[i] = st end
    local last = {}
    for k, v in pairs(copy[#copy]) do last[k] = v end
    last.sweeps = last.sweeps + more
    copy[#copy] = last
    stages = copy
  end
  local writers = opts.writers or run.standard_writers(P)
  local taken = {blob = true, stage = true, k = true, wall = true, cpu = true, sweeps = true,
                 started = true}
  for i, w in ipairs(writers) do
    if w.key and (taken[w.key] or not w.key:match("^[%a_][%w_]*$") or w.key:sub(1, 3) == "id_" or
                  w.key:sub(1, 6) == "state_") then
      error(string.format("tentacle.run: writer %d: checkpoint key '%s' is taken or not a name",
                          i, w.key), 2)
    end
    if w.key then taken[w.key] = true end
  end
  local sweeps_list = {}
  for i, st in ipairs(stages) do sweeps_list[i] = st.sweeps end

  if info and info.from then branch(sim, P, info.from, opts) end

  -- where the run stands: fresh, or the checkpoint's position
  local pos = {blob = BLOB_VERSION, stage = 1, k = 0, rows = 0, frames = {}, wall = 0.0,
               cpu = 0.0, sweeps = sweeps_list}
  local id = identity(P, info)
  for k, v in pairs(id) do pos[k] = v end
  local resumed, extended_from = false, nil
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
        local have, want = pos.sweeps[i], stages[i].sweeps
        if have ~= want and not (i == #stages and more > 0 and have < want) then
          error(string.format("%s: stage %d of the checkpoint's run has %d sweeps, this one %d",
                              ckpt, i, have, want), 0)
        end
      end
      if pos.stage > #stages and pos.sweeps[#stages] < stages[#stages].sweeps then
        -- a finished run extended: its last stage continues
        pos.stage, pos.k = #stages, pos.sweeps[#stages]
        extended_from = pos.k
      end
      pos.sweeps = sweeps_list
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

  -- the run as its writers see it; the first failed output (a full disk,
  -- an unwritable file) or bad energy ends the stage (a callback
  -- returning false) and the run: no checkpoint after it, a summary
  -- saying so, an error at the end
  local R = {sim = sim, out = out, params = P, stages = stages, resumed = resumed,
             saved = resumed and pos or {}, pos = pos, opts = opts, info = info,
             quiet = P.quiet or opts.quiet, interrupted = false, stopped = false,
             sweeps0 = sim:sweeps(), clock0 = inv0, extended_from = extended_from,
             c_ref = opts.c_ref or (P.c_perp or 0) > 0 and P.c_perp or 1}
  function R.fail(msg)
    R.failure = R.failure or msg
    return false
  end
  function R.blob(k)
    if k then pos.k = k end
    if opts.state then encode_state(opts.state, pos) end
    for _, w in ipairs(writers) do
      if w.key and w.state then pos[w.key] = w.state() end
    end
    pos.wall = pos.wall + (tentacle.clock() - wall0)
    pos.cpu = pos.cpu + (os.clock() - cpu0)
    wall0, cpu0 = tentacle.clock(), os.clock()
    return encode_position(pos)
  end
  if resumed and opts.state then decode_state(pos, opts.state) end
  for _, w in ipairs(writers) do if w.open then w.open(R) end end

  local total_run, before = 0, {}
  for i, st in ipairs(stages) do before[i] = total_run; total_run = total_run + st.sweeps end
  if not resumed then each(writers, "start", R, sim) end  -- a kill from the first sweep on can be resumed

  for i = pos.stage, #stages do
    local st = stages[i]
    local start = (i == pos.stage) and pos.k or 0
    pos.stage, pos.k = i, start
    local upto = st.sweeps
    if P.stop_after and P.stop_after > 0 then
      upto = math.max(start, math.min(st.sweeps, P.stop_after - before[i]))
    end
    R.stage = {index = i, name = st.name, sweeps = st.sweeps, activity = st.activity,
               start = start, upto = upto}
    -- on_stage_start once per stage: pos.started, in the checkpoints,
    -- says the stage's has run (a run stopped before its first sweep)
    if opts.on_stage_start then
      if start == 0 and pos.started ~= i then opts.on_stage_start(sim, R.stage) end
      pos.started = i
    end
    each(writers, "stage_start", R, sim, R.stage)
    local hooks = {}
    for _, h in ipairs(opts.hooks or {}) do hooks[#hooks + 1] = h end
    for _, w in ipairs(writers) do writer_hooks(w, hooks) end
    local k, intr = start, false
    if R.failure then break end
    if upto > start then
      k, intr = sim:run{
        sweeps = upto, start = start, activity = st.activity, hooks = hooks,
        every = P.sample_every,
        sample = function(s)
          if R.failure then return false end
          local e_bad = energy_problem(s)
          if e_bad then return R.fail(e_bad) end
          local row = {}
          for _, w in ipairs(writers) do
            if w.sample then
              local ok, err = w.sample(s, row)
              if ok == false or (ok == nil and err) then return R.fail(err or "a writer failed") end
            end
          end
          if opts.on_sample then opts.on_sample(row) end
          R.last_row = row
        end}
      each(writers, "stage_done", R, sim, k)
    end
    pos.k = k
    if R.failure then break end
    if intr then R.interrupted = true break end
    if k < st.sweeps then R.stopped = true break end
    each(writers, "stage_end", R, sim, i)
    if opts.on_stage_end then opts.on_stage_end(sim, R.stage) end
    pos.stage, pos.k = i + 1, 0
    each(writers, "after_stage", R, sim, i)
  end
  if not R.interrupted and not R.stopped and not R.failure then pos.stage, pos.k = #stages + 1, 0 end
  each(writers, "finish", R, sim)
  local summary = {}
  each(writers, "close", R, sim, summary)

  local done = sim:sweeps() - R.sweeps0
  if R.failure then
    -- the run stops here with the reason, what is valid and what to do
    local advice
    if R.last_checkpoint then
      advice = string.format("the last checkpoint (sweep %d) in %s is valid: fix the cause " ..
                             "(free disk space) and continue with resume=%s", R.last_checkpoint,
                             out, out)
    else
      advice = "no checkpoint was written: fix the cause and start again with overwrite=1"
    end
    pcall(tentacle.record, {sweeps_done = sim:sweeps(), interrupted = R.interrupted,
                            failed = R.failure})
    tentacle.fatal("tentacle.run: the run stopped: " .. R.failure .. "; " .. advice ..
                   (R.failure_note or ""))
  end
  if R.interrupted and info and not info.host then
    -- stock lua5.4 has no host to exit 130 after an interrupted run
    io.stderr:write(out .. ": interrupted; outputs finished\n")
    os.exit(130, true)
  end
  return result{sweeps = done, interrupted = R.interrupted, stopped = R.stopped,
                complete = pos.stage > #stages, seconds = tentacle.clock() - inv0,
                summary = R.summary}
end

return run
