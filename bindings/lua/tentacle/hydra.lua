--[[
hydra.lua: the hydra body plan and its stages (Mukherjee & Sain, "Actin
driven morphogenesis in hydra"; docs/model.md section 6), on top of the
run driver tentacle.run (require "tentacle.hydra").

  hydra.declare{protocol=, about=, defaults={...}, extra={...}} -> P
      declares the shared parameters (the paper's values as defaults), the
      run driver's (tentacle.run's run.params()) and a protocol's own, and
      returns their values
  hydra.coefficients(P) -> the energy coefficients of the chosen reading
  hydra.build(P [, {active = "cap" | "all" | "everywhere" | "none"}])
      -> sim, Z: the body plan, zones, head defect and activity; Z holds
      the zone selections (cap, body, head, zone) and the geometry
      (sim:info())
  hydra.run(sim, P, Z [, opts]) -> result: tentacle.run's run.run (the
      default stages: equilibrate, then grow) with the observe writer
      ahead of the standard ones and, under zones=geometry, the
      re-zoning every rezone_every sweeps ahead of opts.hooks

Body plan: a short cylinder (tag cylinder) capped by a hemisphere (cap,
with the apex on top) and a nearly flat foot (foot). The body (cylinder
and foot) gets kappa = body_ratio x the cap's kappa so only the cap
deforms. Directors start axial on the cylinder, radial on the foot (a +1
aster at the foot pole) and random (or meridional, cap_directors=axial)
on the cap. With trunk_directors=held (the default; the paper: "the
nematic field is held parallel to the axis on the cylindrical part") the
body's directors stay so for the whole run: each body vertex's director
is the tangent projection of the axis (the flat foot's: of its radial
start, so the foot's +1 aster stays, as the paper holds it fixed) while
the vertices shift and flip as before (sim:hold); free lets them rotate
after the start. The head is the apex and its two rings: pinned, stiff, cperp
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
local observe = require "tentacle.observe"
local run = require "tentacle.run"
local LIM = tentacle.limits  -- the kernel's bounds, for checks before a call

local hydra = {}

local PI = math.pi

-- zone labels (sim:label); build tags start as labels apex=1, cap=2,
-- cylinder=3, foot=4
hydra.LABEL = {cap = 2, body = 3, head = 5}

-- the shared declarations; a protocol's defaults replace the defaults here
local function shared()
  return {
    {"n", "integer", 4000, "vertices", "approximate vertex count of the body plan",
     min = LIM.hydra_n_min, max = LIM.hydra_n_max, inherit = true},
    {"length_ratio", "number", 1.5, "1", "cylinder length over radius",
     min = LIM.hydra_ratio_min, max = LIM.hydra_ratio_max, inherit = true},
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
     choices = {"aster", "ring", "none"}, inherit = true},
    {"zones", "string", "label", "", "zones travel with vertices (label) or follow z (geometry)",
     choices = {"label", "geometry"}, inherit = true},
    {"rezone_every", "integer", 100, "sweeps", "interval of re-applying the geometric zones",
     min = 1},
    {"cap_directors", "string", "random", "", "initial cap directors",
     choices = {"random", "axial"}, inherit = true},
    {"trunk_directors", "string", "held", "",
     "body directors held (cylinder along the axis, foot aster) or free after the start",
     choices = {"held", "free"}, inherit = true},
    {"flips", "boolean", true, "", "link flips on (membrane fluidity)"},
    {"temperature", "number", 1, "kT", "temperature (beta = 1/T)", above = 0},
    {"sigma", "number", 0.1, "a0", "half width of a vertex shift", above = 0,
     max = LIM.sigma_max},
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
  for _, d in ipairs(run.params()) do decl[#decl + 1] = d end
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
-- the flat foot (a +1 aster at its pole); meridional on the cap (axial).
-- The flat foot's vertices go into flat.
local function body_director(flat)
  return function(i, x, y, _, _, _, nz)
    if math.abs(nz) > 0.9 then  -- the flat foot
      flat[#flat + 1] = i
      if x * x + y * y < 1e-12 then return 1, 0, 0 end
      return x, y, 0
    end
    return 0, 0, 1
  end
end

local AXIS = {0, 0, 1}

-- trunk_directors=held: the flat foot's directors held as the body plan
-- set them (its +1 aster), every other body vertex's along the axis
local function hold_trunk(sim, Z)
  local left = sim:hold(Z.foot, "current") + sim:hold(Z.body - Z.foot, AXIS)
  if #left > 0 then
    tentacle.fatal(string.format("hydra: %d body vertices have normals along the axis " ..
                                 "outside the flat foot: trunk_directors=held cannot hold " ..
                                 "them", #left))
  end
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
  sim:set_vertex(sim:all(), {kpar = C.kpar, kperp = C.kperp, c_par = 0})
  Z.cap = sim:tag("cap", "apex")
  Z.body = sim:tag("cylinder", "foot")
  -- initial directors: the body plan, then the cap's choice
  local flat = {}
  sim:set_directors(sim:all(), body_director(flat))
  Z.foot = sim:select(flat) - Z.cap
  if P.cap_directors == "random" then sim:set_directors(Z.cap, "random") end
  -- the head defect (the pattern pins it unless 'none')
  Z.head = sim:head{apex = Z.apex, pattern = P.defect}
  Z.pinned_head = P.defect ~= "none"
  apply_zones(sim, Z, C)
  Z.C = C
  Z.trunk_directors = P.trunk_directors
  if P.trunk_directors == "held" then hold_trunk(sim, Z) end
  Z.active = active
  Z.frame = observe.frame_reference(sim, Z)
  -- activity
  if active == "all" then
    -- every vertex active for the whole run (no switching): an activity
    -- zone of all vertices, all of them on, so frames colour them active
    Z.zone = sim:all()
    Z.initial = #Z.zone
    sim:activity{zone = Z.zone, fraction = 1, c_perp = P.c_perp, f_switch = 0,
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
    sim:activity{zone = zone, fraction = P.fraction, c_perp = P.c_perp,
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

-- re-apply the geometric zones: cap = z >= z_cap, body = the rest; with
-- held trunk directors, vertices that leave the body are released and
-- those that join it held along the axis (a vertex whose normal is along
-- the axis then stays free until the next re-zoning)
local function rezone(sim, Z)
  local cap = cap_by_place(sim, Z)
  if Z.pinned_head then cap = cap - Z.head end
  Z.cap, Z.body = cap, -cap
  if Z.pinned_head then Z.body = Z.body - Z.head end
  apply_zones(sim, Z, Z.C)
  if Z.trunk_directors == "held" then
    local held = sim:held()
    sim:hold(held * cap, false)
    sim:hold(Z.body - held, AXIS)
  end
  if Z.zone and Z.active == "cap" and #cap > 0 then
    sim:activity_zone(cap)
    Z.zone = cap
  end
end

--[[ hydra.run(sim, P, Z [, opts]) -> result: run.run (tentacle.run) with
the observe writer (tentacle.writers.observe: the body frame and apex of
Z) ahead of run.standard_writers(P) and zones=geometry's re-zoning every
P.rezone_every sweeps ahead of opts.hooks; opts as for run.run (params
and writers are set here unless given) ]]
function hydra.run(sim, P, Z, opts)
  local o = {}
  for k, v in pairs(opts or {}) do o[k] = v end
  o.params = o.params or P
  if not o.writers then
    o.writers = run.standard_writers(P)
    table.insert(o.writers, 1, require("tentacle.writers.observe")(P, Z))
  end
  if P.zones == "geometry" then
    o.hooks = {{every = P.rezone_every, fn = function(s) rezone(s, Z) end}}
    -- a branch: the zones of the parent's shape, at once
    local on_branch = o.on_branch
    o.on_branch = function(s)
      rezone(s, Z)
      if on_branch then on_branch(s) end
    end
    for _, h in ipairs(opts and opts.hooks or {}) do o.hooks[#o.hooks + 1] = h end
  end
  return run.run(sim, o)
end

return hydra
