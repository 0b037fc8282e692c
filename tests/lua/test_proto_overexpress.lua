-- overexpress.lua: cperp = c_perp on every vertex, trunk and head included
local T = require "check"
local PC = require "protocheck"
local sim, Z, P = PC.run("overexpress", {"n=600", "sweeps=300", "equilibrate=0", "c_perp=0.8"})
local cp = sim:values("cperp")
for i = 1, sim:size() do
  if cp[i] ~= 0.8 then error("vertex " .. i .. " has cperp " .. cp[i]) end
end
T.eq(sim:activity_info(), nil, "no switching by default")
T.eq(sim:values("kappa")[1], P.kappa, "soft trunk by default (body_ratio = 1)")
T.eq(sim:sweeps(), 300, "sweeps")
PC.check_head(sim, Z, P)
T.done("proto overexpress")
