--[[
lparams.lua: protocol parameters and the run record (tentacle.params,
tentacle.record, tentacle.run_info), compiled into the module
(bindings/module/lparams.c loads it). A protocol declares its parameters once
with tentacle.params{...}; the values come from name=value arguments (the
host's, or stock lua's global `arg`), are type- and range-checked by
name, and are written with the seed, the version and the protocol file to
<out>/params.json before anything runs. `tentacle params FILE` lists the
declarations instead of running.

Called with C, the parts that must be C (lparams.c: host, mkdir, lock,
holds_run, clear_run_dir, fatal, stop, version), and J, the JSON
functions (ljson.lua); returns {params =, record =, run_info =}.
]]
local C, J = ...

local format, concat = string.format, table.concat
local type, tostring, tonumber, ipairs, pairs = type, tostring, tonumber, ipairs, pairs

local record_t    -- the run record (params.json), once declared
local identity_t  -- the run's identity (run_info().identity)
local more_t      -- the sweeps its extensions add to the last stage (run_info().more)

local TYPES = {number = true, integer = true, string = true, boolean = true}

-- parameters every protocol gets, unless it declares them itself
local IMPLICIT = {
  {name = "seed", type = "integer", default = 1, unit = "1", doc = "seed of the random generator",
   min = 0, max = 4294967295},
  {name = "out", type = "string", default = "out/%s", unit = "path", doc = "output directory"},
  {name = "quiet", type = "boolean", default = false, unit = "", doc = "no progress lines",
   runtime = true},
}

local function raise(msg, ...) error(format(msg, ...), 0) end

-- x as text, as the module's messages print numbers (ltt_push_num): an
-- integer when it is one, inf/-inf, else 14 digits with ".0" when those
-- look like an integer (1.00000000000001 is "1.0": it is not the bound 1)
local function num_text(x)
  x = x + 0.0
  if x == math.huge then return "inf" end
  if x == -math.huge then return "-inf" end
  if x == math.floor(x) and math.abs(x) < 9007199254740992.0 then
    return format("%d", math.tointeger(x))
  end
  local s = format("%.14g", x)
  if s:find("^[-0-9]*$") then s = s .. ".0" end
  return s
end

local function type_ok(v, t)
  if t == "number" then return type(v) == "number" end
  if t == "integer" then return math.type(v) == "integer" end
  if t == "string" then return type(v) == "string" end
  return type(v) == "boolean"
end

--[[ v against the declaration d; the error starts with ctx. A number
outside an inclusive bound by less than the 14 digits the bounds are
printed with (pi as 3.1415926535898) is the bound. Returns v (or the
bound). ]]
local function check_range(d, v, name, ctx)
  local t = d.type
  if t == "number" or t == "integer" then
    local x = v + 0.0
    if not (x == x and x > -math.huge and x < math.huge) then
      raise("%sparameter '%s' must be finite", ctx, name)
    end
    local hmin, hmax, habove = d.min ~= nil, d.max ~= nil, d.above ~= nil
    local lo = hmin and d.min + 0.0 or habove and d.above + 0.0 or -math.huge
    local hi = hmax and d.max + 0.0 or math.huge
    if t == "number" and ((hmax and x > hi and num_text(x) == num_text(hi)) or
                          (hmin and x < lo and num_text(x) == num_text(lo))) then
      x = x > hi and hi or lo
      v = x
    end
    if (hmin and x < lo) or (hmax and x > hi) or (habove and not (x > lo)) then
      raise("%sparameter '%s' must be in %s%s, %s], got %s", ctx, name, habove and "(" or "[",
            lo == -math.huge and "-inf" or num_text(lo), hi == math.huge and "inf" or num_text(hi),
            num_text(x))
    end
  elseif t == "string" and type(d.choices) == "table" then
    local ok = false
    for i = 1, #d.choices do ok = ok or rawequal(d.choices[i], v) end
    if not ok then
      raise("%sparameter '%s' must be one of %s, got '%s'", ctx, name, concat(d.choices, ", "), v)
    end
  end
  return v
end

-- declaration entry e (number i) as {name, type, default, unit, doc,
-- min, max, above, choices, runtime, inherit}
local NAMED = {min = true, max = true, above = true, choices = true, runtime = true,
               inherit = true}
local function parse_decl(e, i)
  if type(e) ~= "table" then
    raise("params: entry %d must be a table {name, type, default, unit, description}", i)
  end
  for k in next, e do
    if not (math.type(k) == "integer" and k >= 1 and k <= 5) and
       not (type(k) == "string" and NAMED[k]) then
      raise("params: entry %d: unknown field '%s' (fields: 1-5, min, max, above, choices, " ..
            "runtime, inherit)",
            i, type(k) == "string" and k or type(k))
    end
  end
  local name = rawget(e, 1)
  if type(name) ~= "string" then raise("params: entry %d: name (field 1) must be a string", i) end
  local tn = rawget(e, 2)
  if type(tn) == "number" then tn = tostring(tn) end
  if not TYPES[tn] then
    raise("params: '%s': invalid type '%s' (number, integer, string, boolean)", name,
          type(tn) == "string" and tn or type(tn))
  end
  local d = {name = name, type = tn, default = rawget(e, 3)}
  if not type_ok(d.default, tn) then raise("params: '%s': default must be a %s", name, tn) end
  for j, f in ipairs{"unit", "doc"} do
    local v = rawget(e, 3 + j)
    if v ~= nil and type(v) ~= "string" then
      raise("params: '%s': %s (field %d) must be a string", name, j == 1 and "unit" or "description",
            3 + j)
    end
    d[f] = v
  end
  for _, k in ipairs{"min", "max", "above"} do
    local v = rawget(e, k)
    if v ~= nil and (type(v) ~= "number" or (tn ~= "number" and tn ~= "integer")) then
      raise("params: '%s': '%s' must be a number (number and integer parameters only)", name, k)
    end
    d[k] = v
  end
  local choices = rawget(e, "choices")
  if choices ~= nil and (type(choices) ~= "table" or tn ~= "string") then
    raise("params: '%s': 'choices' must be a list of strings (string parameters only)", name)
  end
  d.choices = choices
  local runtime = rawget(e, "runtime")
  if runtime ~= nil and type(runtime) ~= "boolean" then
    raise("params: '%s': 'runtime' must be a boolean", name)
  end
  d.runtime = runtime
  local inherit = rawget(e, "inherit")
  if inherit ~= nil and type(inherit) ~= "boolean" then
    raise("params: '%s': 'inherit' must be a boolean", name)
  end
  d.inherit = inherit
  d.default = check_range(d, d.default, name, "params: default of ")
  return d
end

-- text s as a value of type t, or nil
local BOOL = {["true"] = true, ["1"] = true, yes = true, on = true,
              ["false"] = false, ["0"] = false, no = false, off = false}
local function parse_value(s, t)
  if t == "string" then return s end
  if t == "boolean" then return BOOL[s] end
  local x = tonumber(s)
  if x == nil then return nil end
  if t == "integer" and math.type(x) ~= "integer" then return math.tointeger(x) end
  return x
end

-- the declarations (list) as a table on stdout
local function list_params(decls, protocol, about)
  local out = {format("%s%s%s\n\n", protocol, about and ": " or "", about or ""),
               format("  %-16s %-8s %-12s %-10s %-22s %s\n", "name", "type", "default", "unit",
                      "range", "description")}
  for _, d in ipairs(decls) do
    local range = ""
    if type(d.choices) == "table" then
      range = concat(d.choices, "|")
    elseif d.min ~= nil or d.above ~= nil or d.max ~= nil then
      range = (d.above ~= nil and d.min == nil and "(" or "[") ..
              ((d.min ~= nil or d.above ~= nil) and num_text(d.min or d.above) or "-inf") .. ", " ..
              (d.max ~= nil and num_text(d.max) or "inf") .. "]"
    end
    out[#out + 1] = format("  %-16s %-8s %-12s %-10s %-22s %s\n", d.name, d.type,
                           d.default == nil and "-" or tostring(d.default), d.unit or "", range,
                           d.doc or "")
  end
  io.stdout:write(concat(out))
  io.stdout:flush()
end

-- the command-line arguments: the host's, or stock lua's arg[1..n]
local function get_args()
  local host = C.host()
  if host and type(host.args) == "table" then return host.args end
  local args = {}
  if type(arg) == "table" then
    for i = 1, math.huge do
      if type(rawget(arg, i)) ~= "string" then break end
      args[i] = rawget(arg, i)
    end
  end
  return args
end

local function script_path()
  local host = C.host()
  if host and type(host.script) == "string" then return host.script end
  if type(arg) == "table" and type(rawget(arg, 0)) == "string" then return rawget(arg, 0) end
  return "?"
end

-- the base name of path without its extension
local function basename(path)
  local b = path:match("([^/]*)$")
  local stem = b:match("^(.+)%.[^.]*$")
  return stem or b
end

local function write_record()
  local path = record_t.out .. "/params.json"
  local ok, _, _, why = J.write(path, record_t)
  if not ok then raise("cannot write %s: %s", path, why) end
end

local function names(decls, pick)
  local t = {}
  for _, d in ipairs(decls) do if not pick or pick(d) then t[#t + 1] = d.name end end
  return concat(t, ", ")
end

-- the values of dir's params.json (a run of protocol) into values: every
-- declared parameter but out and the runtime ones; the record read.
-- Errors start with ctx ("cannot resume from 'DIR'").
local function load_run(dir, protocol, decls, values, ctx)
  local old, why = J.read_json(dir .. "/params.json")
  if old == nil then raise("%s: %s", ctx, why) end
  if type(old) ~= "table" or old.protocol ~= protocol then
    local p = type(old) == "table" and old.protocol
    raise("%s: its params.json is of protocol '%s', not '%s'", ctx,
          (type(p) == "string" or type(p) == "number") and tostring(p) or "?", protocol)
  end
  if type(old.params) ~= "table" then raise("%s: its params.json has no 'params'", ctx) end
  for _, d in ipairs(decls) do
    if d.name ~= "out" and not d.runtime then
      local entry = old.params[d.name]
      if type(entry) ~= "table" then
        raise("%s: its params.json has no parameter '%s'", ctx, d.name)
      end
      local v = entry.value
      if d.type == "integer" and math.type(v) == "float" and v >= -2^63 and v < 2^63 then
        v = v >= 0 and math.floor(v) or math.ceil(v)
      end
      if not type_ok(v, d.type) then
        raise("%s: parameter '%s' recorded as %s, not a %s", ctx, d.name, type(v), d.type)
      end
      values[d.name] = check_range(d, v, d.name, ctx .. ": its params.json: ")
    end
  end
  return old
end

--[[ tentacle.params (docs/lua-api.md): the body, raising plain messages ]]
-- the edit distance between a and b (insertions, deletions, substitutions)
local function edit_distance(a, b)
  local row = {}
  for j = 0, #b do row[j] = j end
  for i = 1, #a do
    local diag = row[0]
    row[0] = i
    for j = 1, #b do
      local up = row[j]
      row[j] = math.min(up + 1, row[j - 1] + 1, diag + (a:byte(i) == b:byte(j) and 0 or 1))
      diag = up
    end
  end
  return row[#b]
end

-- the declared name nearest to name when it is close (a typo), else nil
local function nearest(name, decls)
  local best, dist = nil, 1 + #name // 3
  for _, d in ipairs(decls) do
    local e = edit_distance(name, d.name)
    if e < dist then best, dist = d.name, e end
  end
  return best
end

local function params_body(spec)
  if type(spec) ~= "table" then
    raise("bad argument #1 to 'tentacle.params' (table expected, got %s)",
          spec == nil and "no value" or type(spec))
  end
  if record_t then raise("params: parameters are already declared") end
  for k in next, spec do
    if math.type(k) ~= "integer" and k ~= "protocol" and k ~= "about" then
      raise("bad argument #1 to 'tentacle.params' (unknown option '%s')", type(k) == "string" and k or type(k))
    end
  end
  local script = script_path()
  local protocol = rawget(spec, "protocol")
  if protocol == nil then protocol = basename(script) end
  if type(protocol) ~= "string" then
    raise("bad argument #1 to 'tentacle.params' ('protocol' must be a string)")
  end
  local about = rawget(spec, "about")
  if type(about) == "number" then about = tostring(about) end
  if type(about) ~= "string" then about = nil end

  -- declarations: list and by name
  local decls, byname = {}, {}
  for i = 1, rawlen(spec) do
    local d = parse_decl(rawget(spec, i), i)
    if byname[d.name] then raise("params: parameter '%s' declared twice", d.name) end
    byname[d.name] = d
    decls[#decls + 1] = d
  end
  for _, imp in ipairs(IMPLICIT) do
    if not byname[imp.name] then
      local d = {}
      for k, v in pairs(imp) do d[k] = v end
      if d.name == "out" then d.default = format(d.default, protocol) end
      byname[d.name] = d
      decls[#decls + 1] = d
    end
  end

  local host = C.host()
  local mode = host and host.mode
  if mode == "params" then
    list_params(decls, protocol, about)
    error(C.stop)
  end

  -- values: defaults, then arguments
  local values = {}
  for _, d in ipairs(decls) do values[d.name] = d.default end
  local args = get_args()
  local resume, overwrite, more, from
  for _, a in ipairs(args) do
    if a:sub(1, 5) == "from=" then
      if from then raise("argument 'from' given twice") end
      from = a:sub(6)
      if from == "" then raise("argument 'from=DIR/checkpoint.tt': no checkpoint given") end
    end
    if a:sub(1, 5) == "more=" then
      if more then raise("argument 'more' given twice") end
      more = parse_value(a:sub(6), "integer")
      if not more or more < 1 then
        raise("argument 'more': a number of sweeps >= 1 expected, got '%s'", a:sub(6))
      end
    end
    if a:sub(1, 7) == "resume=" then
      if resume then raise("argument 'resume' given twice") end
      resume = a:sub(8)
      if resume == "" then raise("argument 'resume=DIR': no directory given") end
    end
    if a:sub(1, 10) == "overwrite=" then
      if overwrite ~= nil then raise("argument 'overwrite' given twice") end
      overwrite = parse_value(a:sub(11), "boolean")
      if overwrite == nil then
        raise("argument 'overwrite': boolean expected (0 or 1), got '%s'", a:sub(11))
      end
    end
  end
  if resume and overwrite == true then
    raise("overwrite=1 cannot be combined with resume=DIR (a resume continues the run in DIR)")
  end
  if more and not resume then
    raise("more=K extends a run: give it with resume=DIR (more=K continues DIR's last stage " ..
          "for K more sweeps)")
  end
  if from and (resume or more) then
    raise("from=CHECKPOINT starts a new run: it cannot be combined with %s",
          resume and "resume=DIR" or "more=K")
  end
  local old  -- the resumed run's params.json
  if resume then
    old = load_run(resume, protocol, decls, values, format("cannot resume from '%s'", resume))
    values.out = resume
  end
  -- a branch: the parent's values (and seed + 1) unless given
  local parent, parent_values
  if from then
    local ctx = format("cannot branch from '%s'", from)
    local f, why = io.open(from, "rb")
    if not f then raise("%s: %s", ctx, why) end
    f:close()
    local dir = from:match("^(.*)/[^/]*$") or "."
    if dir == "" then dir = "/" end
    parent_values = {}
    local rec = load_run(dir, protocol, decls, parent_values, ctx)
    for k, v in pairs(parent_values) do values[k] = v end
    if byname.seed and byname.seed.type == "integer" and math.type(values.seed) == "integer" then
      values.seed = (values.seed + 1) % 4294967296
    end
    parent = {dir = dir, checkpoint = from, seed = parent_values.seed, started = rec.started}
  end
  -- the sweeps the resumed run's extensions added (params.json extended)
  local extended, total_more = {}, 0
  if resume and type(old.extended) == "table" then
    for i, e in ipairs(old.extended) do
      extended[i] = e
      total_more = total_more + (math.tointeger(type(e) == "table" and e.more) or 0)
    end
  end
  local given = {}
  for _, a in ipairs(args) do
    local eq = a:find("=", 1, true)
    if not eq or eq == 1 then raise("argument '%s': expected name=value", a) end
    if a:sub(1, 7) ~= "resume=" and a:sub(1, 10) ~= "overwrite=" and a:sub(1, 5) ~= "more=" and
       a:sub(1, 5) ~= "from=" then
      local name, text = a:sub(1, eq - 1), a:sub(eq + 1)
      local d = byname[name]
      if not d then
        local near = nearest(name, decls)
        raise("unknown parameter '%s'%s (known: %s; and resume=DIR, more=K, from=CHECKPOINT, " ..
              "overwrite=1)", name, near and format("; did you mean '%s'?", near) or "",
              names(decls))
      end
      if resume and name == "sweeps" and d.type == "integer" then
        -- sweeps= on a resume: the run's schedule made longer (an extension)
        local v = parse_value(text, d.type)
        local have = values.sweeps + total_more
        if v == nil then raise("parameter 'sweeps': integer expected, got '%s'", text) end
        if more then raise("give more=K or sweeps=N with resume=DIR, not both") end
        if v < have then
          raise("parameter 'sweeps': %d is fewer than the %d the run in %s has; a resume " ..
                "cannot shorten a run", v, have, resume)
        end
        if v > have then more = v - have end
      elseif resume and not d.runtime then
        raise("parameter '%s' cannot be given with resume=DIR: the run continues with the values " ..
              "in %s/params.json (only %s may be given)", name, resume,
              names(decls, function(x) return x.runtime end))
      end
      if given[name] then raise("parameter '%s' given twice", name) end
      if not (resume and name == "sweeps" and d.type == "integer") then
        local v = parse_value(text, d.type)
        if v == nil then raise("parameter '%s': %s expected, got '%s'", name, d.type, text) end
        values[name] = check_range(d, v, name, "")
        if from and d.inherit and values[name] ~= parent_values[name] then
          raise("parameter '%s' cannot change in a branch (from=%s): it defines the mesh or " ..
                "the state the branch takes from the checkpoint (%s there); start a new run " ..
                "instead", name, from, tostring(parent_values[name]))
        end
      end
      given[name] = true
    end
  end
  if more then
    extended[#extended + 1] = {at = os.date("!%Y-%m-%dT%H:%M:%SZ"), more = more}
    total_more = total_more + more
  end

  -- `tentacle check`: every value is checked; stop before anything is written
  if mode == "check" then error(C.stop) end

  -- the out directory and the record
  local out = values.out
  if parent then
    -- the parent's directory under another name holds the same record
    local function slurp(path)
      local f = io.open(path, "rb")
      if not f then return nil end
      local t = f:read("a")
      f:close()
      return t
    end
    local mine = slurp(out .. "/params.json")
    if out:gsub("/+$", "") == parent.dir:gsub("/+$", "") or
       (mine and mine == slurp(parent.dir .. "/params.json")) then
      raise("a branch (from=%s) needs an out= of its own, not the parent's directory", from)
    end
  end
  local ok, why = C.mkdir(out)
  if not ok then raise("cannot create output directory '%s': %s", out, why) end
  C.lock(out)
  if not resume and C.holds_run(out) then
    if overwrite ~= true then
      raise("output directory '%s' holds another run (%s); give overwrite=1 to remove its " ..
            "outputs and start afresh, resume=%s to continue it, or another out=", out,
            C.holds_run(out), out)
    end
    C.clear_run_dir(out)
  end
  -- the identity of the run: its protocol and every parameter that
  -- changes the results, as text (run_info().identity; checkpoints carry it)
  local id = {protocol = protocol}
  for _, d in ipairs(decls) do
    if not d.runtime and d.name ~= "out" then
      local v = values[d.name]
      id[d.name] = math.type(v) == "float" and format("%.17g", v) or tostring(v)
    end
  end
  local when = os.date("!%Y-%m-%dT%H:%M:%SZ")
  local r = {protocol = protocol, file = script, version = C.version, seed = values.seed, out = out}
  if resume then  -- the first invocation's arguments and start; this one listed
    r.args, r.started = old.args, old.started
    local resumed = type(old.resumed) == "table" and old.resumed or {}
    resumed[rawlen(resumed) + 1] = {at = when, args = args}
    r.resumed, r.resume = resumed, resume
    parent = type(old.parent) == "table" and old.parent or nil  -- a branch resumed
    if #extended > 0 then r.extended = extended end
  else
    r.args, r.started = args, when
  end
  r.parent = parent
  r.params = {}
  for _, d in ipairs(decls) do
    r.params[d.name] = {value = values[d.name], type = d.type, unit = d.unit, default = d.default,
                        description = d.doc}
  end
  r.derived = {}
  identity_t, record_t, more_t = id, r, total_more
  write_record()
  return values
end

--[[ tentacle.record_parent{name = value}: add to params.json's parent
(a branch's: the run driver records the parent's sweep and identity
once it has read the checkpoint) and rewrite it ]]
local function record_parent(t)
  if type(t) ~= "table" then
    error(format("bad argument #1 to 'tentacle.record_parent' (table expected, got %s)",
                 t == nil and "no value" or type(t)), 2)
  end
  if not (record_t and record_t.parent) then
    error("record_parent: the run is not a branch (from=CHECKPOINT)", 2)
  end
  for k, v in pairs(t) do record_t.parent[k] = v end
  write_record()
end

--[[
tentacle.params{protocol = name, about = text,
  {name, type, default, unit, description, min =, max =, above =,
   choices = {...}, runtime =}, ...} -> table of values by name
(docs/lua-api.md). Its errors (a user's parameter mistakes) are printed
by the host as one line, no traceback.
]]
local function params(...)
  local ok, v = pcall(params_body, ...)
  if ok then return v end
  if type(v) == "string" then C.fatal(v) end
  error(v, 0)
end

--[[ tentacle.record{name = value, ...}: add derived values (numbers,
strings, booleans or plain tables) to the "derived" section of
params.json and rewrite it. A value JSON cannot hold raises and leaves
the record as it was. ]]
local function record(t)
  if type(t) ~= "table" then
    error(format("bad argument #1 to 'tentacle.record' (table expected, got %s)",
                 t == nil and "no value" or type(t)), 2)
  end
  if not record_t then error("record: call tentacle.params first", 2) end
  for k in next, t do
    if type(k) ~= "string" then error("bad argument #1 to 'tentacle.record' (keys must be strings)", 2) end
  end
  local derived, saved = record_t.derived, {}
  for k, v in next, t do
    saved[k] = {derived[k]}
    derived[k] = v
  end
  local ok, err = pcall(write_record)
  if not ok then  -- a value JSON cannot hold: undo, raise
    for k, s in pairs(saved) do derived[k] = s[1] end
    error(err, 0)
  end
end

--[[ tentacle.run_info() -> {protocol, file, version, seed, out, started,
resume, from, identity, more, host} of the run declared by
tentacle.params, or nil before it; more: the sweeps the run's extensions
(resume=DIR more=K, params.json's extended) add to its last stage; from:
a branch's parent checkpoint (from=CHECKPOINT) ]]
local function run_info()
  if not record_t then return nil end
  local info = {}
  for _, k in ipairs{"protocol", "file", "version", "seed", "out", "started", "resume"} do
    info[k] = record_t[k]
  end
  info.identity = {}
  for k, v in pairs(identity_t) do info.identity[k] = v end
  info.more = more_t
  info.from = not record_t.resume and record_t.parent and record_t.parent.checkpoint or nil
  local host = C.host()
  info.host = host ~= nil and host.mode ~= nil
  return info
end

return {params = params, record = record, run_info = run_info, record_parent = record_parent}
