--[[
noflip.lua: scenario 6 of Mukherjee & Sain: no link flips, i.e. no
membrane fluidity (no vertex diffusion through the network, no T1-like
rearrangements). Everything else is as aster.lua. The paper sees no tube
growth: fluidity is an essential ingredient.

  tentacle run protocols/noflip.lua [name=value ...]
]]
local hydra = require "tentacle.hydra"

local P = hydra.declare{
  protocol = "noflip",
  about = "as aster, but without link flips (no fluidity): no tubes expected",
  defaults = {defect = "aster", flips = false},
}
local sim, Z = hydra.build(P)
print(string.format("noflip: %d vertices, cap zone %d, flips %s -> %s",
  sim:size(), #Z.zone, P.flips and "on" or "off", P.out))
local r = hydra.run(sim, P, Z)
print(string.format("noflip: %d sweeps in %.1f s, %d flip attempts%s", r.sweeps, r.seconds,
  sim:acceptance().attempts.flip, r.interrupted and " (interrupted)" or ""))

return sim, Z, P
