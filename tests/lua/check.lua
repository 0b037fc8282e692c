--[[ check.lua: assertions for the Lua tests (run under stock lua5.4 with
LUA_CPATH at the built module; ctest sets TENTACLE_HOST, TENTACLE_SRC and
TENTACLE_TMP). A failed check raises with the caller's line. ]]
local M = {}

M.host = os.getenv("TENTACLE_HOST") or "tentacle"
M.src = os.getenv("TENTACLE_SRC") or "."
M.tmp = os.getenv("TENTACLE_TMP") or "/tmp/tentacle-lua-tests"
os.execute("mkdir -p '" .. M.tmp .. "'")

local function fail(msg, level) error(msg, (level or 1) + 2) end

function M.ok(c, msg) if not c then fail("check failed: " .. (msg or "?")) end return c end

function M.eq(a, b, msg)
  if a ~= b then
    fail(string.format("%s: expected %s, got %s", msg or "eq", tostring(b), tostring(a)))
  end
end

function M.near(a, b, tol, msg)
  if not (math.abs(a - b) <= tol) then
    fail(string.format("%s: |%.17g - %.17g| > %g", msg or "near", a, b, tol))
  end
end

-- fn(...) must raise an error whose message contains every plain text given
function M.raises(fn, ...)
  local ok, err = pcall(fn)
  if ok then fail("expected an error, none raised") end
  err = tostring(err)
  for _, want in ipairs{...} do
    if not err:find(want, 1, true) then
      fail(string.format("error %q does not contain %q", err, want))
    end
  end
  return err
end

-- run a shell command; returns exit code and combined output
function M.sh(cmd)
  local p = io.popen(cmd .. " 2>&1; echo \"__rc=$?\"")
  local out = p:read("a")
  p:close()
  local rc = tonumber(out:match("__rc=(%d+)%s*$"))
  return rc, out:gsub("__rc=%d+%s*$", "")
end

function M.read(path)
  local f = io.open(path, "r")
  if not f then return nil end
  local s = f:read("a")
  f:close()
  return s
end

function M.done(name) print("ok " .. name) end

return M
