-- calibrate.lua: one point writes <N+>/N over its measured part into
-- summary.json (fraction_mean, against a recomputation from series.csv);
-- the curve is a sweep over fraction: <N+>/N increases with N0+/N
local T = require "check"
local PC = require "protocheck"
local tentacle = require "tentacle"

-- one point, in this process: the summary's mean is the mean of the
-- series' fraction over the measured half (sweeps 300 < s <= 600: 30
-- samples), recomputed here from the text of series.csv
local _, _, P = PC.run("calibrate", {"n=600", "sweeps=600", "fraction=0.5", "sample_every=10"})
local s = assert(tentacle.read_json(P.out .. "/summary.json"))
local csv = T.read(P.out .. "/series.csv")
local header = csv:match("^([^\n]*)")
local col = {}
local i = 0
for name in header:gmatch("[^,]+") do i = i + 1 col[name] = i end
local sum, count = 0, 0
for line in csv:gmatch("\n([^\n]+)") do
  local f = {}
  for v in line:gmatch("[^,]+") do f[#f + 1] = v end
  if tonumber(f[col.sweep]) > 300 then sum, count = sum + tonumber(f[col.fraction]), count + 1 end
end
T.eq(count, 30, "samples in the measured half")
T.eq(s.fraction_samples, 30, "summary: samples")
-- the same 30 doubles summed in the same order: equal to rounding
T.near(s.fraction_mean, sum / count, 1e-15, "summary: fraction_mean is the measured mean")
T.ok(s.fraction_sd >= 0 and s.fraction_sd < 0.1, "summary: fraction_sd " .. s.fraction_sd)

-- the curve: a sweep over three fractions, one seed each (serial engine)
local dir = T.tmp .. "/proto-calibrate-sweep"
os.execute("rm -rf '" .. dir .. "'")
local rc, out = T.sh("'" .. T.host .. "' sweep '" .. T.src .. "/protocols/calibrate.lua' " ..
                     "fraction=0.2,0.5,0.9 n=600 sweeps=600 sample_every=10 seeds=1 " ..
                     "engine=serial quiet=1 out=" .. dir)
T.eq(rc, 0, "calibration sweep\n" .. out)
T.eq(out, "", "quiet=1: no progress, no merge summary")
local means = {}
for f = 0, 2 do
  local name = string.format("%d_fraction-%s_seed-1", f, ({"0.2", "0.5", "0.9"})[f + 1])
  local sm = assert(tentacle.read_json(dir .. "/" .. name .. "/summary.json"), name)
  T.eq(sm.fraction_samples, 30, name .. ": samples in the measured half")
  means[f + 1] = sm.fraction_mean
end
for k = 2, 3 do
  T.ok(means[k] > means[k - 1], string.format("<N+>/N increasing: %.3f then %.3f", means[k - 1],
                                               means[k]))
end
-- below the threshold the neighbour factor keeps <N+> under N0+, above
-- it the zone saturates (the paper's sigmoid)
T.ok(means[1] < 0.2, string.format("N0+/N = 0.2: <N+>/N = %.3f below the target", means[1]))
T.ok(means[3] > 0.9, string.format("N0+/N = 0.9: <N+>/N = %.3f above the target", means[3]))
local agg = T.read(dir .. "/aggregate.csv")
T.ok(agg and agg:find("fraction_mean_mean", 1, true), "aggregate.csv has fraction_mean_mean")
T.done("proto calibrate")
