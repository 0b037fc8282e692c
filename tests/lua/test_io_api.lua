-- test_io_api.lua: the Lua side of frames, checkpoints and stages that
-- resume: sim:run{start =} keeps the stage's hook schedule, clock hooks,
-- sim:checkpoint / sim:restore continue bit for bit in-process (also from
-- inside a stage with its own move mix), restore refuses a checkpoint of
-- another mesh size and damaged files with the kernel's message, JSON
-- written is read back equal, write_pvd checks its lists.
local tspec = require "tentacle.spec"
local E = require "testenv"
local tentacle = require "tentacle"

describe("io_api", function()
  it("writes frames and checkpoints and resumes stages bit for bit", function()
    local tmp = E.tmp .. "/io_api"
    os.execute("rm -rf '" .. tmp .. "' && mkdir -p '" .. tmp .. "'")

    local function build()
      local s = tentacle.hydra{n = 300, seed = 4}
      s:set_terms{aniso = true, ll = true}
      s:set{eps_ll = 3}
      s:set_vertex(s:all(), {kpar = 5, kperp = 5})
      s:activity{zone = s:tag("cap"), fraction = 0.6}
      return s
    end
    local function digest(s)
      local t = {}
      for _, x in ipairs(s:positions()) do t[#t + 1] = string.pack("d", x) end
      for _, x in ipairs(s:directors()) do t[#t + 1] = string.pack("d", x) end
      for _, x in ipairs(s:values("active")) do t[#t + 1] = x and "1" or "0" end
      t[#t + 1] = string.pack("d", s:energy().total)
      return table.concat(t)
    end

    -- start = k: the hooks see k + 1 .. K and fire on the stage's multiples
    local a = build()
    local seen = {}
    local k, intr = a:run{sweeps = 10, start = 6, every = 2,
      sample = function(_, j) seen[#seen + 1] = j end}
    assert.are.equal(10, k, "position reached") assert.are.equal(false, intr, "not interrupted")
    assert.are.equal("8,10", table.concat(seen, ","), "hook schedule of a continued stage")
    assert.are.equal(4, a:sweeps(), "4 sweeps run")
    assert.error_contains(function() a:run{sweeps = 5, start = 6} end,
      "option 'start' must be in [0, 5], got 6")
    -- a clock hook
    local calls = 0
    a:run{sweeps = 60, hooks = {{seconds = 1e-6, fn = function() calls = calls + 1 end}}}
    assert.is_truthy(calls >= 30, "clock hook called after sweeps: " .. calls)
    assert.error_contains(function() a:run{sweeps = 1, hooks = {{every = 1, seconds = 1, fn = print}}} end,
             "hook 1: give 'every' or 'seconds' (one of them)")
    assert.error_contains(function() a:run{sweeps = 1, hooks = {{seconds = -1, fn = print}}} end,
             "hook 1: 'seconds' must be a number in (0, inf)")

    -- checkpoint / restore: the continuation is exact, the blob comes back
    local s1 = build()
    s1:run{sweeps = 30}
    local ck = tmp .. "/a.tt"
    assert.is_truthy(s1:checkpoint(ck, "position 30\n"), "checkpoint")
    s1:run{sweeps = 40}
    local want = digest(s1)
    local s2 = build()
    assert.are.equal("position 30\n", s2:restore(ck), "blob")
    assert.are.equal(30, s2:sweeps(), "restored sweeps")
    s2:run{sweeps = 40}
    assert.is_truthy(digest(s2) == want, "restored run continues bit for bit")
    assert.are.equal(s1:acceptance().attempts.shift, s2:acceptance().attempts.shift,
      "counters restored")
    -- from inside a stage with its own move mix: the outside weights are saved
    local s3 = build()
    s3:set{moves = {shift = 1, rotate = 1, flip = 1}}
    s3:run{sweeps = 20, moves = {flip = false}, every = 10, sample = function(s, j)
      if j == 10 then assert(s:checkpoint(tmp .. "/b.tt", "in stage")) end
    end}
    local s4 = build()
    assert.are.equal("in stage", s4:restore(tmp .. "/b.tt"), "blob from a stage")
    assert.are.equal(1, s4:get().moves.flip, "the weights outside the stage were saved")
    s4:run{sweeps = 20, start = 10, moves = {flip = false}}
    assert.is_truthy(digest(s4) == digest(s3), "the continued stage ends where the whole one did")
    -- refusals
    local small = tentacle.icosphere{nu = 3}
    local ok, err = small:restore(ck)
    assert.is_truthy(ok == nil and err:find("holds 302 vertices, this sim 92", 1, true),
      tostring(err))
    ok, err = small:restore(tmp .. "/none.tt")
    assert.is_truthy(ok == nil and err:find("cannot open", 1, true), tostring(err))
    local d = tspec.read(ck)
    local f = assert(io.open(tmp .. "/c.tt", "wb")) f:write(d:sub(1, #d // 2)) f:close()
    ok, err = s2:restore(tmp .. "/c.tt")
    assert.is_truthy(ok == nil and err:find("corrupt checkpoint", 1, true), tostring(err))
    assert.is_truthy(digest(s2) == want, "a refused restore changes nothing")
    assert.error_contains(function() s2:run{sweeps = 2, every = 1, sample = function(s) s:restore(ck) end} end,
             "cannot restore a sim while it runs a stage")
    assert.error_contains(function() s2:checkpoint() end, "bad argument #1 to 'checkpoint'")

    -- frames and the collection
    assert.is_truthy(s2:write_vtu(tmp .. "/f.vtu"), "binary frame")
    assert.is_truthy(s2:write_vtu(tmp .. "/g.vtu", {ascii = true}), "ascii frame")
    assert.is_truthy(tspec.read(tmp .. "/g.vtu"):find('format="ascii"', 1, true), "ascii")
    assert.error_contains(function() s2:write_vtu(tmp .. "/h.vtu", {binary = true}) end,
      "unknown option 'binary'")
    ok, err = s2:write_vtu(tmp .. "/no/dir/f.vtu")
    assert.is_truthy(ok == nil and err:find("f.vtu", 1, true), tostring(err))
    assert.is_truthy(tentacle.write_pvd(tmp .. "/r.pvd", {"f.vtu", "g.vtu"}, {0, 10}), "pvd")
    assert.is_truthy(tspec.read(tmp .. "/r.pvd"):find('timestep="10"[^>]*file="g.vtu"'),
      "pvd entry")
    assert.error_contains(function() tentacle.write_pvd(tmp .. "/r.pvd", {"f.vtu"}, {}) end,
      "as many times as files")
    assert.error_contains(function() tentacle.write_pvd(tmp .. "/r.pvd", {1}, {0}) end,
      "file 1 is not a string")

    -- JSON both ways
    local v = {a = 1, b = 2.5, c = {1, 2, 3}, d = {x = "q\"uote\n"}, e = true, f = 1e-300,
               g = -0.1, h = 3.0}
    assert.is_truthy(tentacle.write_json(tmp .. "/v.json", v), "write_json")
    local r = assert(tentacle.read_json(tmp .. "/v.json"))
    assert.are.equal(1, r.a, "integer") assert.are.equal("integer", math.type(r.a), "integer type")
    assert.are.equal(2.5, r.b, "float")
    assert.are.equal(3, r.c[3], "array")
    assert.are.equal("q\"uote\n", r.d.x, "string")
    assert.are.equal(true, r.e, "boolean")
    assert.are.equal(1e-300, r.f, "17 digits")
    assert.are.equal(-0.1, r.g, "negative")
    assert.are.equal("float", math.type(r.h), "3.0 stays a float") assert.are.equal(3.0, r.h, "3.0")
    f = assert(io.open(tmp .. "/bad.json", "w")) f:write('{"a": [1, 2}') f:close()
    ok, err = tentacle.read_json(tmp .. "/bad.json")
    assert.is_truthy(ok == nil and err:find("not valid JSON", 1, true), tostring(err))
    assert.is_truthy(type(tentacle.clock()) == "number" and type(tentacle.isatty()) == "boolean",
      "clock, isatty")

    -- analysis: face charges sum to +2 on a closed surface
    local q, total = s2:charges()
    assert.are.equal(select(3, s2:size()), #q, "a charge per face")
    assert.are.equal(2, total, "total charge")
    local defs, t2 = s2:defects()
    local sum = 0
    for _, x in ipairs(defs) do sum = sum + x.charge end
    assert.are.equal(2, sum, "defects carry the charge") assert.are.equal(2, t2, "defects' total")
    assert.are.equal("table", type(s2:tubes()), "tubes")
    assert.are.equal(nil, small:charges(), "no charges without directors")
    assert.error_contains(function() s2:tubes{c_ref = 0} end, "c_ref must be > 0, got 0")
  end)
end)
