-- nodefect.lua: nothing pinned, the head is part of the soft cap and zone
local T = require "check"
local PC = require "protocheck"
local sim, Z, P = PC.run("nodefect", {"n=600", "sweeps=300", "equilibrate=0"})
T.eq(#sim:pinned(), 0, "nothing pinned")
T.ok(#(Z.zone * Z.head) == #Z.head, "the head is in the activity zone")
T.eq(sim:values("kappa")[Z.apex], P.kappa, "the head is soft")
T.eq(sim:sweeps(), 300, "sweeps")
T.done("proto nodefect")
