--[[
nodefect.lua: scenario 3 of Mukherjee & Sain (figure "Tentacles resulting
from non-equilibrium simulations", panel C): no defect held at the head.
Nothing is pinned; the head (apex and two rings) is an ordinary part of
the cap: soft, in the activity zone, free to move, rotate and flip (only
the initial active vertices are placed outside it, as in the paper). The
paper still finds tubes: the activity, not the defect, drives them.

  tentacle run protocols/nodefect.lua [name=value ...]
]]
local hydra = require "tentacle.hydra"

local P = hydra.declare{
  protocol = "nodefect",
  about = "no defect at the head; nothing pinned",
  defaults = {defect = "none"},
}
local sim, Z = hydra.build(P)
print(string.format("nodefect: %d vertices, cap zone %d, nothing pinned -> %s",
  sim:size(), #Z.zone, P.out))
local r = hydra.run(sim, P, Z)
print(string.format("nodefect: %d sweeps in %.1f s%s", r.sweeps, r.seconds,
  r.interrupted and " (interrupted)" or ""))

return sim, Z, P
