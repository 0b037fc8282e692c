-- test_stage_hooks.lua: run.run's on_stage_start / on_stage_end and
-- opts.state, the protocol's table kept in the checkpoint. A protocol
-- whose stage-start hook changes the sim (doubles the temperature) and
-- whose sweep hook acts once (a line in actions.log, a flag in state)
-- gives, stopped anywhere (mid-stage, at the stage boundary, after the
-- one-shot action) and resumed, the same series.csv and the same
-- actions, each once, as an uninterrupted run.
local tspec = require "tentacle.spec"
local E = require "testenv"

local PROTOCOL = [[
local tentacle = require "tentacle"
local run = require "tentacle.run"
local decl = {
  protocol = "hooked", about = "stage hooks and kept state",
  {"sweeps", "integer", 200, "sweeps", "second stage", min = 0},
  {"sample_every", "integer", 10, "sweeps", "sampling interval", min = 1},
}
for _, d in ipairs(run.params()) do decl[#decl + 1] = d end
local P = tentacle.params(decl)
local sim = tentacle.icosphere{nu = 4, seed = P.seed}
sim:set_vertex(sim:all(), {kappa = 10})
local function act(line)
  local f = assert(io.open(P.out .. "/actions.log", "a"))
  f:write(line, "\n")
  f:close()
end
local S = {starts = 0, once = false}
run.run(sim, {params = P, state = S,
  stages = {{name = "cold", sweeps = 100, activity = false},
            {name = "hot", sweeps = P.sweeps, activity = false}},
  on_stage_start = function(s, st)
    S.starts = S.starts + 1
    s:set{temperature = 2 * s:get().temperature}
    act(string.format("start %s at %d, T = %g", st.name, s:sweeps(), s:get().temperature))
  end,
  on_stage_end = function(s, st) act(string.format("end %s at %d", st.name, s:sweeps())) end,
  hooks = {{every = 10, fn = function(s)
    if not S.once and s:sweeps() >= 150 then
      S.once = true
      act("once at " .. s:sweeps())
    end
  end}},
  summary = function(summary) summary.starts, summary.once = S.starts, S.once end})
return sim, P
]]

describe("stage hooks", function()
  local H = tspec.quote(tspec.host)
  local tmp = E.tmp .. "/stage-hooks"
  os.execute("rm -rf " .. tspec.quote(tmp) .. " && mkdir -p " .. tspec.quote(tmp))
  local proto = tmp .. "/hooked.lua"
  local f = assert(io.open(proto, "w"))
  f:write(PROTOCOL)
  f:close()
  local function run(args)
    return tspec.sh(H .. " run " .. tspec.quote(proto) .. " quiet=1 " .. args)
  end

  it("runs each stage's hooks once, across resume", function()
    local rc, out = run("frame_every=0 out=" .. tmp .. "/full")
    assert.are.equal(0, rc, out)
    local actions = tspec.read(tmp .. "/full/actions.log")
    assert.are.equal("start cold at 0, T = 2\nend cold at 100\nstart hot at 100, T = 4\n" ..
                     "once at 150\nend hot at 300\n", actions)
    local sm = tspec.json(tmp .. "/full/summary.json")
    assert.are.equal(2, sm.starts, "state: two stage starts")
    assert.are.equal(true, sm.once, "state: the flag")
    local series = tspec.read(tmp .. "/full/series.csv")
    for _, stop in ipairs{50, 100, 120, 170} do
      local dir = tmp .. "/stop" .. stop
      rc, out = run("frame_every=0 checkpoint_every=0 checkpoint_seconds=0 stop_after=" .. stop ..
                    " out=" .. dir)
      assert.are.equal(0, rc, out)
      rc, out = run("resume=" .. dir)
      assert.are.equal(0, rc, out)
      assert.are.equal(actions, tspec.read(dir .. "/actions.log"), "stop_after=" .. stop .. ": actions")
      assert.are.equal(series, tspec.read(dir .. "/series.csv"), "stop_after=" .. stop .. ": series")
      sm = tspec.json(dir .. "/summary.json")
      assert.are.equal(2, sm.starts, "stop_after=" .. stop .. ": starts")
      assert.is_true(sm.complete, "stop_after=" .. stop .. ": complete")
    end
  end)
end)
