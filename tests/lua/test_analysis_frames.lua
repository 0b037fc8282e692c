-- analysis on a frame the overexpression protocol grew (tests/data/README.md):
-- the Lua view of the charges and of the tube detector's branches
require "tentacle.spec"  -- assert.error_contains
local tentacle = require "tentacle"
local E = require "testenv"

describe("analysis_frames", function()
  it("reads the charges and tube branches of a frame grown by overexpress", function()
    local sim = tentacle.hydra{n = 1000}
    assert.are.equal(1000, sim:size(), "a sim of the frame's size")
    assert(sim:restore(E.src .. "/tests/data/overexpress_n1000_41k.tt"))
    local q, total, warn = sim:charges()
    assert.are.equal(2, total, "total charge exactly 2")
    assert.are.equal(nil, warn, "no face above 1/2")
    local sum = 0
    for _, x in ipairs(q) do
      assert.is_truthy(x == 0 or x == 0.5 or x == -0.5, "face charge " .. x)
      sum = sum + x
    end
    assert.are.equal(2, sum, "faces sum to the total")
    -- the whole surface is tubular: split into arms, each with a +1 tip
    local tubes = sim:tubes{c_ref = 1}
    assert.is_truthy(#tubes >= 5, "arms of the network: " .. #tubes)
    local roots = 0
    for i, t in ipairs(tubes) do
      assert.is_truthy(2 * t.nv < sim:size(), "tube " .. i .. " holds less than half the surface")
      assert.is_truthy(t.radius >= 1 and t.radius <= 2.6 and t.radius_c1 >= 1 and t.radius_c1 <= 2.6,
        string.format("tube %d radii %g, %g", i, t.radius, t.radius_c1))
      if t.parent then
        assert.is_truthy(t.parent >= 1 and t.parent <= #tubes and t.parent ~= i,
          "parent in the list")
      else
        roots = roots + 1
      end
    end
    assert.is_truthy(roots >= 1, "at least one tube stands on the rest")
    -- without the branch split the network is one tube
    local one = sim:tubes{c_ref = 1, branch = 1e9}
    assert.are.equal(1, #one, "branch = 1e9: one tube")
    assert.error_contains(function() sim:tubes{branch = -1} end, "branch must be >= 0, got -1")
  end)
end)
