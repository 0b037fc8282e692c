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

    -- the markers sit on the four +1/2 defects: each defect's position
    -- (the run's own analysis) projected by the documented camera (front:
    -- right +x, up +z; span a0 across the 400 pixels, centre at the
    -- origin) is magenta where it faces the viewer (y < 0), and not where
    -- it lies behind the sphere
    if tentacle.render_available then
      local W, span = 400, 3 * S.radius
      local png = P.out .. "/marks.png"
      assert.is_truthy(tentacle.render_vtu(P.out .. "/final.vtu", png,
        {view = "front", width = W, height = W, center = {0, 0, 0}, span = span,
         defects = true}), "markers")
      local args, seen = {}, {}
      for _, d in ipairs(S.defects) do
        local x, z = W / 2 + d.position[1] * W / span, W / 2 - d.position[3] * W / span
        args[#args + 1] = string.format("%d %d", math.floor(x), math.floor(z))
      end
      local rc, out = tspec.sh("/usr/bin/python3 '" .. E.src .. "/tests/png_pixels.py' '" .. png ..
                               "' " .. table.concat(args, " "))
      assert.are.equal(0, rc, out)
      for r, g, b in out:gmatch("(%d+) (%d+) (%d+)") do
        seen[#seen + 1] = {tonumber(r), tonumber(g), tonumber(b)}
      end
      local front = 0
      for i, d in ipairs(S.defects) do
        local c = seen[i]
        local magenta = c[1] > 180 and c[2] < 80 and c[3] > 180
        if d.position[2] < -0.2 * S.radius then
          front = front + 1
          assert.is_truthy(magenta, string.format("defect %d (y %.2f) marked: %d %d %d", i,
                                                  d.position[2], c[1], c[2], c[3]))
        elseif d.position[2] > 0.2 * S.radius then
          assert.is_falsy(magenta, string.format("defect %d behind (y %.2f) unmarked", i,
                                                 d.position[2]))
        end
      end
      assert.is_truthy(front >= 1, "a defect faces the front view")
    end
  end)
end)
