-- overexpress.lua: cperp = c_perp on every vertex, trunk and head included,
-- every vertex active
local T = require "check"
local PC = require "protocheck"
local sim, Z, P = PC.run("overexpress", {"n=600", "sweeps=300", "equilibrate=0", "c_perp=0.8"})
local cp = sim:values("cperp")
for i = 1, sim:size() do
  if cp[i] ~= 0.8 then error("vertex " .. i .. " has cperp " .. cp[i]) end
end
-- by default every vertex is active for the whole run: an activity over
-- all vertices, all on, none ever tried or switched
local a = sim:activity_info()
T.eq(a.n, sim:size(), "the activity covers every vertex")
T.eq(a.nplus, sim:size(), "every vertex active")
T.eq(a.f_switch, 0, "no switching by default")
T.eq(a.tries + a.on + a.off, 0, "no switch tried")
T.eq(sim:values("kappa")[1], P.kappa, "soft trunk by default (body_ratio = 1)")
T.eq(sim:sweeps(), 300, "sweeps")
PC.check_head(sim, Z, P)
T.done("proto overexpress")
