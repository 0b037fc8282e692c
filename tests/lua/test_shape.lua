-- test_shape.lua: sim:shape_modes and sim:director_curvatures (bindings/module/lshape.c)
require "tentacle.spec"  -- assert.error_contains
local tentacle = require "tentacle"

describe("shape", function()
  it("gives shape modes and director curvatures (bindings/module/lshape.c)", function()
    -- a regular icosphere is a sphere to the quadrature's accuracy: the solid
    -- angles close to 4 pi, R = (3V/4pi)^(1/3) is the builder's radius less the
    -- flat faces' deficit (0.2% at nu = 8), and every mode l >= 1 has power
    -- below 1e-9 (u itself is 1e-3 at most; the power of a mode of a surface
    -- with one l = 2 amplitude of 1e-3 would be 2e-7)
    local sim = tentacle.icosphere{nu = 8, seed = 3}
    local r = sim:shape_modes()
    assert.are.equal(12, r.lmax, "default lmax")
    assert.are.equal(169, #r.a, "coefficients") assert.are.equal(13, #r.power, "powers")
    assert.near(4 * math.pi, r.solid, 1e-12, "solid angle")
    assert.are.equal(0, r.nback, "no folds")
    assert.near(sim:info().radius, r.radius, 3e-3 * sim:info().radius, "radius")
    assert.near(sim:volume(), r.volume, 1e-9 * sim:volume(), "volume")
    for l = 1, 12 do assert.is_truthy(r.power[l + 1] < 1e-9, "sphere power l = " .. l) end
    for k = 1, 3 do assert.near(0, r.centre[k], 1e-9, "centre") end
    -- power is the mean square of the coefficients of each l
    local hy = tentacle.hydra{n = 600, seed = 5}
    local h = hy:shape_modes{lmax = 4}
    assert.are.equal(25, #h.a, "lmax = 4 coefficients")
    for l = 0, 4 do
      local s = 0
      for m = -l, l do s = s + h.a[l * l + l + m + 1] ^ 2 end
      assert.near(s / (2 * l + 1), h.power[l + 1], 1e-15, "power l = " .. l)
    end
    -- the body plan (a cylinder of L / R = 1.5 under a dome) is far from round:
    -- its l = 2 power is many orders above the sphere's
    assert.is_truthy(h.power[3] > 1e-4, "body plan l = 2 power " .. h.power[3])
    assert.error_contains(function() sim:shape_modes{lmax = 65} end,
      "option 'lmax' must be in [0, 64], got 65")
    assert.error_contains(function() sim:shape_modes{l = 3} end, "unknown option 'l'")

    -- vertex curvatures: H, c1, c2 as sim:curvatures() gives them, no H_par
    -- without directors; with them H_par + H_perp is 2H vertex by vertex (the
    -- same shape operator: to rounding), the areas sum to the area, and on a
    -- sphere the area-weighted mean of each is 1/R within 2% (the icosphere's
    -- curvature error at nu = 8)
    local N = sim:size()
    local v0 = sim:vertex_curvatures()
    local c = sim:curvatures()
    assert.are.equal(nil, v0.H_par, "no directors")
    for i = 1, N do
      assert.are.equal(c.H[i], v0.H[i], "H")
      assert.are.equal(c.c1[i], v0.c1[i], "c1")
      assert.are.equal(c.c2[i], v0.c2[i], "c2")
      assert.near(sim:vertex(i).area, v0.area[i], 1e-14, "area")
    end
    sim:set_terms{aniso = true, ll = true}
    local d = sim:vertex_curvatures()
    assert.are.equal(N, #d.H_par, "H_par")
    assert.are.equal(N, #d.H_perp, "H_perp")
    assert.are.equal(N, #d.area, "area")
    local a, hp, hq = 0, 0, 0
    for i = 1, N do
      assert.near(2 * c.H[i], d.H_par[i] + d.H_perp[i], 1e-12, "2H at " .. i)
      a = a + d.area[i]
      hp = hp + d.area[i] * d.H_par[i]
      hq = hq + d.area[i] * d.H_perp[i]
    end
    assert.near(sim:area(), a, 1e-9 * a, "area")
    local R = sim:info().radius
    assert.near(1 / R, hp / a, 0.02 / R, "mean H_par")
    assert.near(1 / R, hq / a, 0.02 / R, "mean H_perp")
  end)
end)
