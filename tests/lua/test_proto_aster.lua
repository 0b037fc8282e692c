-- aster.lua at small N: runs, pins the head bit for bit, records the run
local tspec = require "tentacle.spec"
local PC = require "protocheck"

describe("proto_aster", function()
  it("runs at small N, pins the head bit for bit, records the run", function()
    local sim, Z, P = PC.run("aster", {"n=600", "sweeps=300", "equilibrate=50", "sample_every=50"})
    assert.are.equal(350, sim:sweeps(), "sweeps done")
    PC.check_head(sim, Z, P)
    assert.are.equal(#Z.head, #sim:pinned(), "only the head is pinned")
    assert.is_truthy(sim:check(), "mesh valid")
    local info = sim:activity_info()
    assert.is_truthy(info and info.n == #Z.zone and info.tries > 0, "activity ran")
    assert.are.equal(0, #(sim:active() * Z.head), "no active head vertex")
    assert.are.equal(7, PC.series_rows(P), "series rows: 350 / 50")
    local json = tspec.read(P.out .. "/params.json")
    for _, want in ipairs{'"protocol": "aster"', '"version": "', '"seed": 1', '"file": "',
                          '"fraction": {', '"unit": "kT"', '"derived": {', '"sweeps_done": 350'} do
      assert.is_truthy(json:find(want, 1, true), "params.json has " .. want)
    end
    local ri = require("tentacle").run_info()
    assert.are.equal("aster", ri.protocol, "run_info protocol")
    assert.are.equal(1, ri.seed, "run_info seed")
    assert.are.equal(P.out, ri.out, "run_info out")
    assert.is_truthy(ri.file:find("aster.lua$"), "run_info file")
    assert.near(sim:energy_full().total, sim:energy().total, 1e-8 * math.abs(sim:energy_full().total),
      "energy")
  end)
end)
