-- test_reliability.lua: regression cases of issue 16 (defects that once
-- crashed the process or lost output); each case is the smallest input
-- that showed the defect
local tspec = require "tentacle.spec"
local E = require "testenv"
local tentacle = require "tentacle"

describe("reliability", function()
  it("no longer shows the issue 16 defects (crashes, lost output)", function()
    -- 1. sim:curvatures() takes no argument (any argument once crashed it or
    -- was written into)
    local s = tentacle.icosphere{nu = 3}
    for _, a in ipairs{"x", {}, 1, {H = {}, K = {}, c1 = {}, c2 = {}}, false} do
      assert.error_contains(function() s:curvatures(a) end,
               "bad argument #1 to 'curvatures' (no argument expected, got " .. type(a) .. ")")
    end
    local c = s:curvatures()
    for _, k in ipairs{"H", "K", "c1", "c2"} do assert.are.equal(92, #c[k], "curvatures " .. k) end
    -- a sphere of radius r: H = c1 = c2 = 1/r up to the mesh (nu = 3, 92
    -- vertices: the vertex shape operator is off by up to 13 % at the twelve
    -- 5-valent vertices, so 20 % bounds every vertex)
    local r = s:info().radius
    for v = 1, 92 do
      assert.near(1, c.H[v] * r, 0.2, "H of vertex " .. v)
      assert.near(1, c.c1[v] * r, 0.2, "c1 of vertex " .. v)
    end

    -- 2. a callback of where / set_directors cannot close, restore or run the
    -- sim it iterates (a use after free once), and the guard clears again
    -- after the call, also when the callback raises
    s:set_terms{aniso = true}
    local all = s:where(function() return true end)
    local ck = E.tmp .. "/rel_ck.tt"
    assert.is_truthy(s:checkpoint(ck), "checkpoint")
    local function inside(what, f)
      assert.error_contains(function() s:where(function(i) if i == 2 then f() end return true end) end, what)
      assert.error_contains(function()
        s:set_directors(all, function(i) if i == 2 then f() end return 1, 0, 0 end)
      end, what)
    end
    inside("cannot close a sim inside a callback of its where or set_directors",
      function() s:close() end)
    inside("restore: not allowed inside a callback", function() s:restore(ck) end)
    inside("run: not allowed inside a callback", function() s:run{sweeps = 1} end)
    inside("set_terms: not allowed inside a callback", function() s:set_terms{} end)
    assert.error_contains(function() s:where(function() error("boom") end) end, "boom")
    assert.are.equal(92, s:size(), "the sim survives its callbacks")
    assert.are.equal(3, s:where(function(i) return i <= 3 end):count(),
      "where after the guarded calls")
    assert.are.equal(2, s:run{sweeps = 2}, "run after the guarded calls")
    assert.is_truthy(s:restore(ck) ~= nil, "restore after the guarded calls")
    -- a stage callback may use where, whose callback still cannot close
    assert.error_contains(function()
      s:run{sweeps = 2, every = 1, sample = function(sim)
        sim:where(function() sim:close() return true end)
      end}
    end, "cannot close a sim")
    s:close()
    assert.are.equal("tentacle.Sim (closed)", tostring(s), "closed after all")

    -- 3. JSON: any depth up to the documented 64 levels round-trips, deeper
    -- ones and cycles raise a clear error and leave the old file untouched
    local path = E.tmp .. "/rel.json"
    local function nest(d, array)
      local o = {}
      local t = o
      for _ = 2, d do
        local n = {}
        if array then t[1] = n else t.x = n end
        t = n
      end
      t.leaf = d
      return o
    end
    local function depth(v, array)
      local d = 0
      while type(v) == "table" do d = d + 1 v = array and v[1] or v.x or v.leaf end
      return d
    end
    for _, d in ipairs{12, 15, 20, 25, 64} do
      for _, array in ipairs{false, true} do
        assert.is_truthy(tentacle.write_json(path, nest(d, array)), "write_json depth " .. d)
        assert.are.equal(d, depth(tentacle.read_json(path), array), "read back depth " .. d)
      end
    end
    for _, d in ipairs{65, 200, 100000} do
      assert.error_contains(function() tentacle.write_json(path, nest(d)) end,
               "json: tables nested too deeply (at most 64 levels)")
    end
    local cyc = {a = {1, 2}}
    cyc.a[3] = cyc
    assert.error_contains(function() tentacle.write_json(path, cyc) end,
      "json: a table contains itself")
    assert.error_contains(function() tentacle.write_json(path, {f = print}) end,
      "cannot encode a function value")
    assert.are.equal(64, depth(tentacle.read_json(path), true), "the old file is untouched")
    assert.are.equal(nil, tspec.read(path .. ".tmp"), "no temporary file left")
    local shared = {1, 2}
    assert.is_truthy(tentacle.write_json(path, {a = shared, b = shared}),
      "a shared table is no cycle")

    -- tentacle.record of a bad value raises and leaves the record as it was
    local script = E.tmp .. "/rel_record.lua"
    local f = io.open(script, "w")
    f:write([[
local tentacle = require "tentacle"
local P = tentacle.params{{"k", "integer", 1, "1", "a parameter"}}
tentacle.record{good = 1}
local cyc = {} cyc[1] = cyc
local ok, err = pcall(tentacle.record, {good = 2, bad = cyc})
assert(not ok and err:find("contains itself"), err)
local deep = {} local t = deep for _ = 1, 100 do t.x = {} t = t.x end
ok, err = pcall(tentacle.record, {deep = deep})
assert(not ok and err:find("nested too deeply"), err)
tentacle.record{later = 3}
]])
    f:close()
    local rc, out = tspec.sh(tspec.host .. " run " .. script .. " overwrite=1 out=" .. E.tmp .. "/rel_record")
    assert.are.equal(0, rc, "record script\n" .. out)
    local rec = tentacle.read_json(E.tmp .. "/rel_record/params.json")
    assert.is_truthy(rec and rec.derived, "params.json readable")
    assert.are.equal(1, rec.derived.good, "the failed record left 'good' as it was")
    assert.are.equal(nil, rec.derived.bad, "nor added 'bad'")
    assert.are.equal(3, rec.derived.later, "a later record works")

    -- found by the API fuzzer (tests/fuzz/api.lua seed=2 calls=1500 under
    -- ASan): a directory as a checkpoint or frame path was read as a file of
    -- 2^63 bytes (an abort under ASan, "out of memory" otherwise)
    local sd = tentacle.icosphere{nu = 2}
    local rv, msg = sd:restore(E.tmp)
    assert.is_truthy(rv == nil and msg:find("not a regular file (a directory)", 1, true),
      tostring(msg))
    rv, msg = tentacle.render_vtu(E.tmp, E.tmp .. "/x.png")
    assert.is_truthy(rv == nil and msg:find("not a regular file (a directory)", 1, true),
      tostring(msg))
    rv, msg = sd:restore("/dev/null")
    assert.is_truthy(rv == nil and msg:find("not a regular file", 1, true), tostring(msg))
    sd:close()

    -- issue 16, 7: render's min= or max= alone applies (once ignored unless
    -- both were given): min alone is min with max = the data's maximum
    local sr = tentacle.icosphere{nu = 3}
    local Hmax = -math.huge
    for _, h in ipairs(sr:curvatures().H) do Hmax = math.max(Hmax, h) end
    local function png(o)
      local pth = E.tmp .. "/rel_render.png"
      assert.is_truthy(sr:render(pth, o), "render")
      return tspec.read(pth)
    end
    local base = png{color = "H", width = 64, height = 64}
    local lo_only = png{color = "H", width = 64, height = 64, min = -1}
    assert.is_truthy(lo_only ~= base, "min alone changes the picture")
    assert.is_truthy(lo_only == png{color = "H", width = 64, height = 64, min = -1, max = Hmax},
      "min alone = min with the data's max")
    assert.is_truthy(png{color = "H", width = 64, height = 64, max = 5} ~= base,
      "max alone changes the picture")
    assert.error_contains(function() sr:render(E.tmp .. "/x.png", {color = "H", min = 2, max = 1}) end,
             "option 'min' (2) must be below 'max' (1)")
    sr:close()
  end)
end)
