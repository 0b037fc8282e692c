--[[
resolution.lua: the three head scenarios of Mukherjee & Sain (defect =
aster, ring, none: as aster.lua, ring.lua, nodefect.lua) with a probe of
the defects round each tube, for the resolution series of
docs/resolution.md (scripts/resolution). Every probe_every sweeps it
writes probe.csv in the run directory, one row per tube:

  sweep, tube (index, longest first), radius, length, base_x/y/z,
  polar_deg, region_q_<r>, screening, half_spacing, minus1, minus2
  (observe.tube_probe, docs/observables.md)

The lengths of the analysis scale with the body: give the cell's values
(scripts/resolution sets apex_reach, track_*, tube_match, birth_near,
defect_link and c_perp from the body radius).

  tentacle run protocols/resolution.lua defect=aster [name=value ...]
]]
local csv = require "tentacle.series"
local hydra = require "tentacle.hydra"
local observe = require "tentacle.observe"

local P = hydra.declare{
  protocol = "resolution",
  about = "a head scenario with a probe of the defects round each tube (probe.csv)",
  extra = {
    {"probe_every", "integer", 500, "sweeps", "interval of the probe (probe.csv)", min = 1},
  },
}

local sim, Z = hydra.build(P)
print(string.format("resolution: defect %s, %d vertices, body radius %.3f a0, c_perp %g -> %s",
  P.defect, sim:size(), Z.radius, P.c_perp, P.out))

-- the probe's file, continued on resume: the rows before the first probe
-- of this invocation are kept (a resumed run repeats the later ones)
local writer
local function probe(s)
  local sweep = s:sweeps()
  local path = P.out .. "/probe.csv"
  if not writer then
    local keep = 0
    local f = io.open(path, "r")
    if f then
      f:close()
      for _, r in ipairs(csv.read(path)) do
        if r.sweep < sweep then keep = keep + 1 end
      end
    end
    writer = csv.writer(path, observe.probe_columns(observe.PROBE_REACHES), f and keep or nil)
  end
  local c_ref = P.c_perp > 0 and P.c_perp or 1
  -- the body is stiff: its frame stays the built one (axis z, centre on
  -- the cap's base)
  local tubes = s:tubes{c_ref = c_ref, link = P.defect_link, vertices = true}
  for _, t in ipairs(tubes) do
    local b = {t.base[1], t.base[2], t.base[3] - Z.z_cap}
    t.polar = math.acos(math.max(-1, math.min(1, b[3] / math.sqrt(b[1]^2 + b[2]^2 + b[3]^2))))
  end
  local rows = observe.tube_probe(sweep, observe.PROBE_REACHES,
    {tubes = tubes, faces = s:faces(), q = s:charges(), x = s:positions(),
     defects = s:defects{link = P.defect_link}})
  for _, row in ipairs(rows) do writer:row(row) end
end

local r = hydra.run(sim, P, Z, {hooks = {{every = P.probe_every, fn = probe}}})
if writer then writer:close() end
print(string.format("resolution: %d sweeps in %.1f s%s", r.sweeps, r.seconds,
  r.interrupted and " (interrupted)" or ""))

return sim, Z, P
