--[[
nematic_shell.lua: a nematic on a rigid sphere. Directors on a fixed
icosphere (no shifts, no flips), Lebwohl-Lasher alignment only, annealed
from random directors: beta rises geometrically from beta_start to
beta_end in `steps` equal stages over `sweeps` sweeps. The ground state of
a nematic on a sphere has four +1/2 defects at the corners of a regular
tetrahedron, 109.47 degrees apart seen from the centre (Lubensky & Prost
1992; Nelson 2002). Not a scenario of the paper; a check of the director
sampler and of the defect charges against known physics.

  tentacle run protocols/nematic_shell.lua [nu=8] [sweeps=5000] [seed=1] [out=DIR]

Writes into out: params.json, final.vtu (the frame: directors, the face
charges as the cell array charge), shell.png (coloured by charge, a third
of each face's charge on each of its vertices: the four +1/2 defects are
the bright spots), summary.json:
  N, radius      vertices, radius of the sphere (a0)
  total_charge   sum of the face charges (2 exactly)
  defects        every charged cluster {charge, faces, position}
  angles         the pairwise angles between the defects seen from the
                 centre (degrees), when there are four
  mean_angle     their mean (109.47 for a regular tetrahedron), or null
  ll_per_bond    the Lebwohl-Lasher energy per bond (kT; -eps_ll when
                 every bond is aligned)
  pass           four clusters, each +1/2, and |mean_angle - 109.47| <= 10
The script returns sim, P, summary.
]]
local tentacle = require "tentacle"

local P = tentacle.params{
  protocol = "nematic_shell",
  about = "a nematic on a rigid sphere annealed to its four +1/2 defects",
  {"nu", "integer", 8, "1", "icosphere frequency (N = 10 nu^2 + 2)", min = 2, max = 100,
   inherit = true},
  {"sweeps", "integer", 5000, "sweeps", "annealing sweeps (rotations only)", min = 1},
  {"steps", "integer", 20, "1", "stages of the beta ramp", min = 1},
  {"beta_start", "number", 0.5, "1/kT", "inverse temperature of the first stage", above = 0},
  {"beta_end", "number", 20, "1/kT", "inverse temperature of the last stage", above = 0},
  {"eps_ll", "number", 1, "kT", "Lebwohl-Lasher coupling", above = 0},
  {"sigma_phi", "number", 1, "rad", "half width of the rotation proposals", above = 0,
   max = math.pi},
  {"picture_size", "integer", 800, "px", "width and height of shell.png", min = 16, max = 8192},
}

local sim = tentacle.icosphere{nu = P.nu, seed = P.seed}
sim:set_terms{ll = true}
sim:set{eps_ll = P.eps_ll, sigma_phi = P.sigma_phi, moves = {shift = 0, flip = 0, rotate = 1}}
local radius = 0
for _, x in ipairs(sim:positions()) do radius = radius + x * x end
radius = math.sqrt(radius / sim:size())
if not P.quiet then
  print(string.format("nematic_shell: N = %d, R = %.2f, %d sweeps, beta %g -> %g -> %s",
    sim:size(), radius, P.sweeps, P.beta_start, P.beta_end, P.out))
end
local done = 0
for k = 0, P.steps - 1 do
  local f = P.steps > 1 and k / (P.steps - 1) or 1
  sim:set{beta = P.beta_start * (P.beta_end / P.beta_start) ^ f}
  local n = math.floor(P.sweeps * (k + 1) / P.steps) - done
  sim:run{sweeps = n}
  done = done + n
end

local defects, total = sim:defects()
local charged = {}
for _, d in ipairs(defects) do
  if d.charge ~= 0 then charged[#charged + 1] = {charge = d.charge, faces = d.nfaces,
                                                 position = d.x} end
end
local angles, mean = {}, nil
if #charged == 4 then
  mean = 0
  for i = 1, 4 do
    for j = i + 1, 4 do
      local a, b = charged[i].position, charged[j].position
      local c = (a[1] * b[1] + a[2] * b[2] + a[3] * b[3]) /
                math.sqrt((a[1] ^ 2 + a[2] ^ 2 + a[3] ^ 2) * (b[1] ^ 2 + b[2] ^ 2 + b[3] ^ 2))
      local ang = math.deg(math.acos(math.max(-1, math.min(1, c))))
      angles[#angles + 1] = ang
      mean = mean + ang / 6
    end
  end
end
local halves = #charged == 4
for _, d in ipairs(charged) do halves = halves and d.charge == 0.5 end
local _, ne = sim:size()
local summary = {
  N = sim:size(), radius = radius, sweeps = done, total_charge = total, defects = charged,
  angles = angles, mean_angle = mean, ll_per_bond = sim:energy().ll / ne,
  pass = halves and math.abs(mean - 109.47) <= 10,
}
assert(sim:write_vtu(P.out .. "/final.vtu"))
assert(sim:render(P.out .. "/shell.png", {color = "charge", view = "iso",
                                          width = P.picture_size, height = P.picture_size}))
assert(tentacle.write_json(P.out .. "/summary.json", summary))
if not P.quiet then
  print(string.format("nematic_shell: %d charged defects, total %g, mean angle %s (109.47), %s",
    #charged, total, mean and string.format("%.1f", mean) or "-",
    summary.pass and "pass" or "FAIL"))
end
return sim, P, summary
