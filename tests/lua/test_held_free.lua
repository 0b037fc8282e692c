-- test_held_free.lua: trunk_directors=free holds nothing, and the
-- cylinder's directors leave the axis (mean |d_z| below 0.98 from 1)
local PC = require "protocheck"

describe("free trunk directors", function()
  it("hold nothing; the cylinder's directors turn", function()
    local sim = PC.run("aster", {"n=600", "sweeps=400", "equilibrate=50", "quiet=1",
                                 "trunk_directors=free"}, "held-free")
    assert.are.equal(0, #sim:held(), "nothing held")
    local d, s, n = sim:directors(), 0, 0
    for _, i in ipairs(sim:tag("cylinder"):indices()) do
      s, n = s + math.abs(d[3 * i]), n + 1
    end
    assert.is_truthy(s / n < 0.98, "cylinder directors left the axis: " .. s / n)
  end)
end)
