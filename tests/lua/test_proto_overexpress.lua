-- overexpress.lua: cperp = c_perp on every vertex, trunk and head included,
-- every vertex active
local PC = require "protocheck"

describe("proto_overexpress", function()
  it("sets cperp = c_perp everywhere, every vertex active", function()
    local sim, Z, P = PC.run("overexpress", {"n=600", "sweeps=300", "equilibrate=0", "c_perp=0.8"})
    local cp = sim:values("cperp")
    for i = 1, sim:size() do
      if cp[i] ~= 0.8 then error("vertex " .. i .. " has cperp " .. cp[i]) end
    end
    -- by default every vertex is active for the whole run: an activity over
    -- all vertices, all on, none ever tried or switched
    local a = sim:activity_info()
    assert.are.equal(sim:size(), a.n, "the activity covers every vertex")
    assert.are.equal(sim:size(), a.nplus, "every vertex active")
    assert.are.equal(0, a.f_switch, "no switching by default")
    assert.are.equal(0, a.tries + a.on + a.off, "no switch tried")
    assert.are.equal(P.kappa, sim:values("kappa")[1], "soft trunk by default (body_ratio = 1)")
    assert.are.equal(300, sim:sweeps(), "sweeps")
    PC.check_head(sim, Z, P)
  end)
end)
