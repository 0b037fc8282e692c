--[[
overexpress.lua: scenario 4 of Mukherjee & Sain (figure on beta-catenin
over-expression, panel B): c_perp switched on for every vertex including
the cylindrical trunk, and tubes grow all over the body. By default
(switching=false) every vertex, the head and the trunk included, carries
cperp = c_perp for the whole run and no switching happens; with
switching=true the activity zone becomes every vertex outside the head
instead of the cap. The body is as soft as the cap by default
(body_ratio=1) so tubes can grow from the trunk too; body_ratio=100 keeps
the stiff trunk of the other scenarios. The trunk's directors are free
(trunk_directors=free): the trunk is active here and grows tubes that
leave the axis.

  tentacle run protocols/overexpress.lua [name=value ...]
]]
local hydra = require "tentacle.hydra"

local P = hydra.declare{
  protocol = "overexpress",
  about = "c_perp on for every vertex including the trunk: tubes all over the body",
  defaults = {defect = "aster", body_ratio = 1, trunk_directors = "free"},
  extra = {
    {"switching", "boolean", false, "",
     "keep the activity switching on the whole body instead of cperp fixed on"},
  },
}
local sim, Z = hydra.build(P, {active = P.switching and "everywhere" or "all"})
print(string.format("overexpress: %d vertices, cperp = %g on %s -> %s", sim:size(), P.c_perp,
  P.switching and "the switching zone (all but the head)" or "every vertex", P.out))
local r = hydra.run(sim, P, Z)
print(string.format("overexpress: %d sweeps in %.1f s%s", r.sweeps, r.seconds,
  r.interrupted and " (interrupted)" or ""))

return sim, Z, P
