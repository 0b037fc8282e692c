-- nematic_shell.lua: a nematic on a rigid sphere anneals to four +1/2
-- defects near the corners of a tetrahedron (109.47 degrees apart)
local tentacle = require "tentacle"
local T = require "check"
local PC = require "protocheck"
local sim, P, S = PC.run("nematic_shell", {"quiet=true"})
T.eq(sim:sweeps(), P.sweeps, "sweeps")
-- rigid: the positions are the fresh icosphere's, bit for bit
local fresh = tentacle.icosphere{nu = P.nu, seed = P.seed}
PC.same_rows(sim:positions(), fresh:positions(), sim:all():indices(), "position")
T.eq(S.total_charge, 2, "total charge")
T.eq(#S.defects, 4, "four charged defects")
for i, d in ipairs(S.defects) do T.eq(d.charge, 0.5, "defect " .. i .. " is +1/2") end
T.ok(math.abs(S.mean_angle - 109.47) <= 10, "mean angle " .. S.mean_angle)
T.eq(S.pass, true, "pass")
local j = assert(tentacle.read_json(P.out .. "/summary.json"))
T.eq(j.mean_angle, S.mean_angle, "summary.json")
T.ok(T.read(P.out .. "/shell.png"):sub(2, 4) == "PNG", "picture")
T.ok(#T.read(P.out .. "/final.vtu") > 0, "frame")
T.eq(tentacle.render_vtu(P.out .. "/final.vtu", P.out .. "/again.png", {color = "charge"}), true,
  "the frame's charges render")
T.raises(function() fresh:render(T.tmp .. "/y.png", {color = "charge"}) end,
  "'charge' needs directors")
T.done("proto nematic_shell")
