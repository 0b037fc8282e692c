--[[ api.lua: the Lua API fuzzer of the tentacle module (issue 16).

  tentacle run tests/fuzz/api.lua [seed=1] [calls=2000] [limit=5] [dir=DIR] [trace=K]
  lua5.4 tests/fuzz/api.lua ...     (LUA_CPATH at the built module)

Calls every function of the module and every method of a Sim and of a
selection, chosen at random from the seed, with random and adversarial
arguments: wrong types, nil, NaN, inf, huge and negative integers,
empty, full and foreign selections, option tables with the real option
names and wrong values, nested and cyclic tables, and callbacks that
raise, yield, close or restore the sim, run it or re-enter another
method. A call may raise (that is the API refusing bad input); it fails
the run when it crashes the process (or a sanitizer reports), when it
takes longer than limit seconds of CPU (checked by a hook in Lua code
and after the call; a hang inside C is caught by the caller's timeout),
or when afterwards an open sim fails sim:check() (tt_mesh_check) or has
a non-finite or drifting energy where its coefficients are finite.
trace=K prints calls from number K on (to find the call that crashed:
rerun with the same seed). Files go to dir (default a fresh directory
under /tmp), removed at the end. Exit 0 and one summary line on success. ]]

local tentacle = require "tentacle"

local opt = {seed = 1, calls = 2000, limit = 5, trace = math.huge}
for _, a in ipairs(arg or {}) do
  local k, v = a:match("^([%w_]+)=(.*)$")
  if not k then error("api.lua: argument '" .. a .. "': expected name=value") end
  opt[k] = tonumber(v) or v
end
local dir = opt.dir
local own_dir = not dir
if own_dir then
  local p = io.popen("mktemp -d /tmp/tentacle-fuzz.XXXXXX")
  dir = p:read("l")
  p:close()
end
math.randomseed(opt.seed)
local R = math.random

local function pick(t) return t[R(#t)] end

-- option names: every string listed in a keys[] array of the bindings
-- (read from the sources when TENTACLE_SRC is set), else a fixed list
local keys = {"nu", "seed", "n", "length_ratio", "aniso", "ll", "volume", "pressure", "eps_ll",
  "beta", "temperature", "kv", "v0", "dp", "sigma", "sigma_phi", "moves", "threads", "shift",
  "rotate", "flip", "kappa", "kpar", "kperp", "cpar", "cperp", "c_on", "c_perp", "label", "apex",
  "pattern", "rings", "pin", "zone", "fraction", "n0plus", "mu", "f_switch", "local", "initial",
  "initial_fraction", "exclude", "sweeps", "start", "activity", "every", "sample", "hooks",
  "link", "c_ref", "aniso", "grow", "smooth", "min_nv", "min_aspect", "reach", "ascii", "color",
  "view", "width", "height", "fill", "edges", "min", "max", "fn", "seconds"}
local src = os.getenv("TENTACLE_SRC")
if src then
  local seen = {}
  for _, k in ipairs(keys) do seen[k] = true end
  for _, f in ipairs{"lsim.c", "lselect.c", "lhead.c", "lactivity.c", "lstage.c", "lio.c",
                     "lanalysis.c", "lobserve.c", "lshape.c", "lsel.c"} do
    local h = io.open(src .. "/bindings/" .. f)
    if h then
      local text = h:read("a")
      h:close()
      for body in text:gmatch("keys%[%]%s*=%s*(%b{})") do
        for k in body:gmatch('"([%w_]+)"') do
          if not seen[k] then seen[k] = true keys[#keys + 1] = k end
        end
      end
    end
  end
end
-- options whose large values are legitimately slow: capped (a hang of the
-- fuzzer itself is no finding); out-of-range values are still tried
local cap = {sweeps = 30, start = 30, nu = 6, n = 600, width = 96, height = 96, every = 40,
  rings = 6, smooth = 3, min_nv = 2000}
local words = {"", "x", "random", "aster", "ring", "none", "current", "frozen", "iso", "top",
  "front", "side", "activity", "H", "K", "c1", "c2", "kappa", "cperp", "apex", "cap",
  "cylinder", "foot", "shift", "rotate", "flip", "nan", "inf", "1", "-1", "0x10",
  string.rep("a", 5000), "\0bin\0", "%s%n%d"}
local paths = {dir .. "/a.vtu", dir .. "/b.tt", dir .. "/c.png", dir .. "/d.json", dir .. "/e.pvd",
  dir .. "/sub/x/y", dir .. "/d", dir .. "/missing.tt", dir .. "/garbage.tt", dir .. "/garbage.tt/f",
  "", dir .. "/a.vtu.tmp"}
os.execute("mkdir -p '" .. dir .. "/d'")  -- a directory where a file is expected
do
  local g = io.open(dir .. "/garbage.tt", "wb")
  g:write("TTCK" .. string.rep("\255", 100))
  g:close()
end

local sims, sels = {}, {}
local numbers = {0, 1, -1, 2, 3, 0.5, -0.5, 1e-300, -0.0, 0 / 0, math.huge, -math.huge, 1e308,
  -1e308, math.maxinteger, math.mininteger, 2 ^ 31, -2 ^ 31, 2 ^ 53, 2 ^ 63, 1e-9, 3.14159,
  math.pi, 100, 1000, 1e6, 7, 42}
local value  -- forward

local function number()
  if R() < 0.3 then return R(-3, 12) end
  if R() < 0.2 then return R() * 4 - 1 end
  return pick(numbers)
end

local function option_table(depth)
  local t = {}
  for _ = 1, R(0, 4) do
    local k = R() < 0.93 and pick(keys) or value(depth + 1)
    local v = value(depth + 1)
    if cap[k] and type(v) == "number" and v == v and v > cap[k] and v < 2 ^ 62 then
      v = R(0, cap[k])
    end
    if k ~= nil and k == k then t[k] = v end
  end
  return t
end

local function nested(d, cyclic)
  local o = {}
  local c = o
  for _ = 2, d do
    local n = {}
    if R() < 0.5 then c[1] = n else c.k = n end
    c = n
  end
  if cyclic then c.back = o end
  return o
end

local callbacks  -- forward
local depth_now = 0
function value(depth)
  depth = depth or 0
  local r = R(100)
  if depth > 3 then r = R(40) end
  if r <= 6 then return nil
  elseif r <= 10 then return R() < 0.5
  elseif r <= 32 then return number()
  elseif r <= 40 then return R() < 0.5 and pick(words) or pick(paths)
  elseif r <= 52 then return #sels > 0 and pick(sels) or {}
  elseif r <= 58 then return #sims > 0 and pick(sims) or nil
  elseif r <= 74 then return option_table(depth)
  elseif r <= 78 then return {number(), number(), number()}
  elseif r <= 81 then return nested(R(1, 80), R() < 0.3)
  elseif r <= 84 then local t = {} for i = 1, R(0, 200) do t[i] = R(-5, 200) end return t
  elseif r <= 94 then return pick(callbacks)()
  elseif r <= 96 then return coroutine.create(function() end)
  elseif r <= 98 then return io.stderr
  else return setmetatable({}, {__index = function() error("trap __index") end})
  end
end

local function any_sim() return #sims > 0 and pick(sims) or nil end

local call_random, path_args, safe_path  -- forward
-- callbacks: each returns a function with some behaviour
callbacks = {
  function() return function() return R() < 0.5 end end,
  function() return function() return number(), number(), number() end end,
  function() return function() return 1, 0, 0 end end,
  function() return function() error("callback error") end end,
  function() return function() error(setmetatable({}, {__tostring = function() return "obj" end})) end end,
  function() return function() coroutine.yield(1) end end,
  function() return function() local s = any_sim() if s then s:close() end return true end end,
  function() return function()
    local s = any_sim() if s then s:restore(pick(paths)) end return true end end,
  function() return function()
    local s = any_sim() if s then s:run{sweeps = R(0, 3)} end return true end end,
  function() return function(...)
    if depth_now < 3 then depth_now = depth_now + 1 pcall(call_random) depth_now = depth_now - 1 end
    return ...
  end end,
  function() return function() collectgarbage() return false end end,
  function() return function() while true do end end end,  -- caught by the hook
}

-- the callable things: {name, function, takes self}
local function methods_of(obj)
  local mt = getmetatable(obj)
  local idx = mt and mt.__index
  local list = {}
  if type(idx) == "table" then
    for k, f in pairs(idx) do if type(f) == "function" then list[#list + 1] = k end end
  end
  table.sort(list)
  return list, mt
end

local skip_module = {params = true}  -- declares a run (parses the host's arguments)
local mod_names = {}
for k, f in pairs(tentacle) do
  if type(f) == "function" and not skip_module[k] then mod_names[#mod_names + 1] = k end
end
table.sort(mod_names)

local function new_sim()
  local r = R(10)
  local ok, s
  if r <= 6 then ok, s = pcall(tentacle.icosphere, {nu = R(1, 4), seed = R(0, 99)})
  else ok, s = pcall(tentacle.hydra, {n = R(200, 400), seed = R(0, 99)}) end
  if ok then
    if R() < 0.6 then pcall(s.set_terms, s, {aniso = true, ll = R() < 0.5}) end
    sims[#sims + 1] = s
    if R() < 0.5 then pcall(s.checkpoint, s, dir .. "/b.tt") end
  end
end

local probe = tentacle.icosphere{nu = 1}
local sim_methods, sim_mt = methods_of(probe)
local sel_methods, sel_mt = methods_of(probe:all())
probe:close()
local meta_ops = {"__len", "__add", "__mul", "__sub", "__unm", "__eq", "__tostring", "__gc",
  "__close"}

local ncalls, nraised, described = 0, 0, nil
-- a Lua-side time limit per call (an endless callback is ended)
local call_t0 = os.clock()
local function hook()
  if os.clock() - call_t0 > opt.limit / 2 then error("fuzz: callback time limit", 0) end
end
local function describe(name, args, n)
  local parts = {}
  for i = 1, n do
    local a = args[i]
    local t = type(a)
    if t == "string" then parts[i] = string.format("%q", #a > 40 and a:sub(1, 40) .. "..." or a)
    elseif t == "number" then parts[i] = tostring(a)
    else parts[i] = t end
  end
  return name .. "(" .. table.concat(parts, ", ") .. ")"
end

-- the arguments that name files: any string or number there becomes a
-- path inside dir (nothing is written anywhere else)
path_args = {mkdir = {1}, write_json = {1}, read_json = {1}, write_pvd = {1},
  render_vtu = {1, 2}, write_vtu = {1}, checkpoint = {1}, restore = {1}, render = {1}}
function safe_path(p)
  local t = type(p)
  if (t == "string" or t == "number") and not (t == "string" and p:sub(1, #dir) == dir) then
    return pick(paths)
  end
  return p
end

-- one random call: pick a target, make arguments, call protected
function call_random()
  local r = R(100)
  local f, name
  local args, n = {}, R(0, 4)
  if r <= 22 or #sims == 0 then
    name = pick(mod_names)
    f = tentacle[name]
    for i = 1, n do args[i] = value() end
    if name == "icosphere" or name == "hydra" then
      if type(args[1]) == "table" then
        for k, c in pairs(cap) do
          local v = rawget(args[1], k)
          if type(v) == "number" and v == v and v > c and v < 2 ^ 62 then rawset(args[1], k, c) end
        end
      end
    end
    for _, i in ipairs(path_args[name] or {}) do args[i] = safe_path(args[i]) end
    name = "tentacle." .. name
  elseif r <= 90 then
    local s = pick(sims)
    name = pick(sim_methods)
    f = sim_mt.__index[name]
    args[1] = R() < 0.97 and s or value()
    n = n + 1
    for i = 2, n do args[i] = value() end
    for _, i in ipairs(path_args[name] or {}) do args[i + 1] = safe_path(args[i + 1]) end
    if name == "activity_step" and type(args[2]) == "number" and args[2] > 20 and args[2] < 2 ^ 62 then
      args[2] = 20
    end
    name = "sim:" .. name
  else
    local s = #sels > 0 and pick(sels) or nil
    if not s then return end
    local mt = getmetatable(s)
    if R() < 0.6 then
      name = pick(sel_methods)
      f = mt.__index[name]
    else
      name = pick(meta_ops)
      f = mt[name]
    end
    if not f then return end
    args[1] = s
    n = n + 1
    for i = 2, n do args[i] = value() end
    name = "sel:" .. name
  end
  ncalls = ncalls + 1
  described = describe(name, args, n)
  if ncalls >= opt.trace then io.stderr:write(ncalls, " ", described, "\n") end
  local t0 = os.clock()
  local co = R() < 0.15
  local ok, res
  if co then  -- from inside a coroutine: a yielding callback yields through
    local c = coroutine.create(function()
      debug.sethook(hook, "", 10000)
      return f(table.unpack(args, 1, n))
    end)
    ok, res = coroutine.resume(c)
  else
    ok, res = pcall(f, table.unpack(args, 1, n))
  end
  if not ok then nraised = nraised + 1 end
  if os.clock() - t0 > opt.limit then
    error(string.format("call %d took %.1f s (limit %g): %s", ncalls, os.clock() - t0,
                        opt.limit, described), 0)
  end
  -- keep what the call made: sims and selections
  if ok and type(res) == "userdata" then
    local mt = getmetatable(res)
    if mt == sim_mt then sims[#sims + 1] = res
    elseif mt == sel_mt then sels[#sels + 1] = res
    end
  end
end

-- a Lua-side time limit per call (an endless callback is ended)
debug.sethook(hook, "", 10000)

local function invariants()
  for i = #sims, 1, -1 do
    local s = sims[i]
    if tostring(s) == "tentacle.Sim (closed)" then
      table.remove(sims, i)
    else
      local ok, why = s:check()
      if not ok then error("mesh check failed after call " .. ncalls .. " (" .. described .. "): " .. why, 0) end
      local e, ef = s:energy(), s:energy_full()
      if ef.total == ef.total and math.abs(ef.total) < 1e12 then
        local tol = 1e-6 * (1 + math.abs(ef.total)) + 1e-6 * ncalls
        if not (math.abs(e.total - ef.total) <= math.max(tol, 1e-3 * (1 + math.abs(ef.total)))) then
          error(string.format("energy drift after call %d (%s): running %.17g, full %.17g",
                              ncalls, described, e.total, ef.total), 0)
        end
      end
    end
  end
  while #sels > 40 do table.remove(sels, R(#sels)) end
  while #sims > 6 do local s = table.remove(sims, 1) pcall(s.close, s) end
end

for _ = 1, 3 do new_sim() end
while ncalls < opt.calls do
  if #sims < 2 or R() < 0.03 then new_sim() end
  call_t0 = os.clock()
  call_random()
  invariants()
  if R() < 0.01 then collectgarbage() end
end
debug.sethook()
for _, s in ipairs(sims) do pcall(s.close, s) end
sims, sels = {}, {}
collectgarbage()
if own_dir then os.execute("rm -rf '" .. dir .. "'") end
print(string.format("api fuzz: seed %d, %d calls, %d raised (refused), 0 crashes, 0 broken states",
                    opt.seed, ncalls, nraised))
