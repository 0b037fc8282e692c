-- vesicle.lua: the plain Helfrich sphere runs and samples
local tspec = require "tentacle.spec"
local PC = require "protocheck"

describe("proto_vesicle", function()
  it("runs the plain Helfrich sphere and samples", function()
    local sim, P = PC.run("vesicle", {"nu=4", "sweeps=400", "sample_every=100"})
    assert.are.equal(400, sim:sweeps(), "sweeps")
    assert.are.equal(false, sim:terms().aniso, "no nematic terms")
    assert.are.equal(nil, sim:directors(), "no directors")
    local csv = tspec.read(P.out .. "/series.csv")
    local rows = 0
    for _ in csv:gmatch("\n") do rows = rows + 1 end
    assert.are.equal(5, rows, "header + 4 samples")
  end)
end)
