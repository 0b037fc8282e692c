--[[ soak.lua: the long soak of issue 16 (scripts/soak runs it; not a
ctest). The full model of the hydra protocols (hydra.build with the
paper's values: anisotropic bending, Lebwohl-Lasher, pinned aster head,
activity on the cap) at n vertices runs `sweeps` sweeps with the activity
on; every `every` sweeps it checks the mesh invariants (sim:check:
tt_mesh_check), the running energy against a full recomputation
(sim:energy_full), finite area, volume and energy, and the activity
count against the active selection. One line per check goes to
soak.csv in out; the last line to stdout gives the totals. Exit 1 at
the first failed check. ]]
local tentacle = require "tentacle"
local hydra = require "tentacle.hydra"
local run = require "tentacle.run"

local P = hydra.declare{
  protocol = "soak",
  about = "long run with invariants and energy drift checked (issue 16)",
  defaults = {n = 2000, sweeps = 1000000, equilibrate = 0, frame_every = 0},
  extra = {
    {"every", "integer", 10000, "sweeps", "interval of the checks", min = 1},
    {"tolerance", "number", 1e-6, "1", "allowed |E_running - E_full| / (1 + |E_full|)", above = 0},
  },
}
local sim = hydra.build(P)
local csv = run.series(P.out .. "/soak.csv", {"sweep", "seconds", "e_running", "e_full",
                                              "drift", "rel_drift", "area", "volume", "nplus"})
local t0 = tentacle.clock()
local checks, worst = 0, 0
local function check(k)
  local ok, why = sim:check()
  if not ok then tentacle.fatal(string.format("soak: sweep %d: the mesh fails its check: %s", k, why)) end
  local e, f = sim:energy().total, sim:energy_full().total
  local drift = e - f
  local rel = math.abs(drift) / (1 + math.abs(f))
  local a, v, act = sim:area(), sim:volume(), sim:activity_info()
  for name, x in pairs{energy = f, area = a, volume = v} do
    if not (x > -math.huge and x < math.huge) then
      tentacle.fatal(string.format("soak: sweep %d: %s is not finite (%s)", k, name, tostring(x)))
    end
  end
  if act and act.nplus ~= #sim:active() then
    tentacle.fatal(string.format("soak: sweep %d: the activity counts %d active, the states %d",
                                 k, act.nplus, #sim:active()))
  end
  if not (rel <= P.tolerance) then
    tentacle.fatal(string.format("soak: sweep %d: energy drift %.3g kT (relative %.3g > %g)",
                                 k, drift, rel, P.tolerance))
  end
  worst = math.max(worst, rel)
  checks = checks + 1
  csv:row{sweep = k, seconds = tentacle.clock() - t0, e_running = e, e_full = f, drift = drift,
          rel_drift = rel, area = a, volume = v, nplus = act and act.nplus or 0}
  if not P.quiet then
    io.stderr:write(string.format("soak: sweep %d  E %.6f  drift %.2e  (%.0f s)\n", k, f, drift,
                                  tentacle.clock() - t0))
  end
end
check(0)
local k = 0
while k < P.sweeps do
  local n = math.min(P.every, P.sweeps - k)
  local done, intr = sim:run{sweeps = n, activity = sim:activity_info() ~= nil}
  k = k + done
  if intr then break end
  check(k)
end
csv:close()
print(string.format("soak: n = %d, %d sweeps in %.0f s, %d checks (every %d sweeps), 0 failed; " ..
                    "largest relative energy drift %.3g (tolerance %g)", sim:size(), k,
                    tentacle.clock() - t0, checks, P.every, worst, P.tolerance))
