-- test_io_api.lua: the Lua side of frames, checkpoints and stages that
-- resume: sim:run{start =} keeps the stage's hook schedule, clock hooks,
-- sim:checkpoint / sim:restore continue bit for bit in-process (also from
-- inside a stage with its own move mix), restore refuses a checkpoint of
-- another mesh size and damaged files with the kernel's message, JSON
-- written is read back equal, write_pvd checks its lists.
local T = require "check"
local tentacle = require "tentacle"
local tmp = T.tmp .. "/io_api"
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
local k, intr = a:run{sweeps = 10, start = 6, every = 2, sample = function(_, j) seen[#seen + 1] = j end}
T.eq(k, 10, "position reached") T.eq(intr, false, "not interrupted")
T.eq(table.concat(seen, ","), "8,10", "hook schedule of a continued stage")
T.eq(a:sweeps(), 4, "4 sweeps run")
T.raises(function() a:run{sweeps = 5, start = 6} end, "option 'start' must be in [0, 5], got 6")
-- a clock hook
local calls = 0
a:run{sweeps = 60, hooks = {{seconds = 1e-6, fn = function() calls = calls + 1 end}}}
T.ok(calls >= 30, "clock hook called after sweeps: " .. calls)
T.raises(function() a:run{sweeps = 1, hooks = {{every = 1, seconds = 1, fn = print}}} end,
         "hook 1: give 'every' or 'seconds' (one of them)")
T.raises(function() a:run{sweeps = 1, hooks = {{seconds = -1, fn = print}}} end,
         "hook 1: 'seconds' must be a number in (0, inf)")

-- checkpoint / restore: the continuation is exact, the blob comes back
local s1 = build()
s1:run{sweeps = 30}
local ck = tmp .. "/a.tt"
T.ok(s1:checkpoint(ck, "position 30\n"), "checkpoint")
s1:run{sweeps = 40}
local want = digest(s1)
local s2 = build()
T.eq(s2:restore(ck), "position 30\n", "blob")
T.eq(s2:sweeps(), 30, "restored sweeps")
s2:run{sweeps = 40}
T.ok(digest(s2) == want, "restored run continues bit for bit")
T.eq(s2:acceptance().attempts.shift, s1:acceptance().attempts.shift, "counters restored")
-- from inside a stage with its own move mix: the outside weights are saved
local s3 = build()
s3:set{moves = {shift = 1, rotate = 1, flip = 1}}
s3:run{sweeps = 20, moves = {flip = false}, every = 10, sample = function(s, j)
  if j == 10 then assert(s:checkpoint(tmp .. "/b.tt", "in stage")) end
end}
local s4 = build()
T.eq(s4:restore(tmp .. "/b.tt"), "in stage", "blob from a stage")
T.eq(s4:get().moves.flip, 1, "the weights outside the stage were saved")
s4:run{sweeps = 20, start = 10, moves = {flip = false}}
T.ok(digest(s4) == digest(s3), "the continued stage ends where the whole one did")
-- refusals
local small = tentacle.icosphere{nu = 3}
local ok, err = small:restore(ck)
T.ok(ok == nil and err:find("holds 302 vertices, this sim 92", 1, true), tostring(err))
ok, err = small:restore(tmp .. "/none.tt")
T.ok(ok == nil and err:find("cannot open", 1, true), tostring(err))
local d = T.read(ck)
local f = assert(io.open(tmp .. "/c.tt", "wb")) f:write(d:sub(1, #d // 2)) f:close()
ok, err = s2:restore(tmp .. "/c.tt")
T.ok(ok == nil and err:find("corrupt checkpoint", 1, true), tostring(err))
T.ok(digest(s2) == want, "a refused restore changes nothing")
T.raises(function() s2:run{sweeps = 2, every = 1, sample = function(s) s:restore(ck) end} end,
         "cannot restore a sim while it runs a stage")
T.raises(function() s2:checkpoint() end, "bad argument #1 to 'checkpoint'")

-- frames and the collection
T.ok(s2:write_vtu(tmp .. "/f.vtu"), "binary frame")
T.ok(s2:write_vtu(tmp .. "/g.vtu", {ascii = true}), "ascii frame")
T.ok(T.read(tmp .. "/g.vtu"):find('format="ascii"', 1, true), "ascii")
T.raises(function() s2:write_vtu(tmp .. "/h.vtu", {binary = true}) end, "unknown option 'binary'")
ok, err = s2:write_vtu(tmp .. "/no/dir/f.vtu")
T.ok(ok == nil and err:find("f.vtu", 1, true), tostring(err))
T.ok(tentacle.write_pvd(tmp .. "/r.pvd", {"f.vtu", "g.vtu"}, {0, 10}), "pvd")
T.ok(T.read(tmp .. "/r.pvd"):find('timestep="10"[^>]*file="g.vtu"'), "pvd entry")
T.raises(function() tentacle.write_pvd(tmp .. "/r.pvd", {"f.vtu"}, {}) end, "as many times as files")
T.raises(function() tentacle.write_pvd(tmp .. "/r.pvd", {1}, {0}) end, "file 1 is not a string")

-- JSON both ways
local v = {a = 1, b = 2.5, c = {1, 2, 3}, d = {x = "q\"uote\n"}, e = true, f = 1e-300,
           g = -0.1, h = 3.0}
T.ok(tentacle.write_json(tmp .. "/v.json", v), "write_json")
local r = assert(tentacle.read_json(tmp .. "/v.json"))
T.eq(r.a, 1, "integer") T.eq(math.type(r.a), "integer", "integer type")
T.eq(r.b, 2.5, "float") T.eq(r.c[3], 3, "array") T.eq(r.d.x, "q\"uote\n", "string")
T.eq(r.e, true, "boolean") T.eq(r.f, 1e-300, "17 digits") T.eq(r.g, -0.1, "negative")
T.eq(math.type(r.h), "float", "3.0 stays a float") T.eq(r.h, 3.0, "3.0")
f = assert(io.open(tmp .. "/bad.json", "w")) f:write('{"a": [1, 2}') f:close()
ok, err = tentacle.read_json(tmp .. "/bad.json")
T.ok(ok == nil and err:find("not valid JSON", 1, true), tostring(err))
T.ok(type(tentacle.clock()) == "number" and type(tentacle.isatty()) == "boolean", "clock, isatty")

-- analysis: face charges sum to +2 on a closed surface
local q, total = s2:charges()
T.eq(#q, select(3, s2:size()), "a charge per face") T.eq(total, 2, "total charge")
local defs, t2 = s2:defects()
local sum = 0
for _, x in ipairs(defs) do sum = sum + x.charge end
T.eq(sum, 2, "defects carry the charge") T.eq(t2, 2, "defects' total")
T.eq(type(s2:tubes()), "table", "tubes")
T.eq(small:charges(), nil, "no charges without directors")
T.raises(function() s2:tubes{c_ref = 0} end, "option 'c_ref'")
T.done("io api")
