-- analysis on a frame the overexpression protocol grew (tests/data/README.md):
-- the Lua view of the charges and of the tube detector's branches
local tentacle = require "tentacle"
local T = require "check"
local sim = tentacle.hydra{n = 1000}
T.eq(sim:size(), 1000, "a sim of the frame's size")
assert(sim:restore(T.src .. "/tests/data/overexpress_n1000_41k.tt"))
local q, total, warn = sim:charges()
T.eq(total, 2, "total charge exactly 2")
T.eq(warn, nil, "no face above 1/2")
local sum = 0
for _, x in ipairs(q) do
  T.ok(x == 0 or x == 0.5 or x == -0.5, "face charge " .. x)
  sum = sum + x
end
T.eq(sum, 2, "faces sum to the total")
-- the whole surface is tubular: split into arms, each with a +1 tip
local tubes = sim:tubes{c_ref = 1}
T.ok(#tubes >= 5, "arms of the network: " .. #tubes)
local roots = 0
for i, t in ipairs(tubes) do
  T.ok(2 * t.nv < sim:size(), "tube " .. i .. " holds less than half the surface")
  T.ok(t.radius >= 1 and t.radius <= 2.6 and t.radius_c1 >= 1 and t.radius_c1 <= 2.6,
    string.format("tube %d radii %g, %g", i, t.radius, t.radius_c1))
  if t.parent then
    T.ok(t.parent >= 1 and t.parent <= #tubes and t.parent ~= i, "parent in the list")
  else
    roots = roots + 1
  end
end
T.ok(roots >= 1, "at least one tube stands on the rest")
-- without the branch split the network is one tube
local one = sim:tubes{c_ref = 1, branch = 1e9}
T.eq(#one, 1, "branch = 1e9: one tube")
T.raises(function() sim:tubes{branch = -1} end, "option 'branch'")
T.done("analysis frames")
