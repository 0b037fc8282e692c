-- ring.lua at small N: the ring head stays bit-identical; geometric zones
local T = require "check"
local PC = require "protocheck"
local sim, Z, P = PC.run("ring", {"n=600", "sweeps=300", "equilibrate=0", "zones=geometry",
                                  "rezone_every=50", "reading=r2010"})
T.eq(sim:sweeps(), 300, "sweeps done")
PC.check_head(sim, Z, P)
T.eq(Z.C.kpar, 40, "r2010 reading: kpar x 2") T.eq(Z.C.eps_ll, 9, "r2010 reading: eps x 1.5")
T.eq(sim:get().eps_ll, 9, "eps_ll applied")
-- geometric zones: every zone vertex lies above the cap's base
for _, i in ipairs(Z.zone:indices()) do
  local _, _, z = sim:position(i)
  if i and z < Z.z_cap - 2 then error("zone vertex far below z_cap") end
end
T.done("proto ring")
