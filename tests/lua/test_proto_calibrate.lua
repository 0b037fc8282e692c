-- calibrate.lua: one point writes <N+>/N over its measured part into
-- summary.json (fraction_mean, against a recomputation from series.csv);
-- the curve is a sweep over fraction: <N+>/N increases with N0+/N
local tspec = require "tentacle.spec"
local E = require "testenv"
local PC = require "protocheck"
local tentacle = require "tentacle"

describe("proto_calibrate", function()
  it("writes the measured <N+>/N; the sweep over N0+/N increases", function()
    -- one point, in this process: the summary's mean is the mean of the
    -- series' fraction over the measured half (sweeps 300 < s <= 600: 30
    -- samples), recomputed here from the text of series.csv
    local _, _, P = PC.run("calibrate", {"n=600", "sweeps=600", "fraction=0.5", "sample_every=10"})
    local s = assert(tentacle.read_json(P.out .. "/summary.json"))
    local csv = tspec.read(P.out .. "/series.csv")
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
    assert.are.equal(30, count, "samples in the measured half")
    assert.are.equal(30, s.fraction_samples, "summary: samples")
    -- the same 30 doubles summed in the same order: equal to rounding
    assert.near(sum / count, s.fraction_mean, 1e-15, "summary: fraction_mean is the measured mean")
    assert.is_truthy(s.fraction_sd >= 0 and s.fraction_sd < 0.1,
      "summary: fraction_sd " .. s.fraction_sd)

    -- the curve: a sweep over three fractions, one seed each (serial engine)
    local dir = E.tmp .. "/proto-calibrate-sweep"
    os.execute("rm -rf '" .. dir .. "'")
    local rc, out = tspec.sh("'" .. tspec.host .. "' sweep '" .. E.src .. "/protocols/calibrate.lua' " ..
                         "fraction=0.2,0.5,0.9 n=600 sweeps=600 sample_every=10 seeds=1 " ..
                         "engine=serial quiet=1 out=" .. dir)
    assert.are.equal(0, rc, "calibration sweep\n" .. out)
    assert.are.equal("", out, "quiet=1: no progress, no merge summary")
    local means = {}
    for f = 0, 2 do
      local name = string.format("%d_fraction-%s_seed-1", f, ({"0.2", "0.5", "0.9"})[f + 1])
      local sm = assert(tentacle.read_json(dir .. "/" .. name .. "/summary.json"), name)
      assert.are.equal(30, sm.fraction_samples, name .. ": samples in the measured half")
      means[f + 1] = sm.fraction_mean
    end
    for k = 2, 3 do
      assert.is_truthy(means[k] > means[k - 1],
        string.format("<N+>/N increasing: %.3f then %.3f", means[k - 1],
                                                   means[k]))
    end
    -- below the threshold the neighbour factor keeps <N+> under N0+, above
    -- it the zone saturates (the paper's sigmoid)
    assert.is_truthy(means[1] < 0.2,
      string.format("N0+/N = 0.2: <N+>/N = %.3f below the target", means[1]))
    assert.is_truthy(means[3] > 0.9,
      string.format("N0+/N = 0.9: <N+>/N = %.3f above the target", means[3]))
    local agg = tspec.read(dir .. "/aggregate.csv")
    assert.is_truthy(agg and agg:find("fraction_mean_mean", 1, true),
      "aggregate.csv has fraction_mean_mean")
  end)
end)
