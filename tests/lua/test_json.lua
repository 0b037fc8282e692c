-- test_json.lua: tentacle.write_json / read_json (bindings/module/ljson.lua over
-- dkjson) give back every number exactly: the same bits and the same Lua
-- type (integer or float), for chosen hard cases and for random bit
-- patterns; and a text nested deeper than the limit is refused cleanly.
-- The expected values are the ones written (an exact comparison of their
-- IEEE bits, string.pack "<d"), not earlier output of the program.
local E = require "testenv"
local tentacle = require "tentacle"

describe("json", function()
  it("round-trips every number exactly and refuses bad nesting", function()
    local path = E.tmp .. "/json_roundtrip.json"

    local function bits(x)
      if math.type(x) == "integer" then return "i" .. string.pack("<i8", x) end
      return "f" .. string.pack("<d", x)
    end

    local function show(x)
      return string.format("%s %s", math.type(x), math.type(x) == "float" and
                           string.format("%a", x) or string.format("%d", x))
    end

    local function roundtrip(list, what)
      assert.is_truthy(tentacle.write_json(path, {list = list}), what .. ": write_json")
      local back = assert(tentacle.read_json(path))
      assert.are.equal(#list, #back.list, what .. ": count")
      for i, x in ipairs(list) do
        local y = back.list[i]
        if bits(x) ~= bits(y) then
          error(string.format("%s: entry %d: wrote %s, read %s", what, i, show(x), show(y)), 0)
        end
      end
    end

    -- 1. the hard cases: short decimals that are not exact in binary, the
    -- smallest subnormal, the largest double, negative zero, integral floats
    -- (10.0 must stay a float), integers at and beyond 2^53 (exact as
    -- integers, rounded as floats), the 64-bit integer limits
    local cases = {0.1, 1 / 3, 2 / 3, 1e-300, 5e-324, 2.2250738585072014e-308, 1e308,
                   1.7976931348623157e308, -0.0, 0.0, 10.0, -3.0, 1e15, 1e16, 1e17, 123456789.0,
                   2.0 ^ 53, 2.0 ^ 53 + 2, 2.0 ^ 63, 2.0 ^ 64, -2.0 ^ 70, math.pi, -math.pi,
                   0, 1, -1, 1 << 53, (1 << 53) + 1, (1 << 60) + 7, math.maxinteger,
                   math.mininteger, 4294967295, 0.30000000000000004, 1e-7, 123.456e-200}
    roundtrip(cases, "hard cases")

    -- 2. random doubles from random 64-bit patterns (every exponent, the
    -- subnormals included; NaN and infinities are written as null and left
    -- out), and random integers over the whole 64-bit range
    math.randomseed(17)
    local doubles, ints = {}, {}
    while #doubles < 3000 do
      local x = string.unpack("<d", string.pack("<i8", math.random(math.mininteger, math.maxinteger)))
      if x == x and x ~= math.huge and x ~= -math.huge then doubles[#doubles + 1] = x end
    end
    for i = 1, 1000 do ints[i] = math.random(math.mininteger, math.maxinteger) end
    -- and doubles of ordinary size (parameter-like values)
    for _ = 1, 1000 do doubles[#doubles + 1] = (math.random() - 0.5) * 10 ^ math.random(-8, 8) end
    roundtrip(doubles, "random doubles")
    roundtrip(ints, "random integers")

    -- 3. non-finite numbers are written as null (nil back)
    assert.is_truthy(tentacle.write_json(path, {a = 1 / 0, b = -1 / 0, c = 0 / 0, d = 1}), "non-finite")
    local nf = assert(tentacle.read_json(path))
    assert.is_truthy(nf.a == nil and nf.b == nil and nf.c == nil and nf.d == 1, "non-finite numbers read as nil")

    -- 4. strings with every byte but NUL's neighbours survive too
    local bytes = {}
    for b = 1, 255 do bytes[#bytes + 1] = string.char(b) end
    local s = table.concat(bytes) .. "\0end"
    assert.is_truthy(tentacle.write_json(path, {s = s, u = "\u{2028}\u{1F600}\u{AD}"}), "strings")
    local st = assert(tentacle.read_json(path))
    assert.are.equal(s, st.s, "all bytes") assert.are.equal("\u{2028}\u{1F600}\u{AD}", st.u, "escaped code points")

    -- 5. reading: 65 levels of nesting are read, 66 and 100000 refused with a
    -- message (no stack overflow); text after the value is refused
    local function nested(d)
      local f = assert(io.open(path, "w"))
      f:write(string.rep("[", d), "1", string.rep("]", d))
      f:close()
      return tentacle.read_json(path)
    end
    local v = nested(65)
    local d = 0
    while type(v) == "table" do d = d + 1 v = v[1] end
    assert.are.equal(65, d, "65 levels read")
    for _, n in ipairs{66, 100000} do
      local ok, err = nested(n)
      assert.is_truthy(ok == nil and err:find("not valid JSON (nested too deeply)", 1, true), tostring(err))
    end
    local f = assert(io.open(path, "w")) f:write('{"a": 1} 2') f:close()
    local ok, err = tentacle.read_json(path)
    assert.is_truthy(ok == nil and err:find("text after the value", 1, true), tostring(err))
    ok, err = tentacle.read_json(E.tmp .. "/no/such.json")
    assert.is_truthy(ok == nil and err == E.tmp .. "/no/such.json: No such file or directory", tostring(err))
  end)
end)
