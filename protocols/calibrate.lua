--[[
calibrate.lua: scenario 5 of Mukherjee & Sain (figure "Average fraction
of active vertices in the non-equilibrium steady state"): the steady-state
<N+>/N against N0+/N, several runs per point. The paper sees a sigmoid:
the local factor n+/n drives <N+> away from N0+ (below it at small
N0+/N, where no tubes form, above it at large N0+/N), with a threshold
near N0+/N = 0.5. Each run is the aster scenario at the given N0+/N;
<N+>/N is averaged over the last `measure` part of its sweeps.

mode=list runs every value of `fractions` times `replicas`; mode=point
runs one (fraction, replica) per invocation so a batch system can spread
them (seed = seed + 1000 (replica - 1) + index, the same in both modes).
Each run is a full run directory run-<fraction>-<replica>/ (hydra.run:
series.csv, summary.json, final.png, checkpoint.tt; frames off by
default); the means are taken from its series.csv, so resume=DIR
continues an interrupted calibration (finished runs are kept, the
interrupted one continues, the rest run). Writes calibrate.csv
(fraction, replica, seed, mean, sd, samples, sweeps) and, with gnuplot,
calibrate.png (scripts/plot-calibration DIR draws it again).

  tentacle run protocols/calibrate.lua fractions=0.1,0.5,0.9 replicas=2
  tentacle run protocols/calibrate.lua mode=point fraction=0.7 replica=3
]]
local tentacle = require "tentacle"
local hydra = require "hydra"

local P = hydra.declare{
  protocol = "calibrate",
  about = "steady-state <N+>/N against N0+/N (the paper's sigmoid)",
  defaults = {n = 600, sweeps = 3000, equilibrate = 0, sample_every = 20, frame_every = 0,
              picture_size = 400},
  extra = {
    {"mode", "string", "list", "", "list: all fractions x replicas; point: one run",
     choices = {"list", "point"}},
    {"fractions", "string", "0.1,0.3,0.5,0.7,0.9", "1", "N0+/N values (mode=list), comma-separated"},
    {"replicas", "integer", 5, "runs", "runs per value (mode=list)", min = 1},
    {"replica", "integer", 1, "", "replica index of the run (mode=point)", min = 1},
    {"measure", "number", 0.5, "1", "final part of the sweeps averaged", above = 0, max = 1},
    {"plot", "boolean", true, "", "draw calibrate.png with scripts/plot-calibration (gnuplot)",
     runtime = true},
  },
}

-- the runs: {fraction, replica, index}
local runs = {}
local values = {}
if P.mode == "list" then
  for f in P.fractions:gmatch("[^,]+") do
    local x = tonumber(f)
    if not x or x < 0 or x > 1 then
      error("parameter 'fractions': each value must be a number in [0, 1], got '" .. f .. "'")
    end
    values[#values + 1] = x
  end
  if #values == 0 then error("parameter 'fractions': no value given") end
  for i, f in ipairs(values) do
    for r = 1, P.replicas do runs[#runs + 1] = {f, r, i} end
  end
else
  runs[1] = {P.fraction, P.replica, 0}
end

-- the measured part must hold a sample of every run (else its mean is 0/0)
local m = math.floor(P.measure * P.sweeps)  -- the measured sweeps, the last of the stage
local measured = P.sweeps // P.sample_every - (P.sweeps - m) // P.sample_every
if measured < 1 then
  tentacle.fatal(string.format("parameter 'measure': %g of %d sweeps holds no sample (sample_every = %d); " ..
                      "give measure >= %g or more sweeps", P.measure, P.sweeps, P.sample_every,
                      P.sample_every / math.max(P.sweeps, 1)))
end

local results = {}
local out = hydra.series(P.out .. "/calibrate.csv",
                         {"fraction", "replica", "seed", "mean", "sd", "samples", "sweeps"})
local start = P.equilibrate + P.sweeps - math.floor(P.measure * P.sweeps)
local interrupted = false
for _, run in ipairs(runs) do
  local f, r, i = run[1], run[2], run[3]
  local Q = {}
  for k, v in pairs(P) do Q[k] = v end
  Q.fraction = f
  Q.seed = P.seed + 1000 * (r - 1) + i
  Q.out = string.format("%s/run-%.3f-%d", P.out, f, r)
  assert(tentacle.mkdir(Q.out))
  local sim, Z = hydra.build(Q)
  local res = hydra.run(sim, Q, Z, {quiet = true})
  sim:close()
  if not res.complete then interrupted = true break end
  -- <N+>/N over the measured part, from the run's series
  local sum, sum2, count = 0, 0, 0
  for _, row in ipairs(hydra.read_series(Q.out .. "/series.csv")) do
    if row.sweep > start then
      sum, sum2, count = sum + row.fraction, sum2 + row.fraction ^ 2, count + 1
    end
  end
  local mean = count > 0 and sum / count or 0 / 0
  local sd = count > 1 and math.sqrt(math.max(0, (sum2 - count * mean ^ 2) / (count - 1))) or 0
  local row = {fraction = f, replica = r, seed = Q.seed, mean = mean, sd = sd, samples = count,
               sweeps = res.total}
  out:row(row)
  results[#results + 1] = row
  print(string.format("calibrate: N0+/N = %.3f replica %d: <N+>/N = %.4f (sd %.4f, %d samples)",
                      f, r, mean, sd, count))
end
out:close()

-- the plot (gnuplot through scripts/plot-calibration, when both are there)
if P.plot and not interrupted and #results > 0 then
  local script = (tentacle.run_info().file:match("^(.*)/protocols/[^/]*$") or ".") ..
                 "/scripts/plot-calibration"
  local f = io.open(script, "r")
  if f then
    f:close()
    local ok = os.execute(string.format("'%s' '%s' >/dev/null 2>&1", script, P.out))
    print(ok and ("calibrate: " .. P.out .. "/calibrate.png")
             or "calibrate: no plot (scripts/plot-calibration failed: is gnuplot installed?)")
  else
    print("calibrate: no plot (" .. script .. " not found: the protocol runs outside the " ..
          "tentacle checkout; draw it with scripts/plot-calibration " .. P.out .. ")")
  end
end

return results, P
