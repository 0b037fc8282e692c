--[[
spectrum.lua: the thermal shape fluctuations of a quasi-spherical
vesicle (docs/validation.md, section 1): a fluid icosphere with isotropic
bending only and the volume term (V0 = the icosphere's volume), whose
radius about the centroid of the enclosed solid is expanded in real
spherical harmonics every sample_every sweeps of the measuring stage
(sim:shape_modes). Not a scenario of the paper; the test of the sampled
statistics against Milner & Safran's spectrum

    <|u_lm|^2> = kT / (kappa (l-1)(l+2) [l(l+1) + sigma R^2 / kappa]).

Writes modes.csv (sweep, R, v, nback, P2 .. P<lmax>: the power per mode of
each sample) besides the run driver's outputs, and puts into summary.json,
for each l, P<l>_mean, P<l>_err (the larger of the block error and the one
from the integrated autocorrelation time) and P<l>_tau (sweeps), and the
weighted least-squares fit over l = 2..lmax of 1/P_l, linear in kappa and
sigma R^2 (fit_kappa, fit_kappa_err, fit_sigma, fit_sigma_err, fit_chi2,
fit_dof), so that a sweep's merge collects them. scripts/spectrum-study
runs a sweep of these and fits the seeds' mean spectrum.

  tentacle run protocols/spectrum.lua [nu=16] [kappa=10] [sweeps=200000]
]]
local tentacle = require "tentacle"
local run = require "tentacle.run"
local series = require "tentacle.series"
local stats = require "tentacle.stats"

local decl = {
  protocol = "spectrum",
  about = "shape fluctuation spectrum of a quasi-spherical vesicle (Helfrich, volume term)",
  {"nu", "integer", 16, "1", "icosphere frequency (N = 10 nu^2 + 2)", min = 2, max = 100,
   inherit = true},
  {"kappa", "number", 10, "kT", "bending rigidity", above = 0},
  {"kv", "number", 1000, "kT", "volume term K_V (V0 = the icosphere's volume)", above = 0},
  {"equilibrate", "integer", 50000, "sweeps", "sweeps before the measurement", min = 0},
  {"sweeps", "integer", 200000, "sweeps", "sweeps measured", min = 1},
  {"sample_every", "integer", 20, "sweeps", "sampling interval", min = 1},
  {"lmax", "integer", 12, "1", "largest l measured (the fit uses l = 2..lmax)", min = 3, max = 64},
  {"blocks", "integer", 20, "1", "blocks of the error estimate", min = 2},
  {"sigma", "number", 0.1, "a0", "shift half width (the equilibrium does not depend on it)",
   above = 0, max = 1},
  {"flip", "number", 1, "1", "link-flip attempts per edge and sweep (0: none, a tethered surface)",
   min = 0, max = 100},
}
for _, d in ipairs(run.params()) do
  if d[1] == "frame_every" then d[3] = 0 end  -- frames off unless asked for
  decl[#decl + 1] = d
end
local P = tentacle.params(decl)
if P.sweeps // P.sample_every < 4 * P.blocks then
  tentacle.fatal(string.format("parameter 'sweeps': %d sweeps give %d samples every %d sweeps; " ..
                               "the error estimate needs at least 4 x blocks = %d",
                               P.sweeps, P.sweeps // P.sample_every, P.sample_every, 4 * P.blocks))
end

local sim = tentacle.icosphere{nu = P.nu, seed = P.seed}
sim:set_vertex(sim:all(), {kappa = P.kappa})
sim:set_terms{volume = true}  -- v0 = the icosphere's volume
sim:set{kv = P.kv, sigma = P.sigma, moves = {flip = P.flip}}

local columns = {"sweep", "R", "v", "nback"}
for l = 2, P.lmax do columns[#columns + 1] = "P" .. l end
local path = P.out .. "/modes.csv"

-- modes.csv continues a resumed run: the rows before the first new sample
local writer
local function open(first_sweep)
  local keep
  if tentacle.run_info().resume then
    local f = io.open(path)
    if f then
      f:close()
      keep = 0
      for _, row in ipairs(series.read(path)) do
        if row.sweep < first_sweep then keep = keep + 1 end
      end
    end
  end
  writer = series.writer(path, columns, keep)
end

local function on_sample(row)
  if row.stage ~= "measure" then return end
  if not writer then open(row.sweep) end
  local r = assert(sim:shape_modes{lmax = P.lmax})
  local A = sim:area()
  local out = {sweep = row.sweep, R = r.radius, v = 6 * math.sqrt(math.pi) * r.volume / A ^ 1.5,
               nback = r.nback}
  for l = 2, P.lmax do out["P" .. l] = r.power[l + 1] end
  writer:row(out)
end

-- per-l statistics and the Milner-Safran fit, from the whole modes.csv
local function measure(summary)
  if writer then writer:close(); writer = nil end
  local f = io.open(path)
  if not f then return end  -- stopped before the measuring stage
  f:close()
  local rows = series.read(path)
  if #rows < 4 * P.blocks then return end
  local a, b, y, sy = {}, {}, {}, {}
  for l = 2, P.lmax do
    local x = {}
    for i, row in ipairs(rows) do x[i] = row["P" .. l] end
    local s = stats.summary(x, P.sample_every, P.blocks)
    local err = math.max(s.err, s.err_tau)
    summary["P" .. l .. "_mean"], summary["P" .. l .. "_err"] = s.mean, err
    summary["P" .. l .. "_tau"] = s.tau
    a[#a + 1] = (l - 1) * (l + 2) * l * (l + 1)
    b[#b + 1] = (l - 1) * (l + 2)
    y[#y + 1] = 1 / s.mean
    sy[#sy + 1] = err / s.mean ^ 2
  end
  local k, sg, cov, chi2, dof = stats.wls2(a, b, y, sy)
  summary.fit_kappa, summary.fit_kappa_err = k, math.sqrt(cov[1][1])
  summary.fit_sigma, summary.fit_sigma_err = sg, math.sqrt(cov[2][2])
  summary.fit_chi2, summary.fit_dof = chi2, dof
  local R, v = {}, {}
  for i, row in ipairs(rows) do R[i], v[i] = row.R, row.v end
  summary.R_mean, summary.v_mean, summary.samples = stats.mean(R), stats.mean(v), #rows
end

local r = run.run(sim, {
  params = P,
  stages = {{name = "equilibrate", sweeps = P.equilibrate, activity = false},
            {name = "measure", sweeps = P.sweeps, activity = false}},
  on_sample = on_sample, summary = measure})
local s = r.summary
if s and s.fit_kappa and not P.quiet then
  print(string.format("spectrum: N = %d, kappa = %g: fitted kappa = %.3f +- %.3f, " ..
                      "sigma R^2 = %.1f +- %.1f, chi^2 %.1f / %d", sim:size(), P.kappa,
                      s.fit_kappa, s.fit_kappa_err, s.fit_sigma, s.fit_sigma_err, s.fit_chi2,
                      s.fit_dof))
end
return sim, P
