--[[ protocheck.lua: run a protocol in this process (as stock lua would:
global arg holds the script and its name=value arguments) and return what
the script returns (protocols end with `return sim, Z, P`) ]]
local tspec = require "tentacle.spec"
local E = require "testenv"
local assert = require "luassert"
local M = {}

-- luacheck: globals arg (a protocol run in this process reads its arguments there)
function M.run(name, args)
  local path = E.src .. "/protocols/" .. name .. ".lua"
  arg = {[0] = path}
  for i, a in ipairs(args) do arg[i] = a end
  arg[#arg + 1] = "out=" .. E.tmp .. "/proto-" .. name
  arg[#arg + 1] = "overwrite=1"  -- the directory of the previous ctest run
  return dofile(path)
end

-- bitwise equality of entries of the flat 3-vector arrays a and b at the
-- 1-based vertex indices in idx
function M.same_rows(a, b, idx, what)
  for _, i in ipairs(idx) do
    for k = 1, 3 do
      local x, y = a[3 * i - 3 + k], b[3 * i - 3 + k]
      if string.pack("d", x) ~= string.pack("d", y) then
        error(string.format("%s of vertex %d changed: %.17g -> %.17g", what, i, x, y), 2)
      end
    end
  end
end

-- the pinned head after a run is bit-identical to a fresh build's:
-- positions, and the frozen directions set by the head pattern
function M.check_head(sim, Z, P)
  local tentacle = require "tentacle"
  local fresh = tentacle.hydra{n = P.n, length_ratio = P.length_ratio, seed = P.seed}
  fresh:set_terms{aniso = true, ll = true}
  local head = fresh:head{pattern = P.defect}
  local idx = Z.head:indices()
  assert.are.equal(#head, #idx, "head size")
  assert.is_truthy(Z.head == sim:pinned(), "the head is what is pinned")
  M.same_rows(sim:positions(), fresh:positions(), idx, "position")
  M.same_rows(sim:directors("frozen"), fresh:directors("frozen"), idx, "frozen direction")
  fresh:close()
end

function M.series_rows(P)
  local s = tspec.read(P.out .. "/series.csv")
  assert.is_truthy(s, "series.csv written")
  local rows = 0
  for _ in s:gmatch("\n") do rows = rows + 1 end
  return rows - 1, s
end

return M
