--[[
hydra.lua: the shared pieces of the hydra protocols (Mukherjee & Sain,
"Actin driven morphogenesis in hydra"; docs/model.md section 6).

  hydra.declare{protocol=, about=, defaults={...}, extra={...}} -> P
      declares the shared parameters (the paper's values as defaults) plus
      a protocol's own, and returns their values
  hydra.coefficients(P) -> the energy coefficients of the chosen reading
  hydra.build(P [, {active = "cap" | "all" | "none"}]) -> sim, Z
      the body plan, zones, head defect and activity; Z holds the zone
      selections (cap, body, head, zone) and the geometry (sim:info())
  hydra.run_params() -> the declarations every run has (frame_every,
      frame_format, checkpoint_every, checkpoint_seconds, stop_after,
      picture_size, picture_view, and observe.params()); hydra.declare
      adds them
  hydra.series(path, columns [, keep]) -> a CSV writer (:row(t), :close())
  hydra.read_series(path) -> the rows of a series.csv
  hydra.sample(sim, stage, c_ref [, ctx]) -> one row of hydra.COLUMNS
      (with ctx, an observe.context, the observables' columns too)
  hydra.analyse(sim, c_ref) -> charged defects, tubes, total charge
  hydra.run(sim, P, Z [, {stages =, hooks =, quiet =, on_sample =,
      summary =}]) -> result
      the stages (default: equilibrate with the activity off, then the
      production run with it on) and the whole run directory: series.csv,
      frames/ and run.pvd, checkpoint.tt (and resume=DIR), summary.json,
      final.png, the progress line

Body plan: a short cylinder (tag cylinder) capped by a hemisphere (cap,
with the apex on top) and a nearly flat foot (foot). The body (cylinder
and foot) gets kappa = body_ratio x the cap's kappa so only the cap
deforms. Directors start axial on the cylinder, radial on the foot (a +1
aster at the foot pole) and random (or meridional, cap_directors=axial)
on the cap. The head is the apex and its two rings: pinned, stiff, cperp
0, directors set by the defect pattern (aster, ring; none leaves the head
an ordinary cap region). The activity zone is the cap without the head;
N0+ = fraction x N of its vertices start active, at random, excluding the
head.

Zones are labels (zones=label: decided once, they travel with the
vertices) or a geometric rule (zones=geometry: every rezone_every sweeps,
the vertices above the cap's base z_cap are cap, the rest body; kappa and
the activity zone follow), since the paper notes that vertices are drawn
from the cylinder into the growing tubes.

Coefficients: reading=literal takes kpar, kperp, eps_ll in the form of
docs/model.md section 3 (kpar/2 (H_par - cpar)^2, -eps cos^2); reading=r2010
reads the paper's numbers in the R2010 lineage's form (no 1/2, -eps P2),
i.e. kpar x 2, kperp x 2, eps_ll x 1.5 here (20, 30, 6 -> 40, 60, 9).
]]
local tentacle = require "tentacle"
local observe = require "observe"

local hydra = {}

local PI = math.pi

-- zone labels (sim:label); build tags start as labels apex=1, cap=2,
-- cylinder=3, foot=4
hydra.LABEL = {cap = 2, body = 3, head = 5}

-- the shared declarations; a protocol's defaults replace the defaults here
local function shared()
  return {
    {"n", "integer", 4000, "vertices", "approximate vertex count of the body plan",
     min = 200, max = 1000000},
    {"length_ratio", "number", 1.5, "1", "cylinder length over radius", min = 0.25, max = 10},
    {"sweeps", "integer", 20000, "sweeps", "production sweeps (activity on)", min = 0},
    {"equilibrate", "integer", 1000, "sweeps", "sweeps before the activity starts", min = 0},
    {"sample_every", "integer", 100, "sweeps", "sampling interval of series.csv", min = 1},
    {"reading", "string", "literal", "",
     "how to read kpar, kperp, eps_ll (docs/model.md section 3)",
     choices = {"literal", "r2010"}},
    {"kappa", "number", 10, "kT", "bending rigidity of the cap", min = 0},
    {"body_ratio", "number", 100, "1", "body (and head) kappa over cap kappa", min = 0},
    {"kpar", "number", 20, "kT", "anisotropic rigidity along the director", min = 0},
    {"kperp", "number", 30, "kT", "anisotropic rigidity across the director", min = 0},
    {"eps_ll", "number", 6, "kT", "Lebwohl-Lasher coupling"},
    {"c_perp", "number", 1.0, "1/a0", "spontaneous curvature across the director when active"},
    {"fraction", "number", 0.9, "1", "N0+/N, target fraction of active zone vertices",
     min = 0, max = 1},
    {"mu_n", "number", 50, "1", "mu x N (mu = mu_n / N, N = zone size)", min = 0},
    {"f_switch", "number", 0.1, "1", "fraction of the zone tried after each sweep",
     min = 0, max = 1},
    {"local", "boolean", true, "", "include the neighbour factor n+/n (false: mean field)"},
    {"defect", "string", "aster", "", "pattern pinned at the head",
     choices = {"aster", "ring", "none"}},
    {"zones", "string", "label", "", "zones travel with vertices (label) or follow z (geometry)",
     choices = {"label", "geometry"}},
    {"rezone_every", "integer", 100, "sweeps", "interval of re-applying the geometric zones",
     min = 1},
    {"cap_directors", "string", "random", "", "initial cap directors",
     choices = {"random", "axial"}},
    {"flips", "boolean", true, "", "link flips on (membrane fluidity)"},
    {"temperature", "number", 1, "kT", "temperature (beta = 1/T)", above = 0},
    {"sigma", "number", 0.1, "a0", "half width of a vertex shift", above = 0, max = 1},
    {"sigma_phi", "number", 0.5, "rad", "half width of a director rotation", above = 0, max = PI},
    {"threads", "integer", 1, "", "1: serial sweeps; 2: each sweep in two halves on two threads",
     min = 1, max = 2},
  }
end

--[[ hydra.declare{protocol = name, about = text, defaults = {name = value},
extra = {declarations}} -> P: the shared declarations with the protocol's
defaults, then its own; raises for a default naming no parameter ]]
function hydra.declare(spec)
  local decl = shared()
  for _, d in ipairs(hydra.run_params()) do decl[#decl + 1] = d end
  for _, d in ipairs(spec.extra or {}) do decl[#decl + 1] = d end
  local byname = {}
  for _, d in ipairs(decl) do byname[d[1]] = d end
  for k, v in pairs(spec.defaults or {}) do
    local d = byname[k]
    if not d then error("hydra.declare: default for undeclared parameter '" .. k .. "'", 2) end
    d[3] = v
  end
  decl.protocol = spec.protocol
  decl.about = spec.about
  local P = tentacle.params(decl)
  return P
end

--[[ hydra.coefficients(P) -> {kappa_cap, kappa_body, kpar, kperp, eps_ll},
in the form of docs/model.md section 3 ]]
function hydra.coefficients(P)
  local c = {kappa_cap = P.kappa, kappa_body = P.kappa * P.body_ratio,
             kpar = P.kpar, kperp = P.kperp, eps_ll = P.eps_ll}
  if P.reading == "r2010" then
    c.kpar, c.kperp, c.eps_ll = 2 * P.kpar, 2 * P.kperp, 1.5 * P.eps_ll
  end
  return c
end

-- directors of the body plan: axial on the cylinder and rim, radial on
-- the flat foot (a +1 aster at its pole); meridional on the cap (axial)
local function body_director(_, x, y, _, _, _, nz)
  if math.abs(nz) > 0.9 then  -- the flat foot
    if x * x + y * y < 1e-12 then return 1, 0, 0 end
    return x, y, 0
  end
  return 0, 0, 1
end

-- the cap vertices by the geometric rule: z >= z_cap
local function cap_by_place(sim, Z)
  return sim:halfspace({0, 0, 1}, Z.z_cap - 1e-9)
end

-- kappa (and labels) on the zones; the head stays stiff
local function apply_zones(sim, Z, C)
  sim:set_vertex(Z.cap, {kappa = C.kappa_cap, label = hydra.LABEL.cap})
  sim:set_vertex(Z.body, {kappa = C.kappa_body, label = hydra.LABEL.body})
  if Z.pinned_head then
    sim:set_vertex(Z.head, {kappa = C.kappa_body, label = hydra.LABEL.head})
  end
end

--[[ hydra.build(P [, opts]) -> sim, Z. opts.active: "cap" (default: the
activity zone is the cap without the head), "all" (every vertex, the head
included, carries cperp = c_perp, no switching), "everywhere" (the
activity zone is every vertex outside the head) or "none" (no activity) ]]
function hydra.build(P, opts)
  opts = opts or {}
  local active = opts.active or "cap"
  local C = hydra.coefficients(P)
  for _, k in ipairs{"kappa_cap", "kappa_body", "kpar", "kperp", "eps_ll"} do
    if not (C[k] > -math.huge and C[k] < math.huge) then
      tentacle.fatal(string.format("hydra: the coefficient %s = %s is not finite (kappa %s, " ..
                                   "body_ratio %s, reading %s): give smaller values", k,
                                   tostring(C[k]), tostring(P.kappa), tostring(P.body_ratio),
                                   P.reading))
    end
  end
  local sim = tentacle.hydra{n = P.n, length_ratio = P.length_ratio, seed = P.seed}
  local Z = sim:info()
  sim:set_terms{aniso = true, ll = true}
  sim:set{eps_ll = C.eps_ll, temperature = P.temperature, sigma = P.sigma,
          sigma_phi = P.sigma_phi, moves = {flip = P.flips}, threads = P.threads}
  sim:set_vertex(sim:all(), {kpar = C.kpar, kperp = C.kperp, cpar = 0})
  Z.cap = sim:tag("cap", "apex")
  Z.body = sim:tag("cylinder", "foot")
  -- initial directors: the body plan, then the cap's choice
  sim:set_directors(sim:all(), body_director)
  if P.cap_directors == "random" then sim:set_directors(Z.cap, "random") end
  -- the head defect (the pattern pins it unless 'none')
  Z.head = sim:head{apex = Z.apex, pattern = P.defect}
  Z.pinned_head = P.defect ~= "none"
  apply_zones(sim, Z, C)
  Z.C = C
  Z.active = active
  Z.frame = observe.frame_reference(sim, Z)
  -- activity
  if active == "all" then
    -- every vertex active for the whole run (no switching): an activity
    -- zone of all vertices, all of them on, so frames colour them active
    Z.zone = sim:all()
    Z.initial = #Z.zone
    sim:activity{zone = Z.zone, fraction = 1, c_on = P.c_perp, f_switch = 0,
                 initial = Z.initial}
  elseif active ~= "none" then
    local zone = active == "everywhere" and sim:all() or Z.cap
    if Z.pinned_head then zone = zone - Z.head end
    if #zone == 0 then
      tentacle.fatal(string.format("hydra: n = %d with length_ratio = %g leaves no vertex for the activity " ..
                          "zone (cap %d vertices, head %d): give a larger n or a smaller " ..
                          "length_ratio", P.n, P.length_ratio, #Z.cap, #Z.head))
    end
    Z.zone = zone
    -- the initial N0+ active vertices avoid the head; with an unpinned head
    -- (defect=none) the head is in the zone and N0+ may exceed what is left
    Z.initial = math.min(math.floor(P.fraction * #zone + 0.5), #(zone - Z.head))
    sim:activity{zone = zone, fraction = P.fraction, c_on = P.c_perp,
                 mu = P.mu_n / #zone, f_switch = P.f_switch, ["local"] = P["local"],
                 exclude = Z.head, initial = Z.initial}
  end
  local nv = sim:size()
  tentacle.record{vertices = nv, zone_size = Z.zone and #Z.zone or 0,
                  mu = Z.zone and P.mu_n / #Z.zone or 0, coefficients = C,
                  radius = Z.radius, length = Z.length, z_cap = Z.z_cap,
                  head_size = #Z.head, active = active, initial_active = Z.initial or 0}
  return sim, Z
end

-- re-apply the geometric zones: cap = z >= z_cap, body = the rest
local function rezone(sim, Z)
  local cap = cap_by_place(sim, Z)
  if Z.pinned_head then cap = cap - Z.head end
  Z.cap, Z.body = cap, -cap
  if Z.pinned_head then Z.body = Z.body - Z.head end
  apply_zones(sim, Z, Z.C)
  if Z.zone and Z.active == "cap" and #cap > 0 then
    sim:activity_zone(cap)
    Z.zone = cap
  end
end

--[[ hydra.series(path, columns [, keep]) -> writer: a CSV file with a
header row; writer:row(t) writes t[column] for each column and flushes,
raising when the write or the flush fails (a full disk); writer:try_row(t)
-> true, or nil and the message, instead; writer.rows counts the rows
written whole; writer:close() (raises) or writer:try_close(). keep = k
continues an existing file: its header and first k rows are kept (written
to path.tmp and renamed over path, so a failure leaves the old file), the
rest dropped. ]]
function hydra.series(path, columns, keep)
  local header = table.concat(columns, ",")
  local f
  local function check(what, ok, err)
    if not ok then error(path .. ": " .. what .. " failed: " .. tostring(err), 3) end
    return ok
  end
  if keep then
    local old = io.open(path, "r")
    if not old then error(path .. ": missing (cannot continue the series)", 2) end
    local lines = {}
    for line in old:lines() do
      lines[#lines + 1] = line
      if #lines > keep then break end
    end
    old:close()
    if lines[1] ~= header then
      error(path .. ": its header is not this run's (" .. tostring(lines[1]) .. ")", 2)
    end
    if #lines < keep + 1 then
      error(string.format("%s: has %d rows, the checkpoint counts %d", path, #lines - 1, keep), 2)
    end
    local tmp = path .. ".tmp"
    local t = check("open", io.open(tmp, "w"))
    check("write", t:write(table.concat(lines, "\n", 1, keep + 1), "\n"))
    check("flush", t:flush())
    check("close", t:close())
    check("rename", os.rename(tmp, path))
    f = check("open", io.open(path, "a"))
  else
    f = check("open", io.open(path, "w"))
    check("write", f:write(header, "\n"))
  end
  check("flush", f:flush())
  local w = {rows = keep or 0}
  function w:try_row(t)
    local out = {}
    for i, c in ipairs(columns) do
      local v = t[c]
      if math.type(v) == "float" then out[i] = string.format("%.17g", v)
      else out[i] = tostring(v == nil and "" or v) end
    end
    if not f then return nil, path .. ": write after close" end
    local ok, err = f:write(table.concat(out, ","), "\n")
    if ok then ok, err = f:flush() end
    if not ok then return nil, path .. ": write failed: " .. tostring(err) end
    self.rows = self.rows + 1
    return true
  end
  function w:row(t)
    local ok, err = self:try_row(t)
    if not ok then error(err, 2) end
  end
  function w:try_close()
    if not f then return true end
    local ok, err = f:close()
    f = nil
    if not ok then return nil, path .. ": close failed: " .. tostring(err) end
    return true
  end
  function w:close()
    local ok, err = self:try_close()
    if not ok then error(err, 2) end
  end
  return w
end

--[[ hydra.read_series(path) -> list of rows (tables by column name;
numbers where the text is one) ]]
function hydra.read_series(path)
  local f = io.open(path, "r")
  if not f then error(path .. ": cannot open", 2) end
  local cols, rows = nil, {}
  for line in f:lines() do
    local t = {}
    for v in (line .. ","):gmatch("([^,]*),") do t[#t + 1] = v end
    if not cols then cols = t
    else
      local r = {}
      for i, c in ipairs(cols) do r[c] = tonumber(t[i]) or t[i] end
      rows[#rows + 1] = r
    end
  end
  f:close()
  return rows
end

-- series.csv: energies in kT, area a0^2, volume a0^3, acceptance ratios
-- since the start of the run (the counters travel in checkpoints); tubes,
-- defects (charged ones) and charge (their total, in units) are empty
-- without directors; then the observables of observe.COLUMNS
-- (docs/observables.md)
hydra.COLUMNS = {"sweep", "stage", "e_bend", "e_par", "e_perp", "e_ll", "e_volume",
                 "e_pressure", "e_total", "nplus", "fraction", "A", "acc_shift", "acc_rotate",
                 "acc_flip", "area", "volume", "tubes", "defects", "charge"}
for _, c in ipairs(observe.COLUMNS) do hydra.COLUMNS[#hydra.COLUMNS + 1] = c end

-- the charged defects and the tubes now (nil, nil without directors);
-- tubes are looked for at curvature c_ref (1/a0)
function hydra.analyse(sim, c_ref)
  local all, total = sim:defects()
  if not all then return nil, nil end
  local defects = {}
  for _, d in ipairs(all) do
    if d.charge ~= 0 then defects[#defects + 1] = d end
  end
  local tubes = sim:tubes{c_ref = c_ref or 1}
  return defects, tubes, total
end

-- one row of the standard columns; c_ref as for hydra.analyse; with ctx
-- (observe.context) also the observables' columns, and ctx logs events
function hydra.sample(sim, stage, c_ref, ctx)
  local e, a, act = sim:energy(), sim:acceptance(), sim:activity_info()
  local defects, tubes, charge, cols
  if ctx then
    local r
    r, cols = ctx:sample(sim, c_ref)
    defects, tubes, charge = r.defects, r.tubes, r.total_charge
    if not defects then tubes = nil end
  else
    defects, tubes, charge = hydra.analyse(sim, c_ref)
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

-- the output and checkpoint parameters every run has (hydra.declare adds
-- them; other protocols append hydra.run_params() to their declarations)
function hydra.run_params()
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

local function fmt_time(t)
  if not (t >= 0 and t < 1e9) then return "?" end
  t = math.floor(t + 0.5)
  if t >= 3600 then return string.format("%dh%02dm", t // 3600, t % 3600 // 60) end
  if t >= 60 then return string.format("%dm%02ds", t // 60, t % 60) end
  return string.format("%ds", t)
end

--[[ hydra.run(sim, P, Z [, opts]) -> result. The stages (opts.stages, a
list of {name, sweeps, activity}; default 'equilibrate' (P.equilibrate
sweeps, activity off) then 'grow' (P.sweeps, activity on when there is
one)) with the full run directory in P.out:

  series.csv       a row every P.sample_every sweeps of a stage
  events.csv       the defect and tube events between those samples,
  defects.csv      each sample's tracked defects, each sample's tubes
  tubes.csv        (observe.lua; docs/observables.md)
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
progress line goes to stderr unless P.quiet. zones=geometry re-applies
the zones every P.rezone_every sweeps; opts.hooks ({every =, fn =
fn(sim, k)}) run in every stage; opts.on_sample(row) sees every row.
result: {sweeps (this invocation), total (sim:sweeps()), complete,
interrupted, stopped, seconds (wall, this invocation), summary}. ]]
function hydra.run(sim, P, Z, opts)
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
  if bad_energy then tentacle.fatal("hydra.run: " .. bad_energy) end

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
  local series = hydra.series(out .. "/series.csv", hydra.COLUMNS, resumed and pos.rows or nil)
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

  local geometric = P.zones == "geometry"
  local c_ref = (P.c_perp or 0) > 0 and P.c_perp or 1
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
    if geometric then
      hooks[#hooks + 1] = {every = P.rezone_every, fn = function(s) rezone(s, Z) end}
    end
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
        st.name, k, st.sweeps, rate, rate > 0 and fmt_time((st.sweeps - k) / rate) or "?",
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
          local row = hydra.sample(s, st.name, c_ref, ctx)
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
  local defects, tubes, charge = hydra.analyse(sim, c_ref)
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
    tentacle.fatal("hydra.run: the run stopped: " .. failure .. "; " .. advice ..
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

return hydra
