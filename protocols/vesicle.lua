--[[
vesicle.lua: the smallest complete protocol: a plain Helfrich vesicle, a
fluid icosphere with isotropic bending only (no directors, no activity),
sampled every sample_every sweeps into series.csv. Not a scenario of the
paper; a check that the membrane alone is a stable, fluctuating sphere.

  tentacle run protocols/vesicle.lua [nu=8] [kappa=10] [sweeps=2000]
]]
local tentacle = require "tentacle"

local P = tentacle.params{
  protocol = "vesicle",
  about = "a plain Helfrich sphere (isotropic bending only)",
  {"nu", "integer", 8, "1", "icosphere frequency (N = 10 nu^2 + 2)", min = 1, max = 100},
  {"kappa", "number", 10, "kT", "bending rigidity", min = 0},
  {"sweeps", "integer", 2000, "sweeps", "sweeps to run", min = 0},
  {"sample_every", "integer", 50, "sweeps", "sampling interval", min = 1},
  {"temperature", "number", 1, "kT", "temperature", above = 0},
}

local sim = tentacle.icosphere{nu = P.nu, seed = P.seed}
sim:set{temperature = P.temperature}
sim:set_vertex(sim:all(), {kappa = P.kappa})

local f = assert(io.open(P.out .. "/series.csv", "w"))
f:write("sweep,energy,area,volume,acc_shift,acc_flip\n")
local done, interrupted = sim:run{sweeps = P.sweeps, every = P.sample_every,
  sample = function(s)
    local a = s:acceptance()
    f:write(string.format("%d,%.10g,%.10g,%.10g,%.4f,%.4f\n", s:sweeps(), s:energy().total,
                          s:area(), s:volume(), a.shift, a.flip))
    f:flush()
  end}
f:close()
print(string.format("vesicle: N = %d, %d sweeps%s, E = %.2f kT (8 pi kappa = %.2f), A = %.1f, V = %.1f",
  sim:size(), done, interrupted and " (interrupted)" or "", sim:energy().total,
  8 * math.pi * P.kappa, sim:area(), sim:volume()))

return sim, P
