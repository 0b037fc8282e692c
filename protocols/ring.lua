--[[
ring.lua: scenario 2 of Mukherjee & Sain (figure "Tentacles resulting
from non-equilibrium simulations", panel B): as aster.lua, but the +1
defect pinned at the head is ring-like: each director of the two rings
around the apex points at its neighbour along the same ring (azimuthal).
The paper finds tubes grow with either defect (and without one): the head
defect is not what nucleates them.

  tentacle run protocols/ring.lua [name=value ...]
]]
local hydra = require "tentacle.hydra"

local P = hydra.declare{
  protocol = "ring",
  about = "ring +1 defect (azimuthal directors) pinned at the head",
  defaults = {defect = "ring"},
}
local sim, Z = hydra.build(P)
print(string.format("ring: %d vertices, cap zone %d, head %d pinned -> %s",
  sim:size(), #Z.zone, #Z.head, P.out))
local r = hydra.run(sim, P, Z)
print(string.format("ring: %d sweeps in %.1f s%s", r.sweeps, r.seconds,
  r.interrupted and " (interrupted)" or ""))

return sim, Z, P
