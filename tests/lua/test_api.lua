-- test_api.lua: every function of the tentacle module and its errors
local tspec = require "tentacle.spec"
local E = require "testenv"
local tentacle = require "tentacle"

describe("api", function()
  it("has every function of the tentacle module, each with its errors", function()
    -- module ------------------------------------------------------------------
    assert.is_truthy(type(tentacle.version) == "string" and tentacle.version:match("^%d+%.%d+"),
      "version")
    local names = {}
    for _, t in ipairs(tentacle.terms()) do names[t.name] = t end
    assert.is_truthy(names.aniso and names.aniso.nematic and names.ll and names.volume and names.pressure, "terms")
    assert.are.equal(0.5, tentacle.logistic(0), "logistic(0)")
    assert.are.equal(0.0, tentacle.logistic(1e4), "logistic(1e4)")
    assert.are.equal(1.0, tentacle.logistic(-1e4), "logistic(-1e4)")
    assert.are.equal(0.0, tentacle.logistic(math.huge), "logistic(inf)")
    assert.are.equal(1.0, tentacle.logistic(-math.huge), "logistic(-inf)")
    assert.are.equal(false, tentacle.interrupted(), "interrupted")
    assert.error_contains(function() tentacle.logistic("x") end, "bad argument #1 to 'logistic'")

    -- builders ----------------------------------------------------------------
    local ico = tentacle.icosphere{nu = 3, seed = 2}
    assert.are.equal(92, select(1, ico:size()), "icosphere N")
    local nv, ne, nf = ico:size()
    assert.are.equal(3 * (nv - 2), ne, "edges") assert.are.equal(2 * (nv - 2), nf, "faces")
    assert.is_truthy(tostring(ico):find("tentacle.Sim (92 vertices", 1, true), "tostring")
    assert.are.equal("icosphere", ico:info().builder, "info builder")
    assert.is_truthy(ico:info().radius > 1, "info radius")
    assert.error_contains(function() tentacle.icosphere{nu = 0} end,
      "bad argument #1 to 'icosphere' (option 'nu' must be in [1, 4096], got 0)")
    assert.error_contains(function() tentacle.icosphere{nx = 3} end,
      "bad argument #1 to 'icosphere' (unknown option 'nx')")
    assert.error_contains(function() tentacle.icosphere{nu = 2.5} end,
      "option 'nu': integer expected")
    assert.error_contains(function() tentacle.icosphere{seed = "a"} end,
      "option 'seed': integer expected, got string")
    assert.error_contains(function() tentacle.icosphere(5) end,
      "bad argument #1 to 'icosphere' (table expected")
    assert.are.equal(162, select(1, tentacle.icosphere():size()), "icosphere default nu = 4")

    local sim = tentacle.hydra{n = 600, seed = 5}
    local info = sim:info()
    assert.are.equal("hydra", info.builder, "hydra info")
    for _, k in ipairs{"radius", "length", "z_cap", "z_foot", "corner", "apex", "n",
      "length_ratio"} do
      assert.is_truthy(type(info[k]) == "number", "hydra info " .. k)
    end
    local N = sim:size()
    assert.are.equal(N, info.apex, "apex is the last vertex")
    assert.error_contains(function() tentacle.hydra{n = 10} end,
      "bad argument #1 to 'hydra' (option 'n' must be in [200, 1000000], got 10)")
    assert.error_contains(function() tentacle.hydra{length_ratio = 100} end,
      "option 'length_ratio' must be in [0.25, 10")
    info.apex = -1
    assert.are.equal(N, sim:info().apex, "info is a copy")

    -- close, __gc, __close -------------------------------------------------------
    do
      local s = tentacle.icosphere{nu = 2}
      s:close()
      s:close()  -- safe twice
      assert.are.equal("tentacle.Sim (closed)", tostring(s), "closed tostring")
      assert.error_contains(function() s:size() end, "attempt to use a closed sim")
      do local c <close> = tentacle.icosphere{nu = 2}; assert.are.equal(42, select(1, c:size()),
        "close var") end
    end

    -- selections --------------------------------------------------------------
    local all, none = sim:all(), sim:none()
    assert.are.equal(N, #all, "all") assert.are.equal(0, none:count(), "none")
    local apex, cap, cyl, foot = sim:tag("apex"), sim:tag("cap"), sim:tag("cylinder"), sim:tag("foot")
    assert.are.equal(1, #apex, "one apex") assert.is_truthy(apex:has(N), "apex index")
    assert.are.equal(N, #apex + #cap + #cyl + #foot, "tags cover the mesh")
    assert.are.equal(#cap + 1, #sim:tag("cap", "apex"), "tag union")
    assert.error_contains(function() sim:tag("head") end,
      "bad argument #1 to 'tag' (invalid option 'head')")
    assert.error_contains(function() sim:tag() end, "bad argument #1 to 'tag'")
    assert.is_truthy((cap + apex) == sim:tag("cap", "apex"), "__add, __eq")
    assert.are.equal(#cap, #(all * cap), "__mul")
    assert.are.equal(N - #cap, #(all - cap), "__sub")
    assert.are.equal(N - #cap, #(-cap), "__unm")
    assert.are.equal(#cap + #cyl, #cap:union(cyl), "union")
    assert.are.equal(0, #cap:inter(cyl), "inter")
    assert.are.equal(N - #cap, #all:minus(cap), "minus")
    assert.are.equal(N - #cap, #cap:complement(), "complement")
    local idx = apex:indices()
    assert.are.equal(1, #idx, "indices") assert.are.equal(N, idx[1], "indices value")
    assert.is_truthy(tostring(cap):find("tentacle.Selection (", 1, true), "sel tostring")
    assert.error_contains(function() cap:has(0) end,
      "bad argument #1 to 'has' (vertex index must be in [1, " .. N .. "]")
    assert.error_contains(function() return cap + ico:all() end,
      "selection of a 92-vertex mesh used with a " .. N .. "-vertex mesh")
    assert.error_contains(function() ico:pin(cap) end,
      "bad argument #1 to 'pin' (selection of a " .. N)
    local top = sim:halfspace({0, 0, 1}, info.z_cap)
    assert.is_truthy(#top >= #cap - 5 and #top <= #cap + 1, "halfspace ~ cap")
    assert.are.equal(N, #sim:halfspace({0, 0, 2}, -1), "halfspace normalizes n")
    assert.error_contains(function() sim:halfspace({0, 0, 0}) end, "normal must be nonzero")
    assert.error_contains(function() sim:halfspace({0, 0}) end, "table of 3 numbers expected")
    assert.are.equal(1, #sim:ball(N, 0), "ball of radius 0 at a vertex")
    assert.are.equal(N, #sim:ball({0, 0, 0}, 1e9), "ball everything")
    assert.error_contains(function() sim:ball(N, -1) end, "radius must be in [0, inf)")
    local nb = sim:neighbours(N)
    assert.are.equal(1, #sim:rings(N, 0), "rings 0")
    assert.are.equal(1 + #nb, #sim:rings(N, 1), "rings 1")
    assert.is_truthy(#sim:rings(N, 2) > #sim:rings(N, 1), "rings 2")
    assert.error_contains(function() sim:rings(N + 1, 1) end,
      "bad argument #1 to 'rings' (vertex index must be in [1, " .. N)
    assert.error_contains(function() sim:rings(1, -1) end, "ring count must be in [0, inf)")
    assert.are.equal(3, #sim:select{1, 2, 2, 5}, "select")
    assert.is_truthy(sim:select{7}:has(7), "select index")
    assert.error_contains(function() sim:select{0} end,
      "entry 1 must be a vertex index in [1, " .. N)
    assert.error_contains(function() sim:select{1.5} end, "entry 1 must be a vertex index")
    local calls = 0
    local odd = sim:where(function(i) calls = calls + 1; return i % 2 == 1 end)
    assert.are.equal(N, calls, "where once per vertex")
    assert.are.equal((N + 1) // 2, #odd, "where")
    assert.are.equal(#foot, #sim:where(function(_, _, _, _, tag) return tag == "foot" end),
      "where tag")
    assert.error_contains(function() sim:where(function() error("boom") end) end, "boom")
    assert.error_contains(function() sim:where(5) end,
      "bad argument #1 to 'where' (function expected")

    -- labels -------------------------------------------------------------------
    assert.are.equal(#cap, #sim:label(2), "labels start as tags (cap = 2)")
    sim:set_vertex(cap, {label = 7})
    assert.are.equal(#cap, #sim:label(7), "label set")
    assert.are.equal(#cap + 1, #sim:label(7, 1), "label union")
    assert.are.equal(4, sim:values("label")[1], "foot label 4")
    assert.error_contains(function() sim:label("x") end,
      "bad argument #1 to 'label' (number expected")

    -- terms and global parameters ------------------------------------------------
    assert.are.equal(false, sim:terms().aniso, "no aniso yet")
    assert.error_contains(function() sim:set_vertex(all, {kpar = 1}) end,
      "set_vertex: kpar needs the anisotropic term")
    assert.error_contains(function() sim:values("kpar") end, "'kpar' needs the 'aniso' term")
    assert.are.equal(nil, sim:directors(), "no directors")
    assert.are.equal(nil, sim:director(1), "no director")
    assert.error_contains(function() sim:set_terms{anis = true} end,
      "bad argument #1 to 'set_terms' (unknown option 'anis')")
    assert.error_contains(function() sim:set_terms{aniso = 1} end,
      "option 'aniso': boolean expected, got number")
    sim:set_terms{aniso = true, ll = true}
    local tm = sim:terms()
    assert.is_truthy(tm.aniso and tm.ll and not tm.volume and not tm.pressure, "terms on")
    sim:set{eps_ll = 6, temperature = 2, sigma = 0.12, sigma_phi = 0.4, kv = 0, dp = 0,
            moves = {shift = 1, rotate = 2, flip = true}}
    local g = sim:get()
    assert.are.equal(6, g.eps_ll, "eps")
    assert.are.equal(0.5, g.beta, "beta")
    assert.are.equal(2, g.temperature, "T")
    assert.are.equal(0.12, g.sigma, "sigma")
    assert.are.equal(0.4, g.sigma_phi, "sigma_phi")
    assert.are.equal(2, g.moves.rotate, "rotate weight")
    assert.are.equal(1, g.threads, "serial by default")
    sim:set{threads = 2}
    assert.are.equal(2, sim:get().threads, "split sweeps")
    sim:set{threads = 1}
    assert.are.equal(1, sim:get().threads, "serial again")
    assert.error_contains(function() sim:set{threads = 3} end,
      "sim:set: threads must be 1 or 2, got 3")
    assert.error_contains(function() sim:set{temperature = 0} end,
      "sim:set: beta must be in (0, inf), got inf")
    assert.error_contains(function() sim:set{temperature = -1} end,
      "sim:set: beta must be in (0, inf), got -1")
    assert.error_contains(function() sim:set{beta = 1, temperature = 1} end,
      "give 'beta' or 'temperature', not both")
    assert.error_contains(function() sim:set{sigma = 2} end, "sim:set: sigma must be in (0, 1], got 2")
    assert.error_contains(function() sim:set{moves = {flp = 1}} end,
      "bad argument #1 to 'set' (invalid move 'flp'")
    assert.error_contains(function() sim:set{moves = {flip = -1}} end,
      "move weight 'flip' must be in [0, 100]")
    assert.error_contains(function() sim:set{kv = -1} end, "sim:set: kv must be in [0, inf), got -1")
    assert.error_contains(function() sim:set{epsll = 1} end, "unknown option 'epsll'")
    sim:set{beta = 1, moves = {rotate = 1}}
    -- volume on with v0 unset takes the current volume
    local vs = tentacle.icosphere{nu = 3}
    vs:set_terms{volume = true}
    assert.near(vs:volume(), vs:get().v0, 1e-9 * vs:volume(), "v0 defaults to the volume")
    vs:close()

    -- per-vertex parameters ------------------------------------------------------
    sim:set_vertex(all, {kappa = 100, kpar = 20, kperp = 30, cpar = 0, cperp = 0})
    sim:set_vertex(sim:tag("cap", "apex"), {kappa = 10})
    local kap = sim:values("kappa")
    assert.are.equal(N, #kap, "values length")
    assert.are.equal(10, kap[N], "cap kappa")
    assert.are.equal(100, kap[1], "body kappa")
    assert.are.equal(30, sim:values("kperp")[3], "kperp")
    assert.error_contains(function() sim:set_vertex(all, {kappa = -1}) end,
      "set_vertex: kappa must be in [0, inf), got -1")
    assert.error_contains(function() sim:set_vertex(all, {kperp = -0.5}) end,
      "set_vertex: kperp must be in [0, inf), got -0.5")
    assert.error_contains(function() sim:set_vertex(all, {c_on = 1}) end,
      "set_vertex: c_perp_on needs an activity")
    assert.error_contains(function() sim:set_vertex(all, {kapa = 1}) end, "unknown option 'kapa'")
    assert.error_contains(function() sim:set_vertex({}, {kappa = 1}) end,
      "bad argument #1 to 'set_vertex' (tentacle.Selection expected")
    assert.error_contains(function() sim:values("nothing") end,
      "bad argument #1 to 'values' (invalid option 'nothing')")
    for _, k in ipairs{"tag", "pinned", "active", "member", "degree", "cpar", "cperp"} do
      assert.are.equal(N, #sim:values(k), "values " .. k)
    end
    assert.are.equal("apex", sim:values("tag")[N], "values tag")
    local v = sim:vertex(N)
    assert.are.equal("apex", v.tag, "vertex tag")
    assert.are.equal(10, v.kappa, "vertex kappa")
    assert.are.equal(#nb, v.degree, "vertex degree")
    assert.is_truthy(v.director and v.normal and v.frozen and v.H and v.area > 0, "vertex fields")
    assert.error_contains(function() sim:vertex(0) end,
      "bad argument #1 to 'vertex' (vertex index must be in [1, " .. N .. "], got 0)")

    -- directors -------------------------------------------------------------------
    sim:set_directors(cyl, {0, 0, 1})
    local d = {sim:director(sim:ball({info.radius, 0, (info.z_cap + info.z_foot) / 2}, 2):indices()[1])}
    assert.near(1, math.abs(d[3]), 1e-6, "axial director on the cylinder")
    local before = sim:directors()
    assert.error_contains(function() sim:set_directors(all, function(_, _, _, _, nx, ny, nz) return nx, ny, nz end) end,
      "lies along its normal")
    local after = sim:directors()
    for i = 1, #before do if before[i] ~= after[i] then error("set_directors changed something on error") end end
    assert.error_contains(function() sim:set_directors(all, function() return 1 end) end,
      "must return 3 numbers")
    assert.error_contains(function() sim:set_directors(all, "rand") end, "invalid option 'rand'")
    assert.error_contains(function() sim:set_directors(all, 5) end,
      "bad argument #2 to 'set_directors'")
    sim:set_directors(cap, "random")
    sim:set_directors(sim:tag("foot"), function(_, x, y) return x + 1e-3, y, 0 end)
    assert.are.equal(3 * N, #sim:directors(), "directors flat")
    assert.are.equal(3 * N, #sim:directors("frozen"), "frozen flat")
    assert.are.equal(3 * N, #sim:normals(), "normals")
    assert.are.equal(3 * N, #sim:positions(), "positions")
    local _, _, z = sim:position(N)
    assert.near(info.z_cap + info.radius, z, 1e-9, "apex height")
    local f = sim:faces()
    assert.are.equal(3 * nf == 0 and 0 or 3 * select(3, sim:size()), #f, "faces")
    for i = 1, #f do if f[i] < 1 or f[i] > N then error("face index out of range") end end

    -- head defects ---------------------------------------------------------------
    assert.error_contains(function() sim:head{pattern = "star"} end,
      "bad argument #1 to 'head' (invalid pattern 'star' (aster, ring, none))")
    assert.error_contains(function() sim:head{apex = 0} end, "option 'apex' must be in [1, " .. N)
    assert.error_contains(function() ico:head{} end, "option 'apex' is required")
    local head = sim:head{pattern = "none"}
    assert.are.equal(0, #sim:pinned(), "none pins nothing")
    assert.are.equal(#sim:rings(N, 2), #head, "head = apex + two rings")
    head = sim:head{pattern = "aster"}
    assert.are.equal(#head, #sim:pinned(), "aster pins the head")
    local xc = {sim:position(N)}
    for _, i in ipairs(head:indices()) do
      if i ~= N then
        local vi = sim:vertex(i)
        local r = {xc[1] - vi.x, xc[2] - vi.y, xc[3] - vi.z}
        local n = vi.normal
        local p = r[1] * n[1] + r[2] * n[2] + r[3] * n[3]
        local t = {r[1] - p * n[1], r[2] - p * n[2], r[3] - p * n[3]}
        local l = math.sqrt(t[1] ^ 2 + t[2] ^ 2 + t[3] ^ 2)
        local dd = vi.director
        assert.near(1, (dd[1] * t[1] + dd[2] * t[2] + dd[3] * t[3]) / l, 1e-9,
          "aster director points at the apex")
        assert.are.equal(vi.frozen[1], dd[1], "frozen = director")
      end
    end
    sim:pin(head, false)
    assert.are.equal(0, #sim:pinned(), "unpin")
    head = sim:head{pattern = "ring"}
    for _, i in ipairs(head:indices()) do
      if i ~= N then
        local vi = sim:vertex(i)
        local r = {xc[1] - vi.x, xc[2] - vi.y, xc[3] - vi.z}
        local l = math.sqrt(r[1] ^ 2 + r[2] ^ 2 + r[3] ^ 2)
        local dd = vi.director
        assert.is_truthy(math.abs(dd[1] * r[1] + dd[2] * r[2] + dd[3] * r[3]) / l < 0.6,
          "ring director roughly azimuthal")
      end
    end
    assert.is_truthy(#sim:pinned() == #head, "ring pins the head")
    assert.error_contains(function() sim:pin(head, 1) end,
      "bad argument #2 to 'pin' (boolean expected")

    -- activity ---------------------------------------------------------------------
    local zone = sim:tag("cap") - head
    assert.error_contains(function() ico:activity{zone = ico:all(), fraction = 0.5} end,
      "activity: the activity needs the anisotropic term")
    assert.error_contains(function() sim:activity{zone = none, fraction = 0.5} end,
      "activity: the zone must hold [1, " .. N .. "] vertices, got 0")
    assert.error_contains(function() sim:activity{fraction = 0.5} end,
      "option 'zone' (a selection) is required")
    assert.error_contains(function() sim:activity{zone = zone} end,
      "option 'fraction' or 'n0plus' is required")
    assert.error_contains(function() sim:activity{zone = zone, fraction = 1.5} end,
      "activity: n0plus must be in [0, " .. #zone .. "], got " .. 1.5 * #zone)
    assert.error_contains(function() sim:activity{zone = zone, fraction = -0.1} end,
      "activity: n0plus must be in [0, " .. #zone .. "], got -")
    assert.error_contains(function() sim:activity{zone = zone, n0plus = #zone + 1} end,
      "activity: n0plus must be in [0, " .. #zone .. "], got " .. #zone + 1)
    assert.error_contains(function() sim:activity{zone = zone, fraction = 0.5, n0plus = 3} end,
      "not both")
    assert.error_contains(function() sim:activity{zone = zone, fraction = 0.5, mu = -1} end,
      "activity: mu must be in [0, inf), got -1")
    assert.error_contains(function() sim:activity{zone = zone, fraction = 0.5, f_switch = 2} end,
      "activity: f_switch must be in [0, 1], got 2")
    assert.error_contains(function() sim:activity{zone = zone, fraction = 1, exclude = zone - sim:rings(N, 3)} end,
      "initial must be in [0,")
    assert.error_contains(function() sim:activity{zone = zone, fraction = 0.5, zonee = 1} end,
      "unknown option 'zonee'")
    assert.error_contains(function() sim:activity_info().n = 1; sim:activity_set{} end,
      "attempt to index a nil value")
    assert.error_contains(function() sim:activity_step() end,
      "no activity (set one up with sim:activity)")
    sim:activity{zone = zone, fraction = 0.5, c_on = 1.25, f_switch = 0.2,
      exclude = sim:rings(N, 3)}
    local ai = sim:activity_info()
    assert.are.equal(#zone, ai.n, "zone size")
    assert.are.equal(math.floor(0.5 * #zone + 0.5), ai.nplus, "initial N+")
    assert.are.equal(ai.n - ai.nplus, ai.nminus, "N-")
    assert.are.equal(ai.nplus - ai.nminus, ai.A, "A")
    assert.near(2 * 0.5 * #zone - #zone, ai.A0, 1e-12, "A0")
    assert.near(10 / #zone, ai.mu, 1e-15, "mu default")
    assert.are.equal(0.2, ai.f_switch, "f_switch") assert.are.equal(true, ai["local"], "local")
    local act = sim:active()
    assert.are.equal(ai.nplus, #act, "active selection")
    assert.are.equal(0, #(act * sim:rings(N, 3)), "exclude respected")
    local cperp = sim:values("cperp")
    for i = 1, N do
      local want = act:has(i) and 1.25 or 0
      if cperp[i] ~= want then error("cperp " .. i .. " = " .. cperp[i] .. ", want " .. want) end
    end
    assert.error_contains(function() sim:set_vertex(zone, {cperp = 1}) end,
      "set_vertex: c_perp of vertex " .. zone:indices()[1] - 1 .. " belongs to the activity")
    sim:set_vertex(cyl, {cperp = 0})  -- outside the zone: fine
    assert.error_contains(function() sim:set_active(head, true) end, "is not in the activity zone")
    assert.error_contains(function() sim:activity_rates(0) end, "vertex index must be in")
    -- the names c_par, c_perp, c_perp_on and their older cpar, cperp, c_on
    sim:set_vertex(zone, {c_perp_on = 1.75})
    local a1 = act:indices()[1]
    local va = sim:vertex(a1)
    assert.are.equal(1.75, va.c_perp, "c_perp_on re-applied to active vertices")
    assert.is_truthy(va.c_perp == va.cperp and va.c_perp_on == 1.75 and va.c_on == 1.75
      and va.c_par == va.cpar, "vertex(): both names, the same values")
    local cp_new, cp_old = sim:values("c_perp"), sim:values("cperp")
    for i = 1, N do
      if cp_new[i] ~= cp_old[i] then error("values c_perp/cperp differ at " .. i) end
    end
    assert.are.equal(1.75, sim:values("c_perp_on")[a1], "values c_perp_on")
    assert.error_contains(function() sim:set_vertex(zone, {c_perp = 1}) end,
      "belongs to the activity")
    assert.error_contains(function() sim:set_vertex(cyl, {c_perp = 0, cperp = 0}) end,
      "options 'c_perp' and 'cperp' name the same value: give one")
    sim:set_vertex(cyl, {c_par = 0.25})
    assert.are.equal(0.25, sim:values("cpar")[cyl:indices()[1]], "c_par sets what cpar reads")
    sim:set_vertex(cyl, {cpar = 0})
    sim:set_vertex(zone, {c_on = 1.5})
    assert.are.equal(1.5, sim:vertex(act:indices()[1]).cperp, "c_on re-applied to active vertices")
    sim:activity_set{mu = 0.5, f_switch = 0.3, ["local"] = false, fraction = 0.6, c_on = 1}
    ai = sim:activity_info()
    assert.are.equal(0.5, ai.mu, "mu set")
    assert.are.equal(false, ai["local"], "local off")
    assert.near(0.6, ai.target, 1e-12, "target")
    assert.error_contains(function() sim:activity_set{mu = -1} end,
      "activity_set: mu must be in [0, inf), got -1")
    assert.error_contains(function() sim:activity_set{c_o = 1} end, "unknown option 'c_o'")
    sim:activity_step(10)
    assert.are.equal(10 * math.floor(0.3 * #zone + 0.5), sim:activity_info().tries,
      "activity_step tries")
    assert.error_contains(function() sim:activity_step(-1) end, "round count must be in [0, inf)")
    local newzone = sim:tag("cap")  -- includes the head now
    assert.error_contains(function() sim:activity_zone(none) end,
      "activity_zone: the zone must hold [1, " .. N .. "] vertices, got 0")
    sim:activity_zone(newzone)
    assert.are.equal(#newzone, sim:activity_info().n, "zone replaced")
    assert.are.equal(0, #(sim:active() - newzone), "no active vertex outside the zone")

    -- queries -------------------------------------------------------------------
    local e, ef = sim:energy(), sim:energy_full()
    for _, k in ipairs{"bend", "par", "perp", "ll", "volume", "pressure", "total"} do
      assert.near(ef[k], e[k], 1e-9 * math.abs(ef.total) + 1e-9, "energy " .. k)
    end
    assert.is_truthy(sim:area() > 0 and sim:volume() > 0, "area volume")
    assert.are.equal(0, sim:sweeps(), "no sweeps yet")
    assert.are.equal(true, sim:check(), "check")
    local a0 = sim:acceptance()
    assert.are.equal(0, a0.shift, "acceptance before")
    assert.are.equal(0, a0.attempts.flip, "attempts before")

    -- stages -----------------------------------------------------------------------
    sim:pin(sim:pinned(), false)
    local head2 = sim:head{pattern = "aster"}
    local x0 = sim:positions()
    local samples, hooks = {}, 0
    local done, intr = sim:run{sweeps = 60, every = 20, moves = {flip = 2},
      sample = function(s, k) samples[#samples + 1] = k; assert.are.equal(sim, s,
        "sample gets the sim") end,
      hooks = {{every = 30, fn = function() hooks = hooks + 1 end}}}
    assert.are.equal(60, done, "done") assert.are.equal(false, intr, "not interrupted")
    assert.are.equal(3, #samples, "samples") assert.are.equal(60, samples[3], "sample k")
    assert.are.equal(2, hooks, "hooks")
    assert.are.equal(60, sim:sweeps(), "sweeps counted")
    assert.are.equal(1, sim:get().moves.flip, "stage weights restored")
    local acc = sim:acceptance()
    assert.are.equal(60 * 2 * select(2, sim:size()), acc.attempts.flip,
      "flip weight 2 for the stage")
    assert.is_truthy(acc.shift > 0 and acc.shift < 1 and acc.rotate > 0 and acc.flip >= 0,
      "acceptance ratios")
    assert.are.equal(60 * N, acc.attempts.shift,
      "shift attempts (N per sweep, drawn among the free vertices)")
    local x1 = sim:positions()
    for _, i in ipairs(head2:indices()) do
      for k = 1, 3 do if x0[3 * i - 3 + k] ~= x1[3 * i - 3 + k] then error("pinned vertex moved") end end
    end
    sim:reset_counters()
    assert.are.equal(0, sim:acceptance().attempts.shift, "reset_counters")
    assert.are.equal(0, sim:activity_info().tries, "reset activity counters")
    done = sim:run{sweeps = 10, moves = {flip = false, rotate = false}, activity = false}
    assert.are.equal(10, done, "plain stage")
    assert.are.equal(0, sim:acceptance().attempts.flip, "flip off")
    assert.are.equal(0, sim:acceptance().attempts.rotate, "rotate off")
    assert.are.equal(0, sim:activity_info().tries, "activity off")
    done = sim:run{sweeps = 100, every = 5,
      sample = function(_, k) if k == 15 then return false end end}
    assert.are.equal(15, done, "sample returning false stops the stage")
    assert.error_contains(function() sim:run{} end,
      "bad argument #1 to 'run' (option 'sweeps' is required)")
    assert.error_contains(function() sim:run{sweeps = -1} end, "option 'sweeps' must be in [0,")
    assert.error_contains(function() sim:run{sweeps = 1, sweep = 1} end, "unknown option 'sweep'")
    assert.error_contains(function() sim:run{sweeps = 1, moves = {flp = 1}} end,
      "bad argument #1 to 'run' (invalid move 'flp'")
    assert.error_contains(function() sim:run{sweeps = 1, every = 1} end,
      "option 'every' needs 'sample'")
    assert.error_contains(function() sim:run{sweeps = 1, sample = print} end,
      "option 'sample' needs 'every'")
    assert.error_contains(function() sim:run{sweeps = 1, every = 0, sample = print} end,
      "option 'every' must be in [1,")
    assert.error_contains(function() sim:run{sweeps = 1, hooks = {{every = 1}}} end,
      "hook 1: 'fn' must be a function")
    assert.error_contains(function() sim:run{sweeps = 1, hooks = {{every = 1, fn = print, x = 1}}} end,
      "hook 1: unknown option 'x'")
    assert.error_contains(function() ico:run{sweeps = 1, activity = true} end,
      "option 'activity': no activity")
    assert.error_contains(function()
      sim:run{sweeps = 10, every = 2,
        sample = function(_, k) if k == 4 then error("callback failed") end end}
    end, "test_api.lua:", "callback failed", "stack traceback:")
    assert.are.equal(1, sim:get().moves.flip, "weights restored after a callback error")
    assert.error_contains(function() sim:run{sweeps = 2, every = 1, sample = function(s) s:run{sweeps = 1} end} end,
      "already running a stage")
    assert.error_contains(function() sim:run{sweeps = 2, every = 1, sample = function(s) s:close() end} end,
      "cannot close a sim while it runs a stage")
    -- the sim is still usable and consistent after callback errors
    assert.are.equal(true, sim:check(), "check after errors")
    e, ef = sim:energy(), sim:energy_full()
    assert.near(ef.total, e.total, 1e-9 * math.abs(ef.total), "energy after stages")
    -- changing parameters between stages (and inside a callback)
    sim:run{sweeps = 4, every = 2, sample = function(s) s:set{eps_ll = 3} end}
    assert.are.equal(3, sim:get().eps_ll, "set in a callback")
    assert.near(sim:energy_full().total, sim:energy().total,
      1e-9 * math.abs(sim:energy_full().total), "energy after set")

    -- params / record outside a declared run ------------------------------------------
    assert.are.equal(nil, tentacle.run_info(), "no run declared")
    assert.error_contains(function() tentacle.record{x = 1} end, "call tentacle.params first")
    assert.are.equal(true, tentacle.mkdir(E.tmp .. "/api/a/b"), "mkdir -p")
    local okj = tentacle.write_json(E.tmp .. "/api/a/x.json",
      {b = {1, 2, 3}, a = "q\"", c = true, d = 1.5})
    assert.are.equal(true, okj, "write_json")
    assert.are.equal('{\n  "a": "q\\"",\n  "b": [1, 2, 3],\n  "c": true,\n  "d": 1.5\n}\n',
      tspec.read(E.tmp .. "/api/a/x.json"), "json text")
    local nilv, msg = tentacle.write_json("/nonexistent/dir/x.json", {})
    assert.are.equal(nil, nilv, "write_json failure")
    assert.is_truthy(msg:find("/nonexistent/dir/x.json", 1, true), "message names the path")
    assert.error_contains(function() tentacle.write_json(E.tmp .. "/api/y.json", {f = print}) end,
      "cannot encode a function")

    -- split sweeps from Lua -------------------------------------------------------------
    local sp = tentacle.icosphere{nu = 6, seed = 4}
    sp:set_terms{aniso = true, ll = true}
    sp:set_vertex(sp:all(), {kappa = 10, kpar = 20, kperp = 30, cperp = 1})
    sp:set{eps_ll = 6, threads = 2}
    sp:run{sweeps = 20}
    local es, efs = sp:energy(), sp:energy_full()
    assert.near(efs.total, es.total, 1e-9 * math.abs(efs.total),
      "split sweeps keep the running energy")
    assert.are.equal(true, sp:check(), "split sweeps keep the invariants")
    assert.are.equal(20 * 362, sp:acceptance().attempts.shift,
      "split sweeps make their quotas (N = 362)")
    sp:close()

    sim:close()
    ico:close()
  end)
end)
