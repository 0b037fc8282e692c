--[[
vesicle.lua: the smallest complete protocol: a plain Helfrich vesicle, a
fluid icosphere with isotropic bending only (no directors, no activity),
run through the shared run driver (tentacle.run: series.csv every
sample_every sweeps, frames, checkpoints, summary.json, final.png). Not
a scenario of the paper; a check that the membrane alone is a stable,
fluctuating sphere.

  tentacle run protocols/vesicle.lua [nu=8] [kappa=10] [sweeps=2000]
]]
local tentacle = require "tentacle"
local run = require "tentacle.run"

local decl = {
  protocol = "vesicle",
  about = "a plain Helfrich sphere (isotropic bending only)",
  {"nu", "integer", 8, "1", "icosphere frequency (N = 10 nu^2 + 2)", min = 1, max = 100,
   inherit = true},
  {"kappa", "number", 10, "kT", "bending rigidity", min = 0},
  {"sweeps", "integer", 2000, "sweeps", "sweeps to run", min = 0},
  {"sample_every", "integer", 50, "sweeps", "sampling interval", min = 1},
  {"temperature", "number", 1, "kT", "temperature", above = 0},
}
for _, d in ipairs(run.params()) do decl[#decl + 1] = d end
local P = tentacle.params(decl)

local sim = tentacle.icosphere{nu = P.nu, seed = P.seed}
sim:set{temperature = P.temperature}
sim:set_vertex(sim:all(), {kappa = P.kappa})

local r = run.run(sim, {params = P, stages = {{name = "run", sweeps = P.sweeps, activity = false}}})
print(string.format("vesicle: N = %d, %d sweeps%s, E = %.2f kT (8 pi kappa = %.2f), A = %.1f, V = %.1f",
  sim:size(), r.sweeps, r.interrupted and " (interrupted)" or "", sim:energy().total,
  8 * math.pi * P.kappa, sim:area(), sim:volume()))

return sim, P
