-- kernel_spec.lua: a spec on the kernel's Lua API (docs/testing.md,
-- example 1). Run it: tentacle test tests/examples/kernel_spec.lua
local tentacle = require "tentacle"
require "tentacle.spec"  -- adds assert.error_contains

describe("a sphere", function()
  local sim
  before_each(function()
    sim = tentacle.icosphere{nu = 8, seed = 1}  -- 642 vertices
    sim:set_vertex(sim:all(), {kappa = 10})
  end)
  after_each(function() sim:close() end)

  it("has the bending energy 8 pi kappa of a sphere", function()
    -- Helfrich: (kappa / 2) (2H)^2 over a sphere is 8 pi kappa at any
    -- radius; the discrete energy of this mesh is 0.46 % low (the error
    -- falls as 1 / nu^2), so 1 % is the tolerance
    local exact = 8 * math.pi * 10
    assert.near(exact, sim:energy().bend, 0.01 * exact)
  end)

  it("keeps its running energy and mesh through Monte Carlo sweeps", function()
    sim:run{sweeps = 50}
    local e, full = sim:energy().total, sim:energy_full().total
    -- the running total is a sum of 50 * 642 * 3 move differences:
    -- equal to the full recomputation to rounding
    assert.near(full, e, 1e-9 * math.abs(full))
    assert.is_true(sim:check())
  end)

  it("rejects a bad value by name", function()
    assert.error_contains(function() sim:set{temperature = 0} end,
      "sim:set: beta must be in (0, inf), got inf")
  end)
end)
