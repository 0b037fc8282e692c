-- test_probe.lua: observe.tube_probe on a constructed configuration (two
-- tubes, five faces, three defects) against values worked out by hand:
-- each tube's disc charge by reach, its screening radius, half-spacing
-- and the distances of the two nearest -1/2 defects, all in its radii
local observe = require "tentacle.observe"

local function sel(list)
  return {indices = function() return list end}
end

describe("tube probe", function()
  it("measures the charge round each tube on a constructed configuration", function()
    -- tube 1: vertices 1-3, radius 1, base at the origin; tube 2: vertices
    -- 10-12, radius 2, base at (10, 0, 0); vertices 4-9 in no tube
    local x = {}
    local function put(v, p) x[3 * v - 2], x[3 * v - 1], x[3 * v] = p[1], p[2], p[3] end
    for v = 1, 12 do put(v, {0, 0, 0}) end
    put(4, {2.5, 1, 0}); put(5, {2.5, -1, 0}); put(6, {2.5, 0, 0})  -- centroid (2.5, 0, 0)
    put(7, {0, 3.2, 1}); put(8, {0, 3.2, -1}); put(9, {0, 3.2, 0})  -- centroid (0, 3.2, 0)
    local faces = {1, 2, 3,    4, 5, 6,    7, 8, 9,    3, 10, 4,    10, 11, 12}
    local q = {0.5, -0.5, -0.5, 0.5, 0.5}  -- the fourth face touches both tubes
    local tubes = {
      {radius = 1, length = 5, base = {0, 0, 0}, vertices = sel{1, 2, 3}, polar = math.pi / 2},
      {radius = 2, length = 7, base = {10, 0, 0}, vertices = sel{10, 11, 12}},
    }
    local defects = {{charge = -0.5, x = {2.5, 0, 0}}, {charge = -0.5, x = {0, 3.2, 0}},
                     {charge = 1, x = {0, 0, 5}}}
    local reaches = {1, 2, 2.5, 3, 3.5, 4, 5, 6, 8}
    local rows = observe.tube_probe(40, reaches, {tubes = tubes, faces = faces, q = q, x = x,
                                                  defects = defects})
    assert.are.equal(2, #rows)
    -- tube 1: tip 1/2 + shared 1/2; -1/2 at 2.5 radii, -1/2 at 3.2 radii
    local want1 = {1, 1, 0.5, 0.5, 0, 0, 0, 0, 0}
    -- tube 2: tip 1/2 + shared 1/2; -1/2 at 7.5 / 2 = 3.75 radii, -1/2 at
    -- sqrt(10^2 + 3.2^2) / 2 = 5.2498 radii
    local want2 = {1, 1, 1, 1, 1, 0.5, 0.5, 0, 0}
    for k, r in ipairs(reaches) do
      local key = "region_q_" .. (string.format("%g", r):gsub("%.", "_"))
      assert.are.equal(want1[k], rows[1][key], "tube 1 at " .. r)
      assert.are.equal(want2[k], rows[2][key], "tube 2 at " .. r)
    end
    assert.are.equal(3.5, rows[1].screening)
    assert.are.equal(6, rows[2].screening)
    assert.near(5, rows[1].half_spacing, 1e-12)
    assert.near(2.5, rows[2].half_spacing, 1e-12)
    assert.near(2.5, rows[1].minus1, 1e-12)
    assert.near(3.2, rows[1].minus2, 1e-12)
    assert.near(3.75, rows[2].minus1, 1e-12)
    assert.near(math.sqrt(100 + 3.2 ^ 2) / 2, rows[2].minus2, 1e-12)
    assert.near(90, rows[1].polar_deg, 1e-12)
    assert.are.equal(nil, rows[2].polar_deg)
    assert.are.equal(40, rows[2].sweep)
    -- one tube alone: no half-spacing; nothing at or below 0: no screening
    local one = observe.tube_probe(0, {1, 2}, {tubes = {tubes[2]}, faces = faces, q = q, x = x,
                                               defects = {}})
    assert.are.equal(nil, one[1].half_spacing)
    assert.are.equal(nil, one[1].screening)
    assert.are.equal(nil, one[1].minus1)
  end)
end)
