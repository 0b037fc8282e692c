--[[ protocheck.lua: run a protocol in this process (as stock lua would:
global arg holds the script and its name=value arguments) and return what
the script returns (protocols end with `return sim, Z, P`) ]]
local tspec = require "tentacle.spec"
local E = require "testenv"
local assert = require "luassert"
local M = {}

-- luacheck: globals arg (a protocol run in this process reads its arguments there)
-- (tag: a suffix of the output directory, for specs run alongside)
function M.run(name, args, tag)
  local path = E.src .. "/protocols/" .. name .. ".lua"
  arg = {[0] = path}
  for i, a in ipairs(args) do arg[i] = a end
  arg[#arg + 1] = "out=" .. E.tmp .. "/proto-" .. name .. (tag and "-" .. tag or "")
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

-- the largest distance of a director of sel from the unit tangent
-- projection of p(i) (a direction {x, y, z}) on its vertex's normal
function M.held_error(sim, sel, p)
  local d, w = sim:directors(), 0
  for _, i in ipairs(sel:indices()) do
    local n, q = sim:vertex(i).normal, p(i)
    local c = q[1] * n[1] + q[2] * n[2] + q[3] * n[3]
    local t = {q[1] - c * n[1], q[2] - c * n[2], q[3] - c * n[3]}
    local l = math.sqrt(t[1] ^ 2 + t[2] ^ 2 + t[3] ^ 2)
    for k = 1, 3 do w = math.max(w, math.abs(d[3 * i - 3 + k] - t[k] / l)) end
  end
  return w
end

--[[ check a run with trunk_directors=held (seed and n as built): the body
is what is held, nothing held is pinned, the flat foot's held directions
are its radial start, every held director is within 1e-9 of the
projection of (0, 0, 1) (cylinder and rim) or of its held direction
(flat foot), held vertices moved, the running energy is the full one ]]
function M.check_held(sim, Z, P)
  local tentacle = require "tentacle"
  local held = sim:held()
  assert.is_truthy(#held > 0 and held == Z.body, "the body is what is held")
  assert.are.equal(0, #(held * sim:pinned()), "no held vertex is pinned")
  local frozen, foot = sim:directors("frozen"), Z.foot * held
  assert.is_truthy(#foot > 20, "the flat foot is held")
  local fresh = tentacle.hydra{n = P.n, length_ratio = P.length_ratio, seed = P.seed}
  local x0, x, moved = fresh:positions(), sim:positions(), 0
  fresh:close()
  for _, i in ipairs(foot:indices()) do
    local r = math.sqrt(x0[3 * i - 2] ^ 2 + x0[3 * i - 1] ^ 2)
    if r > 1e-9 then
      local radial = (frozen[3 * i - 2] * x0[3 * i - 2] + frozen[3 * i - 1] * x0[3 * i - 1]) / r
      assert.is_truthy(radial > 0.9, "foot vertex " .. i .. " held radially: " .. radial)
    end
  end
  local e_axis = M.held_error(sim, held - Z.foot, function() return {0, 0, 1} end)
  local e_foot = M.held_error(sim, foot, function(i)
    return {frozen[3 * i - 2], frozen[3 * i - 1], frozen[3 * i]}
  end)
  assert.is_truthy(e_axis < 1e-9, "cylinder directors on the projected axis: " .. e_axis)
  assert.is_truthy(e_foot < 1e-9, "foot directors on their projection: " .. e_foot)
  for _, i in ipairs(held:indices()) do
    if x0[3 * i] ~= x[3 * i] then moved = moved + 1 end
  end
  assert.is_truthy(moved > 0.9 * #held, "held vertices shift: " .. moved .. " of " .. #held)
  local full, run = sim:energy_full().total, sim:energy().total
  assert.near(full, run, 1e-8 * math.abs(full), "running energy = full recomputation")
end

function M.series_rows(P)
  local s = tspec.read(P.out .. "/series.csv")
  assert.is_truthy(s, "series.csv written")
  local rows = 0
  for _ in s:gmatch("\n") do rows = rows + 1 end
  return rows - 1, s
end

return M
