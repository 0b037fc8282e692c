-- nematic_shell.lua: a nematic on a rigid sphere anneals to four +1/2
-- defects near the corners of a tetrahedron (109.47 degrees apart)
local tentacle = require "tentacle"
local tspec = require "tentacle.spec"
local E = require "testenv"
local PC = require "protocheck"

describe("proto_nematic_shell", function()
  it("anneals a nematic sphere to four +1/2 defects near a tetrahedron", function()
    local sim, P, S = PC.run("nematic_shell", {"quiet=true"})
    assert.are.equal(P.sweeps, sim:sweeps(), "sweeps")
    -- rigid: the positions are the fresh icosphere's, bit for bit
    local fresh = tentacle.icosphere{nu = P.nu, seed = P.seed}
    PC.same_rows(sim:positions(), fresh:positions(), sim:all():indices(), "position")
    assert.are.equal(2, S.total_charge, "total charge")
    assert.are.equal(4, #S.defects, "four charged defects")
    for i, d in ipairs(S.defects) do assert.are.equal(0.5, d.charge,
      "defect " .. i .. " is +1/2") end
    assert.is_truthy(math.abs(S.mean_angle - 109.47) <= 10, "mean angle " .. S.mean_angle)
    assert.are.equal(true, S.pass, "pass")
    local j = assert(tentacle.read_json(P.out .. "/summary.json"))
    assert.are.equal(S.mean_angle, j.mean_angle, "summary.json")
    assert.is_truthy(tspec.read(P.out .. "/shell.png"):sub(2, 4) == "PNG", "picture")
    assert.is_truthy(#tspec.read(P.out .. "/final.vtu") > 0, "frame")
    assert.are.equal(true,
      tentacle.render_vtu(P.out .. "/final.vtu", P.out .. "/again.png",
        {color = "charge"}), "the frame's charges render")
    assert.error_contains(function() fresh:render(E.tmp .. "/y.png", {color = "charge"}) end,
      "'charge' needs directors")
  end)
end)
