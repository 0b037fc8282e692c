--[[
aster.lua: scenario 1 of Mukherjee & Sain (figure "Tentacles resulting
from non-equilibrium simulations", panel A): the hydra body plan with an
aster-like +1 defect pinned at the head (the apex and its two rings of
neighbours: positions, connectivity and directors frozen, each director
along the link to the apex projected on its tangent plane). The cap
(kappa = 10, 100x stiffer body) is the activity zone: N0+/N = 0.9 of its
vertices (outside the head) start active with c_perp = 1, and after every
sweep f_switch = 0.1 of them are switched with the paper's rates (mu =
mu_n / N, mu_n = 50). Active patches should bud into tubes carrying +1 defects at their
tips. Parameters: kperp = 30, kpar = 20, eps_LL = 6 (reading=r2010 for
the alternative reading of the coefficients).

  tentacle run protocols/aster.lua [name=value ...]
  tentacle params protocols/aster.lua
]]
local hydra = require "tentacle.hydra"

local P = hydra.declare{
  protocol = "aster",
  about = "aster +1 defect pinned at the head; tubes grow from active patches on the cap",
  defaults = {defect = "aster"},
}
local sim, Z = hydra.build(P)
print(string.format("aster: %d vertices, cap zone %d (N0+ = %.0f), head %d pinned; %d + %d sweeps -> %s",
  sim:size(), #Z.zone, P.fraction * #Z.zone, #Z.head, P.equilibrate, P.sweeps, P.out))
local r = hydra.run(sim, P, Z)
print(string.format("aster: %d sweeps in %.1f s%s", r.sweeps, r.seconds,
  r.interrupted and " (interrupted)" or ""))

return sim, Z, P
