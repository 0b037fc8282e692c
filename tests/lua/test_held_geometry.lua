-- test_held_geometry.lua: trunk_directors=held under zones=geometry: the
-- held set follows the re-zoning (protocheck.check_held after the last)
local PC = require "protocheck"

describe("held trunk directors, geometric zones", function()
  it("hold what is body after the last re-zoning", function()
    local sim, Z, P = PC.run("aster", {"n=600", "sweeps=400", "equilibrate=50", "quiet=1",
                                       "seed=5", "zones=geometry", "rezone_every=50"}, "held-geometry")
    PC.check_held(sim, Z, P)
  end)
end)
