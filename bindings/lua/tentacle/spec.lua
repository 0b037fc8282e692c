--[[ tentacle.spec: what a busted spec of a tentacle protocol needs.

  local spec = require "tentacle.spec"
  local r = spec.run("protocols/aster.lua", {n = 600, sweeps = 300})
  -- r.summary (summary.json), r.series (series.csv rows), r.params
  -- (params.json) as Lua tables; r.dir the run directory
  teardown(spec.cleanup)

spec.run runs the protocol through the host program (`tentacle run`), as
a user would, in a fresh temporary run directory, with seed = 1 and
quiet = 1 unless given. The host is $TENTACLE_HOST (which `tentacle test`
sets to itself), else `tentacle` on the PATH. Loading this module also
registers the assertion assert.error_contains(fn, text ...): fn raises an
error whose message contains every text given, literally.

See docs/testing.md. ]]
local M = {}

M.host = os.getenv("TENTACLE_HOST") or "tentacle"

local function q(s) return "'" .. tostring(s):gsub("'", "'\\''") .. "'" end
M.quote = q

--- spec.sh(cmd) -> exit status, output (stdout and stderr together)
function M.sh(cmd)
  local p = assert(io.popen(cmd .. " 2>&1; echo \"__rc=$?\""))
  local out = p:read("a")
  p:close()
  local rc = tonumber(out:match("__rc=(%d+)%s*$"))
  return rc, (out:gsub("__rc=%d+%s*$", ""))
end

--- spec.read(path) -> the file's text, or nil when it cannot be read
function M.read(path)
  local f = io.open(path, "r")
  if not f then return nil end
  local s = f:read("a")
  f:close()
  return s
end

--- spec.json(path) -> the decoded JSON file (null is nil); raises on error
function M.json(path)
  local text = M.read(path)
  if not text then error("tentacle.spec: cannot read " .. path, 2) end
  local v, _, err = require("dkjson").decode(text)
  if err then error("tentacle.spec: " .. path .. ": " .. err, 2) end
  return v
end

-- one CSV line as a list of fields (no quoting: the run driver writes none)
local function fields(line)
  local f = {}
  for v in (line .. ","):gmatch("([^,]*),") do f[#f + 1] = v end
  return f
end

--- spec.csv(path) -> rows, header: rows[i][name] with numbers converted
--- (tonumber) and other fields kept as text; header the column names
function M.csv(path)
  local text = M.read(path)
  if not text then error("tentacle.spec: cannot read " .. path, 2) end
  local header, rows = nil, {}
  for line in text:gmatch("[^\n]+") do
    if not header then
      header = fields(line)
    else
      local row = {}
      for i, v in ipairs(fields(line)) do row[header[i] or i] = tonumber(v) or v end
      rows[#rows + 1] = row
    end
  end
  return rows, header or {}
end

--- spec.column(rows, name) -> the list of rows[i][name]
function M.column(rows, name)
  local c = {}
  for i, row in ipairs(rows) do c[i] = row[name] end
  return c
end

--- spec.here() -> the directory of the file calling it (a spec finds its
--- protocol beside itself: spec.here() .. "/my_protocol.lua")
function M.here()
  local src = debug.getinfo(2, "S").source
  if src:sub(1, 1) ~= "@" then return "." end
  return src:sub(2):match("^(.*)/[^/]*$") or "."
end

local made = {}

--- spec.tmpdir() -> a fresh empty directory (under $TMPDIR or /tmp),
--- removed by spec.cleanup()
function M.tmpdir()
  local base = os.getenv("TMPDIR") or "/tmp"
  local p = assert(io.popen("mktemp -d " .. q(base .. "/tentacle-spec.XXXXXX")))
  local dir = p:read("l")
  p:close()
  if not dir or dir == "" then error("tentacle.spec: mktemp -d failed in " .. base, 2) end
  made[#made + 1] = dir
  return dir
end

--- spec.cleanup(): remove every directory spec.tmpdir and spec.run made
--- (kept when $TENTACLE_SPEC_KEEP is set, to look at them)
function M.cleanup()
  if os.getenv("TENTACLE_SPEC_KEEP") then
    for _, d in ipairs(made) do io.stderr:write("tentacle.spec: kept ", d, "\n") end
  else
    for _, d in ipairs(made) do os.execute("rm -rf " .. q(d)) end
  end
  made = {}
end

-- a parameter value as the command line gives it: numbers in the fewest
-- digits that read back exactly
local function text(v)
  if math.type(v) == "float" then
    for digits = 14, 17 do
      local s = string.format("%." .. digits .. "g", v)
      if tonumber(s) == v then return s end
    end
  end
  return tostring(v)
end

--[[ spec.run(protocol, params [, opts]) -> r
protocol: the path of a protocol script; params: {name = value}, given
to it as name=value (seed = 1 and quiet = 1 unless given; out is a fresh
spec.tmpdir() unless given). opts.fail = true: a failed run is returned
(r.status ~= 0) instead of raising an error. r = {status, output, dir,
params, summary, series, columns}: the exit status, what the host printed,
the run directory, params.json and summary.json decoded, series.csv's
rows (see spec.csv) and its column names; nil for a file not written. ]]
function M.run(protocol, params, opts)
  if type(protocol) ~= "string" then
    error("bad argument #1 to 'run' (protocol path expected, got " .. type(protocol) .. ")", 2)
  end
  params, opts = params or {}, opts or {}
  local args = {seed = 1, quiet = 1}
  for k, v in pairs(params) do args[k] = v end
  if args.out == nil and args.resume == nil then args.out = M.tmpdir() end
  local names = {}
  for k in pairs(args) do names[#names + 1] = k end
  table.sort(names)
  local cmd = {q(M.host), "run", q(protocol)}
  for _, k in ipairs(names) do cmd[#cmd + 1] = q(k .. "=" .. text(args[k])) end
  local line = table.concat(cmd, " ")
  local rc, out = M.sh(line)
  if rc ~= 0 and not opts.fail then
    error(string.format("tentacle.spec: %s exited with status %s:\n%s", line, tostring(rc), out), 2)
  end
  local dir = args.out or args.resume
  local r = {status = rc, output = out, dir = dir}
  if M.read(dir .. "/params.json") then r.params = M.json(dir .. "/params.json") end
  if M.read(dir .. "/summary.json") then r.summary = M.json(dir .. "/summary.json") end
  if M.read(dir .. "/series.csv") then r.series, r.columns = M.csv(dir .. "/series.csv") end
  return r
end

-- assert.error_contains(fn, text ...): fn() raises an error whose message
-- (tostring) contains every text, literally; returns the message
local has_luassert, luassert = pcall(require, "luassert")
if has_luassert then
  local say = require "say"
  luassert:register("assertion", "error_contains", function(_, arguments)
    local ok, err = pcall(arguments[1])
    local msg = ok and "(no error)" or tostring(err)
    local missing = {}
    for i = 2, arguments.n do
      local want = tostring(arguments[i])
      if not msg:find(want, 1, true) then missing[#missing + 1] = want end
    end
    local wants = {}
    for i = 2, arguments.n do wants[#wants + 1] = tostring(arguments[i]) end
    -- the failure message shows the texts wanted, then the error got
    arguments[1], arguments[2], arguments.n = table.concat(wants, "\n"), msg, 2
    arguments.nofmt = {true, true}
    return not ok and #missing == 0, {msg}
  end, "assertion.error_contains.positive", "assertion.error_contains.negative")
  say:set("assertion.error_contains.positive",
          "Expected an error whose message contains:\n%s\nGot:\n%s")
  say:set("assertion.error_contains.negative",
          "Expected no error whose message contains:\n%s\nGot:\n%s")
end

return M
