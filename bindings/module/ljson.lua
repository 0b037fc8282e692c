--[[
ljson.lua: tentacle.write_json and tentacle.read_json, compiled into the
module (bindings/module/lparams.c loads it). The text is read by dkjson (Debian
lua-dkjson), which also quotes the strings written; the layout and the
numbers are this file's, because a run's record must come back exactly:

- floats are written with 17 significant digits ("%.17g", which every
  double survives: strtod gives back the same bits), an integral one with
  ".0" (10.0, not 10) so that it reads back as a float; integers as
  integers (all 64 bits); non-finite numbers as null. dkjson reads a
  number with tonumber, so "10" is an integer again and "10.0" a float.
  (dkjson's own encoder writes tostring's 14 digits: not exact.)
- tables with keys exactly 1..n (n > 0) are arrays, others objects with
  string keys, sorted, one per line indented by two spaces per level; an
  empty table is {} unless its metatable has __json = "array" ([]).
- tables nest at most 64 levels; a table containing itself, a function or
  a userdata raises "json: ..." (a shared, non-cyclic table is fine).
  The text read may nest 65 levels.

Called with nothing; returns {write_json =, read_json = (the module's
functions), write = (write_json without the argument checks, returning
the reason alone as a 4th value), encode =}.
]]
local MAX_DEPTH = 64

local rawlen, rawget, next, type, tostring = rawlen, rawget, next, type, tostring
local getmt = debug and debug.getmetatable or getmetatable
local format, rep, concat, sort = string.format, string.rep, table.concat, table.sort

local dkjson  -- loaded at the first use
local function lib()
  if not dkjson then dkjson = require "dkjson" end
  return dkjson
end

local function fail(msg) error("json: " .. msg, 0) end

local encode_value

local function encode_table(t, depth, seen, out)
  if depth >= MAX_DEPTH then fail(format("tables nested too deeply (at most %d levels)", MAX_DEPTH)) end
  if seen[t] then fail("a table contains itself (a cycle cannot be encoded)") end
  seen[t] = true
  local n, keys = rawlen(t), 0
  for _ in next, t do keys = keys + 1 end
  local mt = getmt(t)
  if keys == 0 and type(mt) == "table" and rawget(mt, "__json") == "array" then
    out[#out + 1] = "[]"
  elseif n > 0 and keys == n then
    out[#out + 1] = "["
    for i = 1, n do
      if i > 1 then out[#out + 1] = ", " end
      encode_value(rawget(t, i), depth + 1, seen, out)
    end
    out[#out + 1] = "]"
  else
    local ks = {}
    for k in next, t do
      if type(k) ~= "string" then fail("object keys must be strings") end
      ks[#ks + 1] = k
    end
    sort(ks)
    local quote = lib().quotestring
    out[#out + 1] = "{"
    local indent = "\n" .. rep(" ", 2 * (depth + 1))
    for i, k in ipairs(ks) do
      out[#out + 1] = (i > 1 and "," or "") .. indent .. quote(k) .. ": "
      encode_value(rawget(t, k), depth + 1, seen, out)
    end
    out[#out + 1] = #ks > 0 and "\n" .. rep(" ", 2 * depth) .. "}" or "}"
  end
  seen[t] = nil  -- a shared (not cyclic) table may appear again
end

encode_value = function(v, depth, seen, out)
  local tv = type(v)
  if v == nil then
    out[#out + 1] = "null"
  elseif tv == "boolean" then
    out[#out + 1] = v and "true" or "false"
  elseif tv == "number" then
    if math.type(v) == "integer" then
      out[#out + 1] = format("%d", v)
    elseif v == v and v > -math.huge and v < math.huge then
      local s = format("%.17g", v)
      if not s:find("[.en]") then s = s .. ".0" end  -- a float stays a float
      out[#out + 1] = s
    else
      out[#out + 1] = "null"
    end
  elseif tv == "string" then
    out[#out + 1] = lib().quotestring(v)
  elseif tv == "table" then
    encode_table(v, depth, seen, out)
  else
    fail(format("cannot encode a %s value", tv))
  end
end

-- the JSON text of v (raises "json: ..." for what JSON cannot hold)
local function encode(v)
  local out = {}
  encode_value(v, 0, {}, out)
  return concat(out)
end

-- the reason after "name: " in an io library message
local function reason(msg, name)
  msg = tostring(msg)
  if name and msg:sub(1, #name + 2) == name .. ": " then return msg:sub(#name + 3) end
  return msg
end

--[[ write(path, value) -> true, or nil, "path: reason", errno, and the
reason alone. Written to path.tmp, then renamed over path; a value JSON
cannot hold raises before anything is written. ]]
local function write(path, value)
  local text = encode(value) .. "\n"
  local tmp = path .. ".tmp"
  local f, err, code = io.open(tmp, "w")
  if not f then return nil, path .. ": " .. reason(err, tmp), code, reason(err, tmp) end
  local ok
  ok, err, code = f:write(text)
  if ok then
    ok, err, code = f:close()
  else
    f:close()
  end
  if ok then ok, err, code = os.rename(tmp, path) end
  if not ok then
    os.remove(tmp)
    return nil, path .. ": " .. reason(err), code, reason(err)
  end
  return true
end

-- tentacle.write_json(path, value) -> true, or nil, message, errno
local function write_json(...)
  local n, path, value = select("#", ...), ...
  if type(path) ~= "string" and type(path) ~= "number" then
    error(format("bad argument #1 to 'tentacle.write_json' (string expected, got %s)",
                 n == 0 and "no value" or type(path)), 2)
  end
  if n < 2 then error("bad argument #2 to 'tentacle.write_json' (value expected)", 2) end
  local ok, msg, code = write(tostring(path), value)
  return ok, msg, code
end

-- the deepest nesting of [ and { in text outside strings, stopping past limit
local function nesting(text, limit)
  local depth, deepest, i = 0, 0, 1
  while true do
    local j = text:find('[%[%]{}"]', i)
    if not j then return deepest end
    local c = text:sub(j, j)
    if c == '"' then  -- skip the string (escaped quotes included)
      local k = j + 1
      while true do
        local q = text:find('["\\]', k)
        if not q then return deepest end
        if text:sub(q, q) == "\\" then k = q + 2 else j = q break end
      end
    elseif c == "[" or c == "{" then
      depth = depth + 1
      if depth > deepest then deepest = depth end
      if deepest > limit then return deepest end
    else
      depth = depth - 1
    end
    i = j + 1
  end
end

--[[ read(path) -> value, or nil and a message ("path: reason", or
"path: not valid JSON (...)"): objects and arrays become tables, null
nil, numbers without a fraction or exponent integers when they fit ]]
local function read_json(path)
  if type(path) ~= "string" and type(path) ~= "number" then
    error(format("bad argument #1 to 'tentacle.read_json' (string expected, got %s)",
                 path == nil and "no value" or type(path)), 2)
  end
  path = tostring(path)
  local f, err = io.open(path, "rb")
  if not f then return nil, path .. ": " .. reason(err, path) end
  local text = f:read("a")
  f:close()
  if not text then return nil, path .. ": read failed" end
  if nesting(text, MAX_DEPTH + 1) > MAX_DEPTH + 1 then
    return nil, format("%s: not valid JSON (nested too deeply)", path)
  end
  local v, pos, msg = lib().decode(text, 1, nil, nil, nil)
  if msg then return nil, format("%s: not valid JSON (%s)", path, msg) end
  if not text:find("^[ \t\r\n]*$", pos) then
    return nil, format("%s: not valid JSON (text after the value at byte %d)", path, pos - 1)
  end
  return v
end

return {write_json = write_json, read_json = read_json, write = write, encode = encode}
