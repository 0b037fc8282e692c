-- ring.lua at small N: the ring head stays bit-identical; geometric zones
local PC = require "protocheck"

describe("proto_ring", function()
  it("keeps the ring head bit-identical; geometric zones", function()
    local sim, Z, P = PC.run("ring", {"n=600", "sweeps=300", "equilibrate=0", "zones=geometry",
                                      "rezone_every=50", "reading=r2010"})
    assert.are.equal(300, sim:sweeps(), "sweeps done")
    PC.check_head(sim, Z, P)
    assert.are.equal(40, Z.C.kpar, "r2010 reading: kpar x 2")
    assert.are.equal(9, Z.C.eps_ll, "r2010 reading: eps x 1.5")
    assert.are.equal(9, sim:get().eps_ll, "eps_ll applied")
    -- geometric zones: every zone vertex lies above the cap's base
    for _, i in ipairs(Z.zone:indices()) do
      local _, _, z = sim:position(i)
      if i and z < Z.z_cap - 2 then error("zone vertex far below z_cap") end
    end
  end)
end)
