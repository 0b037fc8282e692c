-- aster_spec.lua: a spec on a protocol's outcome (docs/testing.md,
-- example 2): the aster protocol run through the host at a small size,
-- its summary.json and series.csv read back as Lua tables.
-- Run it: tentacle test tests/examples/aster_spec.lua
local spec = require "tentacle.spec"

describe("the aster protocol at n = 600", function()
  local r
  setup(function()
    r = spec.run("aster",  -- the installed protocol; a path works too
                 {n = 600, equilibrate = 50, sweeps = 300, sample_every = 50, seed = 3})
  end)
  teardown(spec.cleanup)

  it("completes the sweeps asked for", function()
    assert.is_true(r.summary.complete)
    assert.are.equal(350, r.params.derived.sweeps_done)
    assert.are.equal(7, #r.series)  -- a row every 50 sweeps
  end)

  it("has total defect charge 2 in every sample (Poincare-Hopf)", function()
    -- the director's defect charges on a closed surface of genus 0 sum to
    -- its Euler characteristic, 2, exactly
    for _, row in ipairs(r.series) do assert.are.equal(2, row.charge) end
    local total = 0
    for _, d in ipairs(r.summary.defects) do total = total + d.charge end
    assert.are.equal(2, total)
  end)

  it("keeps the active fraction of the zone near its target", function()
    -- N0+/N = 0.9 by default. Of the zone's n = 159 vertices a binomial
    -- count varies by sqrt(n 0.9 0.1) = 3.8, 0.024 of n, and the
    -- neighbour factor pushes <N+>/N a little above its target (docs/model.md
    -- section 5): 0.1 is four such deviations
    local a = r.summary.activity
    assert.near(a.target / a.n, a.nplus / a.n, 0.1)
  end)
end)
