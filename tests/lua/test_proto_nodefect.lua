-- nodefect.lua: nothing pinned, the head is part of the soft cap and zone
local PC = require "protocheck"

describe("proto_nodefect", function()
  it("pins nothing; the head is part of the soft cap and zone", function()
    local sim, Z, P = PC.run("nodefect", {"n=600", "sweeps=300", "equilibrate=0"})
    assert.are.equal(0, #sim:pinned(), "nothing pinned")
    assert.is_truthy(#(Z.zone * Z.head) == #Z.head, "the head is in the activity zone")
    assert.are.equal(P.kappa, sim:values("kappa")[Z.apex], "the head is soft")
    assert.are.equal(300, sim:sweeps(), "sweeps")
  end)
end)
