--[[
hydra.lua: the shared pieces of the hydra protocols (Mukherjee & Sain,
"Actin driven morphogenesis in hydra"; MODEL.md section 6).

  hydra.declare{protocol=, about=, defaults={...}, extra={...}} -> P
      declares the shared parameters (the paper's values as defaults) plus
      a protocol's own, and returns their values
  hydra.coefficients(P) -> the energy coefficients of the chosen reading
  hydra.build(P [, {active = "cap" | "all" | "none"}]) -> sim, Z
      the body plan, zones, head defect and activity; Z holds the zone
      selections (cap, body, head, zone) and the geometry (sim:info())
  hydra.series(path, columns) -> a CSV writer (:row(t), :close())
  hydra.run(sim, P, Z [, {hooks = {...}, quiet = bool}]) -> summary
      the stages: equilibrate (activity off), then the production run
      (activity on), sampling series.csv every sample_every sweeps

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
MODEL.md section 3 (kpar/2 (H_par - cpar)^2, -eps cos^2); reading=r2010
reads the paper's numbers in the R2010 lineage's form (no 1/2, -eps P2),
i.e. kpar x 2, kperp x 2, eps_ll x 1.5 here (20, 30, 6 -> 40, 60, 9).
]]
local tentacle = require "tentacle"

local hydra = {}

local PI = math.pi

-- zone labels (sim:label); build tags start as labels apex=1, cap=2,
-- cylinder=3, foot=4
hydra.LABEL = {cap = 2, body = 3, head = 5}

-- the shared declarations; a protocol's defaults replace the defaults here
local function shared()
  return {
    {"n", "integer", 2000, "vertices", "approximate vertex count of the body plan",
     min = 200, max = 1000000},
    {"length_ratio", "number", 1.5, "1", "cylinder length over radius", min = 0.25, max = 10},
    {"sweeps", "integer", 60000, "sweeps", "production sweeps (activity on)", min = 0},
    {"equilibrate", "integer", 1000, "sweeps", "sweeps before the activity starts", min = 0},
    {"sample_every", "integer", 100, "sweeps", "sampling interval of series.csv", min = 1},
    {"reading", "string", "literal", "", "how to read kpar, kperp, eps_ll (MODEL.md 6 caveat)",
     choices = {"literal", "r2010"}},
    {"kappa", "number", 10, "kT", "bending rigidity of the cap", min = 0},
    {"body_ratio", "number", 100, "1", "body (and head) kappa over cap kappa", min = 0},
    {"kpar", "number", 20, "kT", "anisotropic rigidity along the director", min = 0},
    {"kperp", "number", 30, "kT", "anisotropic rigidity across the director", min = 0},
    {"eps_ll", "number", 6, "kT", "Lebwohl-Lasher coupling"},
    {"c_perp", "number", 1.0, "1/a0", "spontaneous curvature across the director when active"},
    {"fraction", "number", 0.9, "1", "N0+/N, target fraction of active zone vertices",
     min = 0, max = 1},
    {"mu_n", "number", 10, "1", "mu x N (mu = mu_n / N, N = zone size)", min = 0},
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
  }
end

--[[ hydra.declare{protocol = name, about = text, defaults = {name = value},
extra = {declarations}} -> P: the shared declarations with the protocol's
defaults, then its own; raises for a default naming no parameter ]]
function hydra.declare(spec)
  local decl = shared()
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
in the form of MODEL.md section 3 ]]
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
  local sim = tentacle.hydra{n = P.n, length_ratio = P.length_ratio, seed = P.seed}
  local Z = sim:info()
  sim:set_terms{aniso = true, ll = true}
  sim:set{eps_ll = C.eps_ll, temperature = P.temperature, sigma = P.sigma,
          sigma_phi = P.sigma_phi, moves = {flip = P.flips}}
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
  -- activity
  if active == "all" then
    sim:set_vertex(sim:all(), {cperp = P.c_perp})
  elseif active ~= "none" then
    local zone = active == "everywhere" and sim:all() or Z.cap
    if Z.pinned_head then zone = zone - Z.head end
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

--[[ hydra.series(path, columns) -> writer: a CSV file with a header row;
writer:row(t) writes t[column] for each column (flushing), writer:close() ]]
function hydra.series(path, columns)
  local f = assert(io.open(path, "w"))
  f:write(table.concat(columns, ","), "\n")
  f:flush()
  local w = {}
  function w:row(t)
    local out = {}
    for i, c in ipairs(columns) do
      local v = t[c]
      if math.type(v) == "float" then out[i] = string.format("%.10g", v)
      else out[i] = tostring(v == nil and "" or v) end
    end
    f:write(table.concat(out, ","), "\n")
    f:flush()
  end
  function w:close() if f then f:close() f = nil end end
  return w
end

hydra.COLUMNS = {"sweep", "stage", "energy", "bend", "par", "perp", "ll", "nplus", "fraction",
                 "A", "area", "volume", "acc_shift", "acc_rotate", "acc_flip", "seconds"}

-- one row of the standard columns
function hydra.sample(sim, stage, t0)
  local e, a, act = sim:energy(), sim:acceptance(), sim:activity_info()
  return {sweep = sim:sweeps(), stage = stage, energy = e.total, bend = e.bend, par = e.par,
          perp = e.perp, ll = e.ll, nplus = act and act.nplus or 0,
          fraction = act and act.fraction or 0, A = act and act.A or 0, area = sim:area(),
          volume = sim:volume(), acc_shift = a.shift, acc_rotate = a.rotate, acc_flip = a.flip,
          seconds = os.clock() - t0}
end

--[[ hydra.run(sim, P, Z [, opts]) -> {sweeps, interrupted, seconds}. The
stages: 'equilibrate' (P.equilibrate sweeps, activity off) and 'grow'
(P.sweeps sweeps, activity on when there is one). series.csv in P.out
gets a row every P.sample_every sweeps; zones=geometry re-applies the zones
every P.rezone_every sweeps; opts.hooks ({every =, fn = fn(sim, k)}) are
output hooks for both stages (VTU frames, pictures: a later step). ]]
function hydra.run(sim, P, Z, opts)
  opts = opts or {}
  local t0 = os.clock()
  local series = hydra.series(P.out .. "/series.csv", hydra.COLUMNS)
  local total = P.equilibrate + P.sweeps
  local progress = math.max(P.sample_every, (total // 10 // P.sample_every) * P.sample_every)
  local done_all, interrupted = 0, false
  local stages = {
    {name = "equilibrate", sweeps = P.equilibrate, activity = false},
    {name = "grow", sweeps = P.sweeps, activity = sim:activity_info() ~= nil},
  }
  local geometric = P.zones == "geometry"
  for _, st in ipairs(stages) do
    if st.sweeps > 0 and not interrupted then
      local hooks = {}
      for _, h in ipairs(opts.hooks or {}) do hooks[#hooks + 1] = h end
      if geometric then
        hooks[#hooks + 1] = {every = P.rezone_every, fn = function(s) rezone(s, Z) end}
      end
      local done
      done, interrupted = sim:run{
        sweeps = st.sweeps, activity = st.activity, hooks = hooks, every = P.sample_every,
        sample = function(s, k)
          local row = hydra.sample(s, st.name, t0)
          series:row(row)
          if not opts.quiet and (done_all + k) % progress == 0 then
            io.write(string.format("%-11s sweep %7d  E %12.2f  N+/N %.3f  acc %.2f %.2f %.3f  %6.1fs\n",
              st.name, row.sweep, row.energy, row.fraction, row.acc_shift, row.acc_rotate,
              row.acc_flip, row.seconds))
            io.flush()
          end
        end}
      done_all = done_all + done
    end
  end
  series:close()
  local seconds = os.clock() - t0
  tentacle.record{sweeps_done = done_all, interrupted = interrupted, cpu_seconds = seconds}
  return {sweeps = done_all, interrupted = interrupted, seconds = seconds}
end

return hydra
