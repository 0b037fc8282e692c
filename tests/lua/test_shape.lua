-- test_shape.lua: sim:shape_modes and sim:director_curvatures (bindings/lshape.c)
local T = require "check"
local tentacle = require "tentacle"

-- a regular icosphere is a sphere to the quadrature's accuracy: the solid
-- angles close to 4 pi, R = (3V/4pi)^(1/3) is the builder's radius less the
-- flat faces' deficit (0.2% at nu = 8), and every mode l >= 1 has power
-- below 1e-9 (u itself is 1e-3 at most; the power of a mode of a surface
-- with one l = 2 amplitude of 1e-3 would be 2e-7)
local sim = tentacle.icosphere{nu = 8, seed = 3}
local r = sim:shape_modes()
T.eq(r.lmax, 12, "default lmax")
T.eq(#r.a, 169, "coefficients") T.eq(#r.power, 13, "powers")
T.near(r.solid, 4 * math.pi, 1e-12, "solid angle")
T.eq(r.nback, 0, "no folds")
T.near(r.radius, sim:info().radius, 3e-3 * sim:info().radius, "radius")
T.near(r.volume, sim:volume(), 1e-9 * sim:volume(), "volume")
for l = 1, 12 do T.ok(r.power[l + 1] < 1e-9, "sphere power l = " .. l) end
for k = 1, 3 do T.near(r.centre[k], 0, 1e-9, "centre") end
-- power is the mean square of the coefficients of each l
local hy = tentacle.hydra{n = 600, seed = 5}
local h = hy:shape_modes{lmax = 4}
T.eq(#h.a, 25, "lmax = 4 coefficients")
for l = 0, 4 do
  local s = 0
  for m = -l, l do s = s + h.a[l * l + l + m + 1] ^ 2 end
  T.near(h.power[l + 1], s / (2 * l + 1), 1e-15, "power l = " .. l)
end
-- the body plan (a cylinder of L / R = 1.5 under a dome) is far from round:
-- its l = 2 power is many orders above the sphere's
T.ok(h.power[3] > 1e-4, "body plan l = 2 power " .. h.power[3])
T.raises(function() sim:shape_modes{lmax = 65} end, "option 'lmax' must be in [0, 64], got 65")
T.raises(function() sim:shape_modes{l = 3} end, "unknown option 'l'")

-- vertex curvatures: H, c1, c2 as sim:curvatures() gives them, no H_par
-- without directors; with them H_par + H_perp is 2H vertex by vertex (the
-- same shape operator: to rounding), the areas sum to the area, and on a
-- sphere the area-weighted mean of each is 1/R within 2% (the icosphere's
-- curvature error at nu = 8)
local N = sim:size()
local v0 = sim:vertex_curvatures()
local c = sim:curvatures()
T.eq(v0.H_par, nil, "no directors")
for i = 1, N do
  T.eq(v0.H[i], c.H[i], "H") T.eq(v0.c1[i], c.c1[i], "c1") T.eq(v0.c2[i], c.c2[i], "c2")
  T.near(v0.area[i], sim:vertex(i).area, 1e-14, "area")
end
sim:set_terms{aniso = true, ll = true}
local d = sim:vertex_curvatures()
T.eq(#d.H_par, N, "H_par") T.eq(#d.H_perp, N, "H_perp") T.eq(#d.area, N, "area")
local a, hp, hq = 0, 0, 0
for i = 1, N do
  T.near(d.H_par[i] + d.H_perp[i], 2 * c.H[i], 1e-12, "2H at " .. i)
  a = a + d.area[i]
  hp = hp + d.area[i] * d.H_par[i]
  hq = hq + d.area[i] * d.H_perp[i]
end
T.near(a, sim:area(), 1e-9 * a, "area")
local R = sim:info().radius
T.near(hp / a, 1 / R, 0.02 / R, "mean H_par")
T.near(hq / a, 1 / R, 0.02 / R, "mean H_perp")
T.done("shape")
