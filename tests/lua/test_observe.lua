-- test_observe.lua: the tentacle observables' Lua side (tentacle.observe,
-- sim:observe, sim:body_axis, sim:clusters) against hand-computed answers:
-- azimuth spacing of constructed angle sets, the defect tracker on a
-- constructed sequence of defect lists, the births before a new tube, and
-- sim:observe against independent Lua computations on the body plan; then
-- a short aster run writes the logs and the summary's observables.
local tspec = require "tentacle.spec"
local E = require "testenv"
local tentacle = require "tentacle"
local observe = require "tentacle.observe"
local hydra = require "tentacle.run"

describe("observe", function()
  it("measures the tentacle observables as computed by hand", function()
    local PI = math.pi
    local function deg(x) return x * PI / 180 end

    -- spacing ------------------------------------------------------------------------
    -- five evenly spaced angles (one given outside [0, 2 pi)): gaps 72 degrees
    local sp = observe.spacing{deg(10), deg(82), deg(154), deg(226), deg(298) - 2 * PI}
    assert.are.equal(5, sp.n, "n")
    for i = 1, 5 do assert.near(deg(72), sp.gaps[i], 1e-12, "even gap " .. i) end
    assert.near(deg(72), sp.mean, 1e-15, "mean gap")
    assert.near(0, sp.sd, 1e-12, "sd") assert.near(1, sp.evenness, 1e-12, "evenness")
    assert.near(1, sp.order, 1e-12, "order")
    -- four at one angle: gaps 0, 0, 0, 360; evenness 0 (order is blind to it: 1)
    sp = observe.spacing{1, 1, 1, 1}
    assert.near(2 * PI, sp.gaps[4], 1e-12, "one angle: the full gap last")
    assert.near(0, sp.gaps[1], 1e-12, "one angle: zero gaps")
    assert.near(0, sp.evenness, 1e-12, "one angle: evenness")
    assert.near(1, sp.order, 1e-12, "one angle: order")
    assert.near(math.sqrt(3 * (PI / 2) ^ 2 + (3 * PI / 2) ^ 2) / 2, sp.sd, 1e-12, "one angle: sd")
    -- 0 and 90 degrees: gaps 90, 270, mean 180, sd 90, evenness 1 - 180/360, order 0
    sp = observe.spacing{0, deg(90)}
    assert.near(deg(90), sp.gaps[1], 1e-12, "gap 90")
    assert.near(deg(270), sp.gaps[2], 1e-12, "gap 270")
    assert.near(deg(90), sp.sd, 1e-12, "sd 90") assert.near(0.5, sp.cv, 1e-12, "cv")
    assert.near(0.5, sp.evenness, 1e-12, "evenness 0.5") assert.near(0, sp.order, 1e-12, "order 0")
    assert.are.equal(nil, observe.spacing{}, "no angle")
    sp = observe.spacing{3}
    assert.is_truthy(sp.n == 1 and sp.sd == 0 and sp.evenness == 1, "one tube")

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
    assert.are.equal("present:present:-0.5 present:present:1", kinds(ev), "first step")
    local idA, idB = tr.current[1].id, tr.current[2].id
    assert.is_truthy(idA ~= idB, "distinct ids")
    -- 2: both move less than match: no event, ids kept (listed in another order)
    ev = tr:step(200, {D(-0.5, 10, 1), D(1, 0.5, 0)})
    assert.are.equal(0, #ev, "moves within match are no event")
    assert.are.equal(idB, tr.current[1].id, "B keeps its id")
    assert.are.equal(idA, tr.current[2].id, "A keeps its id")
    -- 3: a -1/2, +1, -1/2 triplet appears 10 a0 from both: one nucleate event
    ev = tr:step(300, {D(-0.5, 10, 1), D(1, 0.5, 0), D(-0.5, 19, 0), D(1, 20, 1), D(-0.5, 21, 0)})
    assert.are.equal("nucleate:born:-0.5 nucleate:born:-0.5 nucleate:born:1", kinds(ev),
      "triplet nucleates")
    assert.is_truthy(ev[1].group == ev[2].group and ev[2].group == ev[3].group, "one group")
    -- 4: the +1 splits into two +1/2 (neither within match of a +1)
    ev = tr:step(400, {D(-0.5, 10, 1), D(1, 0.5, 0), D(-0.5, 19, 0), D(0.5, 20, 3),
                       D(0.5, 20, -1), D(-0.5, 21, 0)})
    assert.are.equal("split:born:0.5 split:born:0.5 split:died:1", kinds(ev), "+1 splits")
    -- 5: a +1/2 and a -1/2 1.4 a0 apart annihilate; the far -1/2 B vanishes alone
    ev = tr:step(500, {D(1, 0.5, 0), D(0.5, 20, 3), D(-0.5, 21, 0)})
    assert.are.equal("annihilate:died:-0.5 annihilate:died:0.5 vanish:died:-0.5", kinds(ev),
      "annihilation")
    -- 6: A moves 3.5 a0 (beyond match, within group): jump, a new id
    ev = tr:step(600, {D(1, 0.5, 3.5), D(0.5, 20, 3), D(-0.5, 21, 0)})
    assert.are.equal("jump:born:1 jump:died:1", kinds(ev), "jump")
    assert.is_truthy(tr.current[1].id ~= idA, "a jump gets a new id")
    -- 7: a +1/2 appears far from the rest; 8: it turns into a +1 (the other +1/2
    -- came from beyond the group distance); 9, 10: two +1/2 appear, then merge
    ev = tr:step(700, {D(1, 0.5, 3.5), D(0.5, 20, 3), D(-0.5, 21, 0), D(0.5, 40, 0)})
    assert.are.equal("appear:born:0.5", kinds(ev), "appear")
    ev = tr:step(800, {D(1, 0.5, 3.5), D(-0.5, 21, 0), D(1, 40, 1.5), D(0.5, 20, 3)})
    assert.are.equal("change:born:1 change:died:0.5", kinds(ev), "charge not kept locally: change")
    ev = tr:step(900, {D(1, 0.5, 3.5), D(-0.5, 21, 0), D(1, 40, 1.5), D(0.5, 20, 3), D(0.5, 45, 0),
                       D(0.5, 46, 0)})
    assert.are.equal("appear:born:0.5 appear:born:0.5", kinds(ev), "two +1/2 (net +1) appear")
    ev = tr:step(1000,
      {D(1, 0.5, 3.5), D(-0.5, 21, 0), D(1, 40, 1.5), D(0.5, 20, 3), D(1, 45.5, 0)})
    assert.are.equal("merge:born:1 merge:died:0.5 merge:died:0.5", kinds(ev), "two +1/2 merge")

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
    assert.are.equal(1, #trows, "one new tube")
    assert.are.equal("tube_new", trows[1].event, "tube_new")
    add(trows)
    assert.are.equal(0, #tt:step(1500, {{base = {5.5, 0, 10}}}), "the tube keeps its id")
    local lost = tt:step(1600, {})
    assert.are.equal("tube_lost", lost[1] and lost[1].event, "tube_lost")
    local back = tt:step(2600, {{base = {6, 0, 10}}})
    assert.is_truthy(#back == 1 and back[1].event == "tube_back" and back[1].id == trows[1].id,
      "back within tube_memory (1000 sweeps): the same id")
    tt:step(2700, {})
    local again = tt:step(3800, {{base = {6, 0, 10}}})
    assert.is_truthy(#again == 1 and again[1].event == "tube_new" and again[1].id ~= trows[1].id,
      "back after 1100 sweeps: a new tube")
    local tb = observe.tube_births(rows, 1100, 6)
    assert.are.equal(1, #tb, "one tube birth")
    assert.are.equal(3, #tb[1].births,
      "the triplet's three births (the far one and the present one left out)")
    assert.is_truthy(tb[1].triplet and tb[1].positive == 1 and tb[1].negative == -1, "triplet")
    assert.are.equal(0, #observe.tube_births(rows, 1000, 6)[1].births,
      "window: 1100 sweeps before, none")
    assert.are.equal(4, #observe.tube_births(rows, 1100, 10)[1].births,
      "near: 10 a0 takes the far one too")
    assert.is_truthy(not observe.tube_births(rows, 1100, 10)[1].triplet, "four births: no triplet")

    -- sim:observe against independent computations on the body plan ----------------
    local sim = tentacle.hydra{n = 800, seed = 3}
    local Z = sim:info()
    sim:set_terms{aniso = true, ll = true}
    sim:set_directors(sim:tag("cap", "apex"), "random")
    local head = sim:head{apex = Z.apex, pattern = "aster"}
    sim:activity{zone = sim:tag("cap") - head, fraction = 0.4, initial = 60}
    local origin, axis = sim:body_axis(sim:tag("foot"))
    assert.near(1, axis[3], 1e-12, "foot axis +z on the built body")
    assert.near(0, origin[1], 1e-9, "foot origin on the axis")
    sim:run{sweeps = 30, activity = true}
    axis = select(2, sim:body_axis(sim:tag("foot")))
    assert.near(1, axis[3], 1e-2, "foot axis near +z after 30 sweeps")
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
    assert.are.equal(sum, r.apex_charge, "apex charge = the Lua face sum")
    assert.are.equal(nf, r.apex_faces, "apex faces")
    assert.is_truthy(nf > 10, "the apex ball holds faces")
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
    assert.are.equal(#sizes, #r.clusters, "cluster count")
    assert.is_truthy(#sizes > 1, "several clusters")
    for i = 1, #sizes do assert.are.equal(sizes[i], r.clusters[i], "cluster size " .. i) end
    assert.are.equal(#sizes, #sim:clusters(), "sim:clusters()")
    assert.are.equal(sim:size(), sim:clusters(sim:all())[1], "one cluster of everything")
    -- the defects are the charged ones of sim:defects
    local all = sim:defects()
    local charged = 0
    for _, d in ipairs(all) do if d.charge ~= 0 then charged = charged + 1 end end
    assert.are.equal(charged, #r.defects, "charged defects")
    assert.error_contains(function() sim:observe{axis = {0, 0, 0}} end,
      "option 'axis' must be nonzero")
    assert.error_contains(function() sim:observe{apex = 0} end, "option 'apex' must be in [1,")
    assert.error_contains(function() sim:observe{centre = {1, 2}} end,
      "option 'centre' must be a table of 3")
    assert.error_contains(function() sim:observe{bogus = 1} end, "unknown option 'bogus'")
    local o2, m2 = sim:body_axis(sim:all())
    assert.is_truthy(o2 == nil and m2:find("cancel"), "a closed surface has no axis")
    sim:close()

    -- a run writes the logs, the columns and the summary ------------------------------
    local out = E.tmp .. "/observe-run"
    os.execute("rm -rf '" .. out .. "'")
    local rc, text = tspec.sh(tspec.host .. " run " .. E.src .. "/protocols/aster.lua n=600 sweeps=400 " ..
                          "equilibrate=0 sample_every=50 frame_every=0 quiet=1 out=" .. out)
    assert.are.equal(0, rc, "aster run\n" .. text)
    local series = hydra.read_series(out .. "/series.csv")
    assert.are.equal(8, #series, "series rows")
    for _, c in ipairs(observe.COLUMNS) do assert.is_truthy(series[1][c] ~= nil, "column " .. c) end
    assert.is_truthy(type(series[1].apex_charge) == "number" and type(series[1].clusters) == "number",
      "apex charge and clusters sampled")
    local events = hydra.read_series(out .. "/events.csv")
    assert.is_truthy(#events > 0 and events[1].event == "present",
      "events.csv starts with the present defects")
    local defects = hydra.read_series(out .. "/defects.csv")
    local first = 0
    for _, d in ipairs(defects) do if d.sweep == 50 then first = first + 1 end end
    assert.are.equal(series[1].defects, first,
      "defects.csv lists the first sample's charged defects")
    local sm = tentacle.read_json(out .. "/summary.json")
    assert.is_truthy(sm.observables and sm.observables.frame and sm.observables.apex_charge ~= nil,
      "summary observables")
    assert.near(1, sm.observables.frame.axis[3], 1e-3, "summary frame axis")
    local na, plus, asum = 0, 0, 0
    for _, row in ipairs(series) do
      na, asum = na + 1, asum + row.apex_charge
      if row.apex_charge == 1 then plus = plus + 1 end
    end
    assert.near(asum / na, sm.observables.apex_charge_mean, 1e-12,
      "apex charge mean over the series")
    assert.near(plus / na, sm.observables.apex_plus_one, 1e-12, "fraction of samples at +1")
  end)
end)
