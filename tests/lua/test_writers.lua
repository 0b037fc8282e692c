-- test_writers.lua: the run's outputs as writers (tentacle.writers.*).
-- A protocol adds its own writer (the example of docs/protocols.md):
-- its file is written at every sample, its checkpoint entry brings it
-- back on resume= so that a run stopped and resumed writes the same file
-- byte for byte as an uninterrupted one; the standard writers come in
-- their order; a vesicle (no observe writer) leaves no tube or defect
-- logs while a hydra run does.
local tspec = require "tentacle.spec"
local E = require "testenv"

-- the protocol of docs/protocols.md's writer example
local PROTOCOL = [[
local tentacle = require "tentacle"
local run = require "tentacle.run"
local decl = {
  protocol = "mysphere", about = "a Helfrich sphere with an energy log",
  {"nu", "integer", 4, "1", "icosphere frequency", min = 1, max = 100},
  {"sweeps", "integer", 300, "sweeps", "sweeps to run", min = 0},
  {"sample_every", "integer", 10, "sweeps", "sampling interval", min = 1},
}
for _, d in ipairs(run.params()) do decl[#decl + 1] = d end
local P = tentacle.params(decl)
local sim = tentacle.icosphere{nu = P.nu, seed = P.seed}
sim:set_vertex(sim:all(), {kappa = 10})

-- energy.csv: sweep and total energy at every sample, continued on resume
local log
local energy = {key = "energy_rows"}
function energy.open(R)
  log = run.series(R.out .. "/energy.csv", {"sweep", "e_total"},
                   R.resumed and R.saved.energy_rows or nil)
end
function energy.sample(s) log:row{sweep = s:sweeps(), e_total = s:energy().total} end
function energy.state() return log.rows end
function energy.close(_, summary)
  summary.energy_rows = log.rows
  return log:try_close()
end

local writers = run.standard_writers(P)
table.insert(writers, 1, energy)
run.run(sim, {params = P, writers = writers,
              stages = {{name = "run", sweeps = P.sweeps, activity = false}}})
return sim, P
]]

describe("writers", function()
  local H = tspec.quote(tspec.host)
  local tmp = E.tmp .. "/writers"
  os.execute("rm -rf " .. tspec.quote(tmp) .. " && mkdir -p " .. tspec.quote(tmp))
  local proto = tmp .. "/mysphere.lua"
  local f = assert(io.open(proto, "w"))
  f:write(PROTOCOL)
  f:close()
  local function run(args)
    return tspec.sh(H .. " run " .. tspec.quote(proto) .. " quiet=1 " .. args)
  end

  it("runs a protocol's own writer, resumed byte for byte", function()
    local rc, out = run("out=" .. tmp .. "/full")
    assert.are.equal(0, rc, out)
    local full = tspec.read(tmp .. "/full/energy.csv")
    local rows = tspec.csv(tmp .. "/full/energy.csv")
    assert.are.equal(30, #rows, "a row per sample")
    local series = tspec.csv(tmp .. "/full/series.csv")
    for i, r in ipairs(rows) do
      assert.are.equal(series[i].sweep, r.sweep, "sweep of row " .. i)
      assert.are.equal(series[i].e_total, r.e_total, "energy of row " .. i)
    end
    assert.are.equal(30, tspec.json(tmp .. "/full/summary.json").energy_rows, "its summary entry")

    -- stopped after a checkpoint, with a row written past it (as by a
    -- run killed later): the resumed run drops that row and goes on
    rc, out = run("checkpoint_every=100 stop_after=150 out=" .. tmp .. "/part")
    assert.are.equal(0, rc, out)
    local a = assert(io.open(tmp .. "/part/energy.csv", "a"))
    a:write("999,1\n")
    a:close()
    rc, out = run("resume=" .. tmp .. "/part")
    assert.are.equal(0, rc, out)
    assert.are.equal(full, tspec.read(tmp .. "/part/energy.csv"), "energy.csv after resume")
    assert.are.equal(tspec.read(tmp .. "/full/series.csv"), tspec.read(tmp .. "/part/series.csv"),
                     "series.csv after resume")
  end)

  it("lists the standard writers in their order", function()
    local rw = require "tentacle.run"
    local P = {frame_every = 10, checkpoint_every = 10, checkpoint_seconds = 0, quiet = true}
    local list = rw.standard_writers(P)
    assert.are.equal(6, #list)
    assert.are.equal("rows", list[1].key, "series first")
    assert.are.equal("frames", list[2].key, "then frames")
    assert.are.equal(10, list[3].hooks[1].every, "then the checkpoints")
    assert.are.equal(1, list[4].seconds, "then the estimate")
    assert.is_function(list[5].stage_done, "then the progress line")
    assert.is_nil(list[6].fn, "the summary has no hook")
    assert.is_function(list[6].close, "the summary closes")
  end)

  it("leaves no tube or defect logs without the observe writer", function()
    local rc, out = tspec.sh(H .. " run " .. tspec.quote(E.src .. "/protocols/vesicle.lua") ..
                             " nu=4 sweeps=100 sample_every=20 quiet=1 out=" .. tmp .. "/vesicle")
    assert.are.equal(0, rc, out)
    for _, name in ipairs{"tubes.csv", "defects.csv", "events.csv"} do
      assert.is_nil(tspec.read(tmp .. "/vesicle/" .. name), "vesicle: no " .. name)
    end
    assert.is_nil(tspec.json(tmp .. "/vesicle/summary.json").observables, "vesicle: no observables")
    rc, out = tspec.sh(H .. " run " .. tspec.quote(E.src .. "/protocols/aster.lua") ..
                       " n=300 equilibrate=20 sweeps=40 sample_every=20 frame_every=0 quiet=1 out=" ..
                       tmp .. "/aster")
    assert.are.equal(0, rc, out)
    for _, name in ipairs{"tubes.csv", "defects.csv", "events.csv"} do
      assert.is_truthy(tspec.read(tmp .. "/aster/" .. name), "aster: " .. name)
    end
  end)
end)
