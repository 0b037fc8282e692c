-- calibrate.lua: <N+>/N increases with N0+/N; calibrate.csv written
local T = require "check"
local PC = require "protocheck"
local results, P = PC.run("calibrate", {"n=600", "sweeps=600", "fractions=0.2,0.5,0.9",
                                        "replicas=1", "sample_every=10"})
T.eq(#results, 3, "three runs")
for i = 2, 3 do
  T.ok(results[i].mean > results[i - 1].mean, string.format("<N+>/N increasing: %.3f then %.3f",
       results[i - 1].mean, results[i].mean))
end
for _, r in ipairs(results) do T.eq(r.samples, 30, "samples in the measured half") end
local csv = T.read(P.out .. "/calibrate.csv")
T.ok(csv:find("^fraction,replica,seed,mean,sd,samples,sweeps\n"), "csv header")
local lines = 0
for _ in csv:gmatch("\n") do lines = lines + 1 end
T.eq(lines, 4, "csv rows")
T.ok(T.read(P.out .. "/run-0.500-1/series.csv"), "per-run series")
T.done("proto calibrate")
