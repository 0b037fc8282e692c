-- aster.lua at small N: runs, pins the head bit for bit, records the run
local T = require "check"
local PC = require "protocheck"
local sim, Z, P = PC.run("aster", {"n=600", "sweeps=300", "equilibrate=50", "sample_every=50"})
T.eq(sim:sweeps(), 350, "sweeps done")
PC.check_head(sim, Z, P)
T.eq(#sim:pinned(), #Z.head, "only the head is pinned")
T.ok(sim:check(), "mesh valid")
local info = sim:activity_info()
T.ok(info and info.n == #Z.zone and info.tries > 0, "activity ran")
T.eq(#(sim:active() * Z.head), 0, "no active head vertex")
T.eq(PC.series_rows(P), 7, "series rows: 350 / 50")
local json = T.read(P.out .. "/params.json")
for _, want in ipairs{'"protocol": "aster"', '"version": "', '"seed": 1', '"file": "',
                      '"fraction": {', '"unit": "kT"', '"derived": {', '"sweeps_done": 350'} do
  T.ok(json:find(want, 1, true), "params.json has " .. want)
end
local ri = require("tentacle").run_info()
T.eq(ri.protocol, "aster", "run_info protocol") T.eq(ri.seed, 1, "run_info seed")
T.eq(ri.out, P.out, "run_info out") T.ok(ri.file:find("aster.lua$"), "run_info file")
T.near(sim:energy().total, sim:energy_full().total, 1e-8 * math.abs(sim:energy_full().total), "energy")
T.done("proto aster")
