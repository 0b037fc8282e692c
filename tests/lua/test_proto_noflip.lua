-- noflip.lua: zero flip attempts, everything else as aster
local T = require "check"
local PC = require "protocheck"
local sim, Z, P = PC.run("noflip", {"n=600", "sweeps=300", "equilibrate=20"})
local a = sim:acceptance()
T.eq(a.attempts.flip, 0, "no flip attempts")
T.ok(a.attempts.shift > 0 and a.attempts.rotate > 0, "shifts and rotations ran")
T.eq(P.flips, false, "flips parameter off")
PC.check_head(sim, Z, P)
T.done("proto noflip")
