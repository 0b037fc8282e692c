-- noflip.lua: zero flip attempts, everything else as aster
local PC = require "protocheck"

describe("proto_noflip", function()
  it("makes no flip attempt, everything else as aster", function()
    local sim, Z, P = PC.run("noflip", {"n=600", "sweeps=300", "equilibrate=20"})
    local a = sim:acceptance()
    assert.are.equal(0, a.attempts.flip, "no flip attempts")
    assert.is_truthy(a.attempts.shift > 0 and a.attempts.rotate > 0, "shifts and rotations ran")
    assert.are.equal(false, P.flips, "flips parameter off")
    PC.check_head(sim, Z, P)
  end)
end)
