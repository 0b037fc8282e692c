-- vesicle.lua: the plain Helfrich sphere runs and samples
local T = require "check"
local PC = require "protocheck"
local sim, P = PC.run("vesicle", {"nu=4", "sweeps=400", "sample_every=100"})
T.eq(sim:sweeps(), 400, "sweeps")
T.eq(sim:terms().aniso, false, "no nematic terms")
T.eq(sim:directors(), nil, "no directors")
local csv = T.read(P.out .. "/series.csv")
local rows = 0
for _ in csv:gmatch("\n") do rows = rows + 1 end
T.eq(rows, 5, "header + 4 samples")
T.done("proto vesicle")
