-- test_observe.lua: the tentacle observables' Lua side (protocols/observe.lua,
-- sim:observe, sim:body_axis, sim:clusters) against hand-computed answers:
-- azimuth spacing of constructed angle sets, the defect tracker on a
-- constructed sequence of defect lists, the births before a new tube, and
-- sim:observe against independent Lua computations on the body plan; then
-- a short aster run writes the logs and the summary's observables.
local T = require "check"
local tentacle = require "tentacle"
local observe = require "tentacle.observe"
local hydra = require "tentacle.run"

local PI = math.pi
local function deg(x) return x * PI / 180 end

-- spacing ------------------------------------------------------------------------
-- five evenly spaced angles (one given outside [0, 2 pi)): gaps 72 degrees
local sp = observe.spacing{deg(10), deg(82), deg(154), deg(226), deg(298) - 2 * PI}
T.eq(sp.n, 5, "n")
for i = 1, 5 do T.near(sp.gaps[i], deg(72), 1e-12, "even gap " .. i) end
T.near(sp.mean, deg(72), 1e-15, "mean gap")
T.near(sp.sd, 0, 1e-12, "sd") T.near(sp.evenness, 1, 1e-12, "evenness")
T.near(sp.order, 1, 1e-12, "order")
-- four at one angle: gaps 0, 0, 0, 360; evenness 0 (order is blind to it: 1)
sp = observe.spacing{1, 1, 1, 1}
T.near(sp.gaps[4], 2 * PI, 1e-12, "one angle: the full gap last")
T.near(sp.gaps[1], 0, 1e-12, "one angle: zero gaps")
T.near(sp.evenness, 0, 1e-12, "one angle: evenness") T.near(sp.order, 1, 1e-12, "one angle: order")
T.near(sp.sd, math.sqrt(3 * (PI / 2) ^ 2 + (3 * PI / 2) ^ 2) / 2, 1e-12, "one angle: sd")
-- 0 and 90 degrees: gaps 90, 270, mean 180, sd 90, evenness 1 - 180/360, order 0
sp = observe.spacing{0, deg(90)}
T.near(sp.gaps[1], deg(90), 1e-12, "gap 90") T.near(sp.gaps[2], deg(270), 1e-12, "gap 270")
T.near(sp.sd, deg(90), 1e-12, "sd 90") T.near(sp.cv, 0.5, 1e-12, "cv")
T.near(sp.evenness, 0.5, 1e-12, "evenness 0.5") T.near(sp.order, 0, 1e-12, "order 0")
T.eq(observe.spacing{}, nil, "no angle")
sp = observe.spacing{3}
T.ok(sp.n == 1 and sp.sd == 0 and sp.evenness == 1, "one tube")

-- the defect tracker on a constructed sequence ----------------------------------
local function D(q, x, y, z) return {charge = q, x = {x, y, z or 0}} end
local tr = observe.tracker{match = 3, group = 4}
local function kinds(rows)
  local k = {}
  for _, r in ipairs(rows) do k[#k + 1] = r.event .. ":" .. r.role .. ":" .. r.charge end
  table.sort(k)
  return table.concat(k, " ")
end
-- 1: A (+1) and B (-1/2) present
local ev = tr:step(100, {D(1, 0, 0), D(-0.5, 10, 0)})
T.eq(kinds(ev), "present:present:-0.5 present:present:1", "first step")
local idA, idB = tr.current[1].id, tr.current[2].id
T.ok(idA ~= idB, "distinct ids")
-- 2: both move less than match: no event, ids kept (listed in another order)
ev = tr:step(200, {D(-0.5, 10, 1), D(1, 0.5, 0)})
T.eq(#ev, 0, "moves within match are no event")
T.eq(tr.current[1].id, idB, "B keeps its id") T.eq(tr.current[2].id, idA, "A keeps its id")
-- 3: a -1/2, +1, -1/2 triplet appears 10 a0 from both: one nucleate event
ev = tr:step(300, {D(-0.5, 10, 1), D(1, 0.5, 0), D(-0.5, 19, 0), D(1, 20, 1), D(-0.5, 21, 0)})
T.eq(kinds(ev), "nucleate:born:-0.5 nucleate:born:-0.5 nucleate:born:1", "triplet nucleates")
T.ok(ev[1].group == ev[2].group and ev[2].group == ev[3].group, "one group")
-- 4: the +1 splits into two +1/2 (neither within match of a +1)
ev = tr:step(400, {D(-0.5, 10, 1), D(1, 0.5, 0), D(-0.5, 19, 0), D(0.5, 20, 3),
                   D(0.5, 20, -1), D(-0.5, 21, 0)})
T.eq(kinds(ev), "split:born:0.5 split:born:0.5 split:died:1", "+1 splits")
-- 5: a +1/2 and a -1/2 1.4 a0 apart annihilate; the far -1/2 B vanishes alone
ev = tr:step(500, {D(1, 0.5, 0), D(0.5, 20, 3), D(-0.5, 21, 0)})
T.eq(kinds(ev), "annihilate:died:-0.5 annihilate:died:0.5 vanish:died:-0.5", "annihilation")
-- 6: A moves 3.5 a0 (beyond match, within group): jump, a new id
ev = tr:step(600, {D(1, 0.5, 3.5), D(0.5, 20, 3), D(-0.5, 21, 0)})
T.eq(kinds(ev), "jump:born:1 jump:died:1", "jump")
T.ok(tr.current[1].id ~= idA, "a jump gets a new id")
-- 7: a +1/2 appears far from the rest; 8: it turns into a +1 (the other +1/2
-- came from beyond the group distance); 9, 10: two +1/2 appear, then merge
ev = tr:step(700, {D(1, 0.5, 3.5), D(0.5, 20, 3), D(-0.5, 21, 0), D(0.5, 40, 0)})
T.eq(kinds(ev), "appear:born:0.5", "appear")
ev = tr:step(800, {D(1, 0.5, 3.5), D(-0.5, 21, 0), D(1, 40, 1.5), D(0.5, 20, 3)})
T.eq(kinds(ev), "change:born:1 change:died:0.5", "charge not kept locally: change")
ev = tr:step(900, {D(1, 0.5, 3.5), D(-0.5, 21, 0), D(1, 40, 1.5), D(0.5, 20, 3), D(0.5, 45, 0),
                   D(0.5, 46, 0)})
T.eq(kinds(ev), "appear:born:0.5 appear:born:0.5", "two +1/2 (net +1) appear")
ev = tr:step(1000, {D(1, 0.5, 3.5), D(-0.5, 21, 0), D(1, 40, 1.5), D(0.5, 20, 3), D(1, 45.5, 0)})
T.eq(kinds(ev), "merge:born:1 merge:died:0.5 merge:died:0.5", "two +1/2 merge")

-- births near a new tube ---------------------------------------------------------
local rows = {}
local function add(list) for _, r in ipairs(list) do rows[#rows + 1] = r end end
local tr2 = observe.tracker{}
local tt = observe.tube_tracker{match = 4, memory = 1000}
add(tr2:step(100, {D(1, 0, 0, 0)}))
add(tt:step(100, {}, tr2.next_group))
-- at 300 the triplet 1 a0 from the tube's base, and a -1/2 8 a0 from it
add(tr2:step(300, {D(1, 0, 0, 0), D(-0.5, 5, 0, 2), D(-0.5, 4, 0, 10), D(1, 5, 0, 11),
                   D(-0.5, 6, 0, 10)}))
add(tr2:step(1400, {D(1, 0, 0, 0), D(-0.5, 5, 0, 2), D(-0.5, 4, 0, 10), D(1, 5, 0, 12),
                    D(-0.5, 6, 0, 10)}))
local tubes = {{base = {5, 0, 10}, region_charge = 0}}
local trows = tt:step(1400, tubes, tr2.next_group)
T.eq(#trows, 1, "one new tube") T.eq(trows[1].event, "tube_new", "tube_new")
add(trows)
T.eq(#tt:step(1500, {{base = {5.5, 0, 10}}}), 0, "the tube keeps its id")
local lost = tt:step(1600, {})
T.eq(lost[1] and lost[1].event, "tube_lost", "tube_lost")
local back = tt:step(2600, {{base = {6, 0, 10}}})
T.ok(#back == 1 and back[1].event == "tube_back" and back[1].id == trows[1].id,
     "back within tube_memory (1000 sweeps): the same id")
tt:step(2700, {})
local again = tt:step(3800, {{base = {6, 0, 10}}})
T.ok(#again == 1 and again[1].event == "tube_new" and again[1].id ~= trows[1].id,
     "back after 1100 sweeps: a new tube")
local tb = observe.tube_births(rows, 1100, 6)
T.eq(#tb, 1, "one tube birth")
T.eq(#tb[1].births, 3, "the triplet's three births (the far one and the present one left out)")
T.ok(tb[1].triplet and tb[1].positive == 1 and tb[1].negative == -1, "triplet")
T.eq(#observe.tube_births(rows, 1000, 6)[1].births, 0, "window: 1100 sweeps before, none")
T.eq(#observe.tube_births(rows, 1100, 10)[1].births, 4, "near: 10 a0 takes the far one too")
T.ok(not observe.tube_births(rows, 1100, 10)[1].triplet, "four births: no triplet")

-- sim:observe against independent computations on the body plan ----------------
local sim = tentacle.hydra{n = 800, seed = 3}
local Z = sim:info()
sim:set_terms{aniso = true, ll = true}
sim:set_directors(sim:tag("cap", "apex"), "random")
local head = sim:head{apex = Z.apex, pattern = "aster"}
sim:activity{zone = sim:tag("cap") - head, fraction = 0.4, initial = 60}
local origin, axis = sim:body_axis(sim:tag("foot"))
T.near(axis[3], 1, 1e-12, "foot axis +z on the built body")
T.near(origin[1], 0, 1e-9, "foot origin on the axis")
sim:run{sweeps = 30, activity = true}
axis = select(2, sim:body_axis(sim:tag("foot")))
T.near(axis[3], 1, 1e-2, "foot axis near +z after 30 sweeps")
local r = sim:observe{apex = Z.apex, apex_reach = 3.5, axis = axis, centre = {0, 0, Z.z_cap}}
-- the apex charge: faces within 3.5 a0 of the apex, from sim:charges and positions
local q = sim:charges()
local x, f = sim:positions(), sim:faces()
local ax, ay, az = x[3 * Z.apex - 2], x[3 * Z.apex - 1], x[3 * Z.apex]
local sum, nf = 0, 0
for k = 1, #q do
  local cx, cy, cz = 0, 0, 0
  for c = 0, 2 do
    local v = f[3 * k - 2 + c]
    cx, cy, cz = cx + x[3 * v - 2] / 3, cy + x[3 * v - 1] / 3, cz + x[3 * v] / 3
  end
  if (cx - ax) ^ 2 + (cy - ay) ^ 2 + (cz - az) ^ 2 <= 3.5 ^ 2 then sum, nf = sum + q[k], nf + 1 end
end
T.eq(r.apex_charge, sum, "apex charge = the Lua face sum") T.eq(r.apex_faces, nf, "apex faces")
T.ok(nf > 10, "the apex ball holds faces")
-- the active clusters: breadth-first over sim:neighbours in Lua
local on = {}
for _, v in ipairs(sim:active():indices()) do on[v] = true end
local seen, sizes = {}, {}
for v in pairs(on) do
  if not seen[v] then
    local queue, n = {v}, 0
    seen[v] = true
    while #queue > 0 do
      local u = table.remove(queue)
      n = n + 1
      for _, w in ipairs(sim:neighbours(u)) do
        if on[w] and not seen[w] then seen[w] = true queue[#queue + 1] = w end
      end
    end
    sizes[#sizes + 1] = n
  end
end
table.sort(sizes, function(a, b) return a > b end)
T.eq(#r.clusters, #sizes, "cluster count") T.ok(#sizes > 1, "several clusters")
for i = 1, #sizes do T.eq(r.clusters[i], sizes[i], "cluster size " .. i) end
T.eq(#sim:clusters(), #sizes, "sim:clusters()")
T.eq(sim:clusters(sim:all())[1], sim:size(), "one cluster of everything")
-- the defects are the charged ones of sim:defects
local all = sim:defects()
local charged = 0
for _, d in ipairs(all) do if d.charge ~= 0 then charged = charged + 1 end end
T.eq(#r.defects, charged, "charged defects")
T.raises(function() sim:observe{axis = {0, 0, 0}} end, "option 'axis' must be nonzero")
T.raises(function() sim:observe{apex = 0} end, "option 'apex' must be in [1,")
T.raises(function() sim:observe{centre = {1, 2}} end, "option 'centre' must be a table of 3")
T.raises(function() sim:observe{bogus = 1} end, "unknown option 'bogus'")
local o2, m2 = sim:body_axis(sim:all())
T.ok(o2 == nil and m2:find("cancel"), "a closed surface has no axis")
sim:close()

-- a run writes the logs, the columns and the summary ------------------------------
local out = T.tmp .. "/observe-run"
os.execute("rm -rf '" .. out .. "'")
local rc, text = T.sh(T.host .. " run " .. T.src .. "/protocols/aster.lua n=600 sweeps=400 " ..
                      "equilibrate=0 sample_every=50 frame_every=0 quiet=1 out=" .. out)
T.eq(rc, 0, "aster run\n" .. text)
local series = hydra.read_series(out .. "/series.csv")
T.eq(#series, 8, "series rows")
for _, c in ipairs(observe.COLUMNS) do T.ok(series[1][c] ~= nil, "column " .. c) end
T.ok(type(series[1].apex_charge) == "number" and type(series[1].clusters) == "number",
     "apex charge and clusters sampled")
local events = hydra.read_series(out .. "/events.csv")
T.ok(#events > 0 and events[1].event == "present", "events.csv starts with the present defects")
local defects = hydra.read_series(out .. "/defects.csv")
local first = 0
for _, d in ipairs(defects) do if d.sweep == 50 then first = first + 1 end end
T.eq(first, series[1].defects, "defects.csv lists the first sample's charged defects")
local sm = tentacle.read_json(out .. "/summary.json")
T.ok(sm.observables and sm.observables.frame and sm.observables.apex_charge ~= nil,
     "summary observables")
T.near(sm.observables.frame.axis[3], 1, 1e-3, "summary frame axis")
local na, plus, asum = 0, 0, 0
for _, row in ipairs(series) do
  na, asum = na + 1, asum + row.apex_charge
  if row.apex_charge == 1 then plus = plus + 1 end
end
T.near(sm.observables.apex_charge_mean, asum / na, 1e-12, "apex charge mean over the series")
T.near(sm.observables.apex_plus_one, plus / na, 1e-12, "fraction of samples at +1")
T.done("observe")
