--[[
calibrate.lua: one point of scenario 5 of Mukherjee & Sain (figure
"Average fraction of active vertices in the non-equilibrium steady
state"): the steady-state <N+>/N at one target N0+/N (fraction) and one
seed. The paper sees a sigmoid in N0+/N: the local factor n+/n drives
<N+> away from N0+ (below it at small N0+/N, where no tubes form, above
it at large N0+/N), with a threshold near N0+/N = 0.5. The run is the
aster scenario at the given N0+/N (small: n = 600, 3000 sweeps, frames
off); <N+>/N is averaged over the last `measure` part of its sweeps, from
its series.csv, and written into summary.json as fraction_mean (with
fraction_sd, the standard deviation of the samples, and
fraction_samples), so a sweep's merge collects it.

The curve is a sweep of these runs (docs/sweep.md), then the plot:

  tentacle sweep protocols/calibrate.lua fraction=0.1:0.9:0.1 seeds=1-5 out=out/calibrate
  scripts/plot-calibration out/calibrate        (reads out/calibrate/aggregate.csv)

  tentacle run protocols/calibrate.lua fraction=0.7 seed=3    (one point)
]]
local tentacle = require "tentacle"
local hydra = require "tentacle.hydra"
local run = require "tentacle.run"

local P = hydra.declare{
  protocol = "calibrate",
  about = "steady-state <N+>/N at one N0+/N (a sweep over fraction draws the paper's sigmoid)",
  defaults = {n = 600, sweeps = 3000, equilibrate = 0, sample_every = 20, frame_every = 0,
              picture_size = 400, fraction = 0.5},
  extra = {
    {"measure", "number", 0.5, "1", "final part of the sweeps averaged", above = 0, max = 1},
  },
}

-- the measured part must hold a sample (else its mean is 0/0)
local m = math.floor(P.measure * P.sweeps)  -- the measured sweeps, the last of the stage
local measured = P.sweeps // P.sample_every - (P.sweeps - m) // P.sample_every
if measured < 1 then
  tentacle.fatal(string.format("parameter 'measure': %g of %d sweeps holds no sample (sample_every = %d); " ..
                      "give measure >= %g or more sweeps", P.measure, P.sweeps, P.sample_every,
                      P.sample_every / math.max(P.sweeps, 1)))
end

-- the measured part: samples after this sweep of the run
local start = P.equilibrate + P.sweeps - math.floor(P.measure * P.sweeps)

-- <N+>/N over the measured part, from the whole series (every invocation)
local function measure(summary)
  local sum, sum2, count = 0.0, 0.0, 0
  for _, row in ipairs(run.read_series(P.out .. "/series.csv")) do
    if row.sweep > start then
      sum, sum2, count = sum + row.fraction, sum2 + row.fraction ^ 2, count + 1
    end
  end
  local mean = count > 0 and sum / count or 0 / 0
  local sd = count > 1 and math.sqrt(math.max(0, (sum2 - count * mean ^ 2) / (count - 1))) or 0 / 0
  summary.fraction_mean, summary.fraction_sd, summary.fraction_samples = mean, sd, count
  summary.measured_after = start
end

local sim, Z = hydra.build(P)
local r = hydra.run(sim, P, Z, {summary = measure})
if r.summary then
  print(string.format("calibrate: N0+/N = %.3f seed %d: <N+>/N = %.4f (sd %.4f, %d samples)%s",
                      P.fraction, P.seed, r.summary.fraction_mean, r.summary.fraction_sd,
                      r.summary.fraction_samples, r.complete and "" or " (not complete)"))
end

return sim, Z, P, r
