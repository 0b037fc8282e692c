-- test_api.lua: every function of the tentacle module and its errors
local T = require "check"
local tentacle = require "tentacle"

-- module ------------------------------------------------------------------
T.ok(type(tentacle.version) == "string" and tentacle.version:match("^%d+%.%d+"), "version")
local names = {}
for _, t in ipairs(tentacle.terms()) do names[t.name] = t end
T.ok(names.aniso and names.aniso.nematic and names.ll and names.volume and names.pressure, "terms")
T.eq(tentacle.logistic(0), 0.5, "logistic(0)")
T.eq(tentacle.logistic(1e4), 0.0, "logistic(1e4)")
T.eq(tentacle.logistic(-1e4), 1.0, "logistic(-1e4)")
T.eq(tentacle.logistic(math.huge), 0.0, "logistic(inf)")
T.eq(tentacle.logistic(-math.huge), 1.0, "logistic(-inf)")
T.eq(tentacle.interrupted(), false, "interrupted")
T.raises(function() tentacle.logistic("x") end, "bad argument #1 to 'logistic'")

-- builders ----------------------------------------------------------------
local ico = tentacle.icosphere{nu = 3, seed = 2}
T.eq(select(1, ico:size()), 92, "icosphere N")
local nv, ne, nf = ico:size()
T.eq(ne, 3 * (nv - 2), "edges") T.eq(nf, 2 * (nv - 2), "faces")
T.ok(tostring(ico):find("tentacle.Sim (92 vertices", 1, true), "tostring")
T.eq(ico:info().builder, "icosphere", "info builder")
T.ok(ico:info().radius > 1, "info radius")
T.raises(function() tentacle.icosphere{nu = 0} end,
  "bad argument #1 to 'icosphere' (option 'nu' must be in [1, 200], got 0)")
T.raises(function() tentacle.icosphere{nx = 3} end, "bad argument #1 to 'icosphere' (unknown option 'nx')")
T.raises(function() tentacle.icosphere{nu = 2.5} end, "option 'nu': integer expected")
T.raises(function() tentacle.icosphere{seed = "a"} end, "option 'seed': integer expected, got string")
T.raises(function() tentacle.icosphere(5) end, "bad argument #1 to 'icosphere' (table expected")
T.eq(select(1, tentacle.icosphere():size()), 162, "icosphere default nu = 4")

local sim = tentacle.hydra{n = 600, seed = 5}
local info = sim:info()
T.eq(info.builder, "hydra", "hydra info")
for _, k in ipairs{"radius", "length", "z_cap", "z_foot", "corner", "apex", "n", "length_ratio"} do
  T.ok(type(info[k]) == "number", "hydra info " .. k)
end
local N = sim:size()
T.eq(info.apex, N, "apex is the last vertex")
T.raises(function() tentacle.hydra{n = 10} end,
  "bad argument #1 to 'hydra' (option 'n' must be in [200, 1000000], got 10)")
T.raises(function() tentacle.hydra{length_ratio = 100} end, "option 'length_ratio' must be in [0.25, 10")
info.apex = -1
T.eq(sim:info().apex, N, "info is a copy")

-- close, __gc, __close -------------------------------------------------------
do
  local s = tentacle.icosphere{nu = 2}
  s:close()
  s:close()  -- safe twice
  T.eq(tostring(s), "tentacle.Sim (closed)", "closed tostring")
  T.raises(function() s:size() end, "attempt to use a closed sim")
  do local c <close> = tentacle.icosphere{nu = 2}; T.eq(select(1, c:size()), 42, "close var") end
end

-- selections --------------------------------------------------------------
local all, none = sim:all(), sim:none()
T.eq(#all, N, "all") T.eq(none:count(), 0, "none")
local apex, cap, cyl, foot = sim:tag("apex"), sim:tag("cap"), sim:tag("cylinder"), sim:tag("foot")
T.eq(#apex, 1, "one apex") T.ok(apex:has(N), "apex index")
T.eq(#apex + #cap + #cyl + #foot, N, "tags cover the mesh")
T.eq(#sim:tag("cap", "apex"), #cap + 1, "tag union")
T.raises(function() sim:tag("head") end, "bad argument #1 to 'tag' (invalid option 'head')")
T.raises(function() sim:tag() end, "bad argument #1 to 'tag'")
T.ok((cap + apex) == sim:tag("cap", "apex"), "__add, __eq")
T.eq(#(all * cap), #cap, "__mul") T.eq(#(all - cap), N - #cap, "__sub") T.eq(#(-cap), N - #cap, "__unm")
T.eq(#cap:union(cyl), #cap + #cyl, "union") T.eq(#cap:inter(cyl), 0, "inter")
T.eq(#all:minus(cap), N - #cap, "minus") T.eq(#cap:complement(), N - #cap, "complement")
local idx = apex:indices()
T.eq(#idx, 1, "indices") T.eq(idx[1], N, "indices value")
T.ok(tostring(cap):find("tentacle.Selection (", 1, true), "sel tostring")
T.raises(function() cap:has(0) end, "bad argument #1 to 'has' (vertex index must be in [1, " .. N .. "]")
T.raises(function() return cap + ico:all() end, "selection of a 92-vertex mesh used with a " .. N .. "-vertex mesh")
T.raises(function() ico:pin(cap) end, "bad argument #1 to 'pin' (selection of a " .. N)
local top = sim:halfspace({0, 0, 1}, info.z_cap)
T.ok(#top >= #cap - 5 and #top <= #cap + 1, "halfspace ~ cap")
T.eq(#sim:halfspace({0, 0, 2}, -1), N, "halfspace normalizes n")
T.raises(function() sim:halfspace({0, 0, 0}) end, "normal must be nonzero")
T.raises(function() sim:halfspace({0, 0}) end, "table of 3 numbers expected")
T.eq(#sim:ball(N, 0), 1, "ball of radius 0 at a vertex")
T.eq(#sim:ball({0, 0, 0}, 1e9), N, "ball everything")
T.raises(function() sim:ball(N, -1) end, "radius must be in [0, inf)")
local nb = sim:neighbours(N)
T.eq(#sim:rings(N, 0), 1, "rings 0") T.eq(#sim:rings(N, 1), 1 + #nb, "rings 1")
T.ok(#sim:rings(N, 2) > #sim:rings(N, 1), "rings 2")
T.raises(function() sim:rings(N + 1, 1) end, "bad argument #1 to 'rings' (vertex index must be in [1, " .. N)
T.raises(function() sim:rings(1, -1) end, "ring count must be in [0, inf)")
T.eq(#sim:select{1, 2, 2, 5}, 3, "select") T.ok(sim:select{7}:has(7), "select index")
T.raises(function() sim:select{0} end, "entry 1 must be a vertex index in [1, " .. N)
T.raises(function() sim:select{1.5} end, "entry 1 must be a vertex index")
local calls = 0
local odd = sim:where(function(i, x, y, z, tag, label) calls = calls + 1; return i % 2 == 1 end)
T.eq(calls, N, "where once per vertex") T.eq(#odd, (N + 1) // 2, "where")
T.eq(#sim:where(function(_, _, _, _, tag) return tag == "foot" end), #foot, "where tag")
T.raises(function() sim:where(function() error("boom") end) end, "boom")
T.raises(function() sim:where(5) end, "bad argument #1 to 'where' (function expected")

-- labels -------------------------------------------------------------------
T.eq(#sim:label(2), #cap, "labels start as tags (cap = 2)")
sim:set_vertex(cap, {label = 7})
T.eq(#sim:label(7), #cap, "label set") T.eq(#sim:label(7, 1), #cap + 1, "label union")
T.eq(sim:values("label")[1], 4, "foot label 4")
T.raises(function() sim:label("x") end, "bad argument #1 to 'label' (number expected")

-- terms and global parameters ------------------------------------------------
T.eq(sim:terms().aniso, false, "no aniso yet")
T.raises(function() sim:set_vertex(all, {kpar = 1}) end, "option 'kpar' needs the 'aniso' term")
T.raises(function() sim:values("kpar") end, "'kpar' needs the 'aniso' term")
T.eq(sim:directors(), nil, "no directors") T.eq(sim:director(1), nil, "no director")
T.raises(function() sim:set_terms{anis = true} end, "bad argument #1 to 'set_terms' (unknown option 'anis')")
T.raises(function() sim:set_terms{aniso = 1} end, "option 'aniso': boolean expected, got number")
sim:set_terms{aniso = true, ll = true}
local tm = sim:terms()
T.ok(tm.aniso and tm.ll and not tm.volume and not tm.pressure, "terms on")
sim:set{eps_ll = 6, temperature = 2, sigma = 0.12, sigma_phi = 0.4, kv = 0, dp = 0,
        moves = {shift = 1, rotate = 2, flip = true}}
local g = sim:get()
T.eq(g.eps_ll, 6, "eps") T.eq(g.beta, 0.5, "beta") T.eq(g.temperature, 2, "T")
T.eq(g.sigma, 0.12, "sigma") T.eq(g.sigma_phi, 0.4, "sigma_phi") T.eq(g.moves.rotate, 2, "rotate weight")
T.eq(g.threads, 1, "serial by default")
sim:set{threads = 2}
T.eq(sim:get().threads, 2, "split sweeps")
sim:set{threads = 1}
T.eq(sim:get().threads, 1, "serial again")
T.raises(function() sim:set{threads = 3} end, "option 'threads' must be in [1, 2], got 3")
T.raises(function() sim:set{temperature = 0} end,
  "bad argument #1 to 'set' (option 'temperature' must be in (0, inf], got 0")
T.raises(function() sim:set{temperature = -1} end, "option 'temperature' must be in (0, inf]")
T.raises(function() sim:set{beta = 1, temperature = 1} end, "give 'beta' or 'temperature', not both")
T.raises(function() sim:set{sigma = 2} end, "option 'sigma' must be in (0, 1]")
T.raises(function() sim:set{moves = {flp = 1}} end, "bad argument #1 to 'set' (invalid move 'flp'")
T.raises(function() sim:set{moves = {flip = -1}} end, "move weight 'flip' must be in [0, 100]")
T.raises(function() sim:set{kv = -1} end, "option 'kv' must be in [0, inf]")
T.raises(function() sim:set{epsll = 1} end, "unknown option 'epsll'")
sim:set{beta = 1, moves = {rotate = 1}}
-- volume on with v0 unset takes the current volume
local vs = tentacle.icosphere{nu = 3}
vs:set_terms{volume = true}
T.near(vs:get().v0, vs:volume(), 1e-9 * vs:volume(), "v0 defaults to the volume")
vs:close()

-- per-vertex parameters ------------------------------------------------------
sim:set_vertex(all, {kappa = 100, kpar = 20, kperp = 30, cpar = 0, cperp = 0})
sim:set_vertex(sim:tag("cap", "apex"), {kappa = 10})
local kap = sim:values("kappa")
T.eq(#kap, N, "values length") T.eq(kap[N], 10, "cap kappa") T.eq(kap[1], 100, "body kappa")
T.eq(sim:values("kperp")[3], 30, "kperp")
T.raises(function() sim:set_vertex(all, {kappa = -1}) end,
  "bad argument #2 to 'set_vertex' (option 'kappa' must be in [0, inf], got -1")
T.raises(function() sim:set_vertex(all, {kperp = -0.5}) end, "option 'kperp' must be in [0, inf]")
T.raises(function() sim:set_vertex(all, {c_on = 1}) end, "option 'c_on' needs an activity")
T.raises(function() sim:set_vertex(all, {kapa = 1}) end, "unknown option 'kapa'")
T.raises(function() sim:set_vertex({}, {kappa = 1}) end, "bad argument #1 to 'set_vertex' (tentacle.Selection expected")
T.raises(function() sim:values("nothing") end, "bad argument #1 to 'values' (invalid option 'nothing')")
for _, k in ipairs{"tag", "pinned", "active", "member", "degree", "cpar", "cperp"} do
  T.eq(#sim:values(k), N, "values " .. k)
end
T.eq(sim:values("tag")[N], "apex", "values tag")
local v = sim:vertex(N)
T.eq(v.tag, "apex", "vertex tag") T.eq(v.kappa, 10, "vertex kappa") T.eq(v.degree, #nb, "vertex degree")
T.ok(v.director and v.normal and v.frozen and v.H and v.area > 0, "vertex fields")
T.raises(function() sim:vertex(0) end, "bad argument #1 to 'vertex' (vertex index must be in [1, " .. N .. "], got 0)")

-- directors -------------------------------------------------------------------
sim:set_directors(cyl, {0, 0, 1})
local d = {sim:director(sim:ball({info.radius, 0, (info.z_cap + info.z_foot) / 2}, 2):indices()[1])}
T.near(math.abs(d[3]), 1, 1e-6, "axial director on the cylinder")
local before = sim:directors()
T.raises(function() sim:set_directors(all, function(_, _, _, _, nx, ny, nz) return nx, ny, nz end) end,
  "lies along its normal")
local after = sim:directors()
for i = 1, #before do if before[i] ~= after[i] then error("set_directors changed something on error") end end
T.raises(function() sim:set_directors(all, function() return 1 end) end, "must return 3 numbers")
T.raises(function() sim:set_directors(all, "rand") end, "invalid option 'rand'")
T.raises(function() sim:set_directors(all, 5) end, "bad argument #2 to 'set_directors'")
sim:set_directors(cap, "random")
sim:set_directors(sim:tag("foot"), function(i, x, y) return x + 1e-3, y, 0 end)
T.eq(#sim:directors(), 3 * N, "directors flat") T.eq(#sim:directors("frozen"), 3 * N, "frozen flat")
T.eq(#sim:normals(), 3 * N, "normals") T.eq(#sim:positions(), 3 * N, "positions")
local x, y, z = sim:position(N)
T.near(z, info.z_cap + info.radius, 1e-9, "apex height")
local f = sim:faces()
T.eq(#f, 3 * nf == 0 and 0 or 3 * select(3, sim:size()), "faces")
for i = 1, #f do if f[i] < 1 or f[i] > N then error("face index out of range") end end

-- head defects ---------------------------------------------------------------
T.raises(function() sim:head{pattern = "star"} end, "bad argument #1 to 'head' (invalid pattern 'star' (aster, ring, none))")
T.raises(function() sim:head{apex = 0} end, "option 'apex' must be in [1, " .. N)
T.raises(function() ico:head{} end, "option 'apex' is required")
local head = sim:head{pattern = "none"}
T.eq(#sim:pinned(), 0, "none pins nothing")
T.eq(#head, #sim:rings(N, 2), "head = apex + two rings")
head = sim:head{pattern = "aster"}
T.eq(#sim:pinned(), #head, "aster pins the head")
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
    T.near((dd[1] * t[1] + dd[2] * t[2] + dd[3] * t[3]) / l, 1, 1e-9, "aster director points at the apex")
    T.eq(dd[1], vi.frozen[1], "frozen = director")
  end
end
sim:pin(head, false)
T.eq(#sim:pinned(), 0, "unpin")
head = sim:head{pattern = "ring"}
for _, i in ipairs(head:indices()) do
  if i ~= N then
    local vi = sim:vertex(i)
    local r = {xc[1] - vi.x, xc[2] - vi.y, xc[3] - vi.z}
    local l = math.sqrt(r[1] ^ 2 + r[2] ^ 2 + r[3] ^ 2)
    local dd = vi.director
    T.ok(math.abs(dd[1] * r[1] + dd[2] * r[2] + dd[3] * r[3]) / l < 0.6, "ring director roughly azimuthal")
  end
end
T.ok(#sim:pinned() == #head, "ring pins the head")
T.raises(function() sim:pin(head, 1) end, "bad argument #2 to 'pin' (boolean expected")

-- activity ---------------------------------------------------------------------
local zone = sim:tag("cap") - head
T.raises(function() ico:activity{zone = ico:all(), fraction = 0.5} end, "the activity needs the 'aniso' term")
T.raises(function() sim:activity{zone = none, fraction = 0.5} end, "option 'zone' selects no vertex (at least 1 needed)")
T.raises(function() sim:activity{fraction = 0.5} end, "option 'zone' (a selection) is required")
T.raises(function() sim:activity{zone = zone} end, "option 'fraction' or 'n0plus' is required")
T.raises(function() sim:activity{zone = zone, fraction = 1.5} end, "option 'fraction' must be in [0, 1], got 1.5")
T.raises(function() sim:activity{zone = zone, fraction = -0.1} end, "option 'fraction' must be in [0, 1]")
T.raises(function() sim:activity{zone = zone, n0plus = #zone + 1} end, "option 'n0plus' must be in [0, " .. #zone)
T.raises(function() sim:activity{zone = zone, fraction = 0.5, n0plus = 3} end, "not both")
T.raises(function() sim:activity{zone = zone, fraction = 0.5, mu = -1} end, "option 'mu' must be in [0, inf]")
T.raises(function() sim:activity{zone = zone, fraction = 0.5, f_switch = 2} end, "option 'f_switch' must be in [0, 1]")
T.raises(function() sim:activity{zone = zone, fraction = 1, exclude = zone - sim:rings(N, 3)} end,
  "initial must be in [0,")
T.raises(function() sim:activity{zone = zone, fraction = 0.5, zonee = 1} end, "unknown option 'zonee'")
T.raises(function() sim:activity_info().n = 1; sim:activity_set{} end, "attempt to index a nil value")
T.raises(function() sim:activity_step() end, "no activity (set one up with sim:activity)")
sim:activity{zone = zone, fraction = 0.5, c_on = 1.25, f_switch = 0.2, exclude = sim:rings(N, 3)}
local ai = sim:activity_info()
T.eq(ai.n, #zone, "zone size") T.eq(ai.nplus, math.floor(0.5 * #zone + 0.5), "initial N+")
T.eq(ai.nminus, ai.n - ai.nplus, "N-") T.eq(ai.A, ai.nplus - ai.nminus, "A")
T.near(ai.A0, 2 * 0.5 * #zone - #zone, 1e-12, "A0") T.near(ai.mu, 10 / #zone, 1e-15, "mu default")
T.eq(ai.f_switch, 0.2, "f_switch") T.eq(ai["local"], true, "local")
local act = sim:active()
T.eq(#act, ai.nplus, "active selection")
T.eq(#(act * sim:rings(N, 3)), 0, "exclude respected")
local cperp = sim:values("cperp")
for i = 1, N do
  local want = act:has(i) and 1.25 or 0
  if cperp[i] ~= want then error("cperp " .. i .. " = " .. cperp[i] .. ", want " .. want) end
end
T.raises(function() sim:set_vertex(zone, {cperp = 1}) end, "is in the activity zone (set c_on instead)")
sim:set_vertex(cyl, {cperp = 0})  -- outside the zone: fine
T.raises(function() sim:set_active(head, true) end, "is not in the activity zone")
T.raises(function() sim:activity_rates(0) end, "vertex index must be in")
sim:set_vertex(zone, {c_on = 1.5})
T.eq(sim:vertex(act:indices()[1]).cperp, 1.5, "c_on re-applied to active vertices")
sim:activity_set{mu = 0.5, f_switch = 0.3, ["local"] = false, fraction = 0.6, c_on = 1}
ai = sim:activity_info()
T.eq(ai.mu, 0.5, "mu set") T.eq(ai["local"], false, "local off") T.near(ai.target, 0.6, 1e-12, "target")
T.raises(function() sim:activity_set{mu = -1} end, "option 'mu' must be in [0, inf]")
T.raises(function() sim:activity_set{c_o = 1} end, "unknown option 'c_o'")
sim:activity_step(10)
T.eq(sim:activity_info().tries, 10 * math.floor(0.3 * #zone + 0.5), "activity_step tries")
T.raises(function() sim:activity_step(-1) end, "round count must be in [0, inf)")
local newzone = sim:tag("cap")  -- includes the head now
T.raises(function() sim:activity_zone(none) end, "selects no vertex")
sim:activity_zone(newzone)
T.eq(sim:activity_info().n, #newzone, "zone replaced")
T.eq(#(sim:active() - newzone), 0, "no active vertex outside the zone")

-- queries -------------------------------------------------------------------
local e, ef = sim:energy(), sim:energy_full()
for _, k in ipairs{"bend", "par", "perp", "ll", "volume", "pressure", "total"} do
  T.near(e[k], ef[k], 1e-9 * math.abs(ef.total) + 1e-9, "energy " .. k)
end
T.ok(sim:area() > 0 and sim:volume() > 0, "area volume")
T.eq(sim:sweeps(), 0, "no sweeps yet")
T.eq(sim:check(), true, "check")
local a0 = sim:acceptance()
T.eq(a0.shift, 0, "acceptance before") T.eq(a0.attempts.flip, 0, "attempts before")

-- stages -----------------------------------------------------------------------
sim:pin(sim:pinned(), false)
local head2 = sim:head{pattern = "aster"}
local x0 = sim:positions()
local samples, hooks = {}, 0
local done, intr = sim:run{sweeps = 60, every = 20, moves = {flip = 2},
  sample = function(s, k) samples[#samples + 1] = k; T.eq(s, sim, "sample gets the sim") end,
  hooks = {{every = 30, fn = function() hooks = hooks + 1 end}}}
T.eq(done, 60, "done") T.eq(intr, false, "not interrupted")
T.eq(#samples, 3, "samples") T.eq(samples[3], 60, "sample k")
T.eq(hooks, 2, "hooks")
T.eq(sim:sweeps(), 60, "sweeps counted")
T.eq(sim:get().moves.flip, 1, "stage weights restored")
local acc = sim:acceptance()
T.eq(acc.attempts.flip, 60 * 2 * select(2, sim:size()), "flip weight 2 for the stage")
T.ok(acc.shift > 0 and acc.shift < 1 and acc.rotate > 0 and acc.flip >= 0, "acceptance ratios")
T.eq(acc.attempts.shift, 60 * N, "shift attempts (N per sweep, drawn among the free vertices)")
local x1 = sim:positions()
for _, i in ipairs(head2:indices()) do
  for k = 1, 3 do if x0[3 * i - 3 + k] ~= x1[3 * i - 3 + k] then error("pinned vertex moved") end end
end
sim:reset_counters()
T.eq(sim:acceptance().attempts.shift, 0, "reset_counters")
T.eq(sim:activity_info().tries, 0, "reset activity counters")
done = sim:run{sweeps = 10, moves = {flip = false, rotate = false}, activity = false}
T.eq(done, 10, "plain stage")
T.eq(sim:acceptance().attempts.flip, 0, "flip off") T.eq(sim:acceptance().attempts.rotate, 0, "rotate off")
T.eq(sim:activity_info().tries, 0, "activity off")
done = sim:run{sweeps = 100, every = 5, sample = function(_, k) if k == 15 then return false end end}
T.eq(done, 15, "sample returning false stops the stage")
T.raises(function() sim:run{} end, "bad argument #1 to 'run' (option 'sweeps' is required)")
T.raises(function() sim:run{sweeps = -1} end, "option 'sweeps' must be in [0,")
T.raises(function() sim:run{sweeps = 1, sweep = 1} end, "unknown option 'sweep'")
T.raises(function() sim:run{sweeps = 1, moves = {flp = 1}} end, "bad argument #1 to 'run' (invalid move 'flp'")
T.raises(function() sim:run{sweeps = 1, every = 1} end, "option 'every' needs 'sample'")
T.raises(function() sim:run{sweeps = 1, sample = print} end, "option 'sample' needs 'every'")
T.raises(function() sim:run{sweeps = 1, every = 0, sample = print} end, "option 'every' must be in [1,")
T.raises(function() sim:run{sweeps = 1, hooks = {{every = 1}}} end, "hook 1: 'fn' must be a function")
T.raises(function() sim:run{sweeps = 1, hooks = {{every = 1, fn = print, x = 1}}} end, "hook 1: unknown option 'x'")
T.raises(function() ico:run{sweeps = 1, activity = true} end, "option 'activity': no activity")
local err = T.raises(function()
  sim:run{sweeps = 10, every = 2, sample = function(_, k) if k == 4 then error("callback failed") end end}
end, "test_api.lua:", "callback failed", "stack traceback:")
T.eq(sim:get().moves.flip, 1, "weights restored after a callback error")
T.raises(function() sim:run{sweeps = 2, every = 1, sample = function(s) s:run{sweeps = 1} end} end,
  "already running a stage")
T.raises(function() sim:run{sweeps = 2, every = 1, sample = function(s) s:close() end} end,
  "cannot close a sim while it runs a stage")
-- the sim is still usable and consistent after callback errors
T.eq(sim:check(), true, "check after errors")
e, ef = sim:energy(), sim:energy_full()
T.near(e.total, ef.total, 1e-9 * math.abs(ef.total), "energy after stages")
-- changing parameters between stages (and inside a callback)
sim:run{sweeps = 4, every = 2, sample = function(s) s:set{eps_ll = 3} end}
T.eq(sim:get().eps_ll, 3, "set in a callback")
T.near(sim:energy().total, sim:energy_full().total, 1e-9 * math.abs(sim:energy_full().total), "energy after set")

-- params / record outside a declared run ------------------------------------------
T.eq(tentacle.run_info(), nil, "no run declared")
T.raises(function() tentacle.record{x = 1} end, "call tentacle.params first")
T.eq(tentacle.mkdir(T.tmp .. "/api/a/b"), true, "mkdir -p")
local okj = tentacle.write_json(T.tmp .. "/api/a/x.json", {b = {1, 2, 3}, a = "q\"", c = true, d = 1.5})
T.eq(okj, true, "write_json")
T.eq(T.read(T.tmp .. "/api/a/x.json"), '{\n  "a": "q\\"",\n  "b": [1, 2, 3],\n  "c": true,\n  "d": 1.5\n}\n', "json text")
local nilv, msg = tentacle.write_json("/nonexistent/dir/x.json", {})
T.eq(nilv, nil, "write_json failure") T.ok(msg:find("/nonexistent/dir/x.json", 1, true), "message names the path")
T.raises(function() tentacle.write_json(T.tmp .. "/api/y.json", {f = print}) end, "cannot encode a function")

-- split sweeps from Lua -------------------------------------------------------------
local sp = tentacle.icosphere{nu = 6, seed = 4}
sp:set_terms{aniso = true, ll = true}
sp:set_vertex(sp:all(), {kappa = 10, kpar = 20, kperp = 30, cperp = 1})
sp:set{eps_ll = 6, threads = 2}
sp:run{sweeps = 20}
local es, efs = sp:energy(), sp:energy_full()
T.near(es.total, efs.total, 1e-9 * math.abs(efs.total), "split sweeps keep the running energy")
T.eq(sp:check(), true, "split sweeps keep the invariants")
T.eq(sp:acceptance().attempts.shift, 20 * 362, "split sweeps make their quotas (N = 362)")
sp:close()

sim:close()
ico:close()
T.done("api")
