-- test_branch.lua: branching a run (tentacle run PROTOCOL
-- from=DIR/checkpoint.tt out=NEW name=value). A branch starts from the
-- parent's state (its first frame is the parent's frame at the branch
-- point, byte for byte), with its own parameters in effect (read back
-- from its checkpoint), its own seed (same seed: the same branch bit for
-- bit, also on two threads and across a resume; another seed: another
-- trajectory), and params.json naming the parent. A mesh-defining
-- parameter, a missing or corrupt checkpoint and the parent's directory
-- as out= are refused with a message naming the cause.
local tspec = require "tentacle.spec"
local tentacle = require "tentacle"
local E = require "testenv"

describe("branch", function()
  local H = tspec.quote(tspec.host)
  local tmp = E.tmp .. "/branch"
  os.execute("rm -rf " .. tspec.quote(tmp) .. " && mkdir -p " .. tspec.quote(tmp))

  local function run(proto, args)
    return tspec.sh(H .. " run " .. tspec.quote(E.src .. "/protocols/" .. proto .. ".lua") ..
                    " quiet=1 " .. args)
  end
  local state = E.checkpoint_state  -- the state sections of a checkpoint
  -- a sim holding the state of checkpoint path (a hydra of n = 200)
  local function load(path)
    local sim = tentacle.hydra{n = 200}
    assert(sim:restore(path))
    return sim
  end

  local parent = tmp .. "/parent"
  local ckpt = parent .. "/checkpoint.tt"
  local base = "equilibrate=0 sweeps=40 sample_every=10 frame_every=20 "
  setup(function()
    local rc, out = run("aster", "n=200 equilibrate=20 sweeps=60 sample_every=20 frame_every=40 " ..
                        "checkpoint_every=40 out=" .. parent)
    assert.are.equal(0, rc, out)
  end)

  it("starts from the parent's state and names it in params.json", function()
    local dir = tmp .. "/same"
    local rc, out = run("aster", base .. "from=" .. ckpt .. " out=" .. dir)
    assert.are.equal(0, rc, out)
    -- the branch point: the parent's last frame, byte for byte
    assert.are.equal(tspec.read(parent .. "/frames/frame_00000080.vtu"),
                     tspec.read(dir .. "/frames/frame_00000080.vtu"), "the first frame")
    local rows = tspec.csv(dir .. "/series.csv")
    assert.are.equal(90, math.tointeger(tonumber(rows[1].sweep)), "sweeps continue the parent's")
    assert.are.equal(120, math.tointeger(tonumber(rows[#rows].sweep)))
    local rec = tspec.json(dir .. "/params.json")
    assert.is_table(rec.parent, "params.json's parent")
    assert.are.equal(parent, rec.parent.dir)
    assert.are.equal(ckpt, rec.parent.checkpoint)
    assert.are.equal(80, rec.parent.sweep)
    assert.are.equal(1, rec.parent.seed)
    assert.are.equal("aster", rec.parent.identity.protocol)
    assert.are.equal("60", rec.parent.identity.sweeps, "the parent's identity")
    assert.are.equal(2, rec.seed, "default seed: the parent's + 1")
    assert.are.equal(2, rec.params.seed.value)
    assert.are.equal(40, rec.params.sweeps.value, "the branch's own schedule")
    assert.are.equal(200, rec.params.n.value, "the parent's values unless given")
    local sm = tspec.json(dir .. "/summary.json")
    assert.are.equal(120, sm.sweeps, "summary: the sweep count")
    assert.are.equal(40, sm.invocation.sweeps, "summary: the branch's sweeps")
    assert.is_true(sm.complete)
  end)

  it("has the changed parameters in effect", function()
    local dir = tmp .. "/changed"
    local rc, out = run("aster", base .. "from=" .. ckpt .. " out=" .. dir ..
                        " c_perp=0.5 kappa=4 mu_n=20 f_switch=0.2")
    assert.are.equal(0, rc, out)
    local old, new = load(ckpt), load(dir .. "/checkpoint.tt")
    local lab, kap = new:values("label"), new:values("kappa")
    local okap = old:values("kappa")
    local con, cp, act, mem = new:values("c_perp_on"), new:values("c_perp"), new:values("active"),
                              new:values("member")
    local ncap, nact = 0, 0
    for i = 1, new:size() do
      -- cap 2: kappa, body 3 and head 5: body_ratio (100) x kappa
      local want = lab[i] == 2 and 4 or 400
      assert.are.equal(want, kap[i], "kappa of vertex " .. i)
      assert.are.equal(want * 2.5, okap[i], "the parent's kappa of vertex " .. i)
      assert.are.equal(0.5, con[i], "c_perp_on of vertex " .. i)
      if mem[i] then
        assert.are.equal(act[i] and 0.5 or 0, cp[i], "c_perp of zone vertex " .. i)
        if act[i] then nact = nact + 1 end
      end
      if lab[i] == 2 then ncap = ncap + 1 end
    end
    assert.is_true(ncap > 0 and nact > 0, "cap and active vertices")
    local a, oa = new:activity_info(), old:activity_info()
    assert.are.equal(20 / a.n, a.mu, "mu = mu_n / N")
    assert.are.equal(50 / oa.n, oa.mu, "the parent's mu")
    assert.are.equal(0.2, a.f_switch)
    -- and its energy agrees with a recomputation
    local e, f = new:energy(), new:energy_full()
    assert.is_true(math.abs(e.total - f.total) <= 1e-8 * math.abs(f.total), "running total")
  end)

  it("repeats with the same seed and differs with another", function()
    local function branch(name, args)
      local dir = tmp .. "/" .. name
      local rc, out = run("aster", base .. "from=" .. ckpt .. " out=" .. dir .. " " .. args)
      assert.are.equal(0, rc, out)
      return dir
    end
    local a, b = branch("s7a", "seed=7"), branch("s7b", "seed=7")
    local c = branch("s8", "seed=8")
    assert.are.equal(tspec.read(a .. "/series.csv"), tspec.read(b .. "/series.csv"), "seed 7 twice")
    assert.is_true(state(a .. "/checkpoint.tt") == state(b .. "/checkpoint.tt"), "seed 7: state")
    assert.are_not.equal(tspec.read(a .. "/series.csv"), tspec.read(c .. "/series.csv"), "seed 8")
    assert.is_false(state(a .. "/checkpoint.tt") == state(c .. "/checkpoint.tt"), "seed 8: state")
    local t1, t2 = branch("t2a", "seed=7 threads=2"), branch("t2b", "seed=7 threads=2")
    assert.are.equal(tspec.read(t1 .. "/series.csv"), tspec.read(t2 .. "/series.csv"), "threads=2")
    assert.are_not.equal(tspec.read(a .. "/series.csv"), tspec.read(t1 .. "/series.csv"))
    -- a branch stopped and resumed ends as one run through
    local s = branch("stopped", "seed=7 stop_after=20")
    local rc, out = run("aster", "resume=" .. s)
    assert.are.equal(0, rc, out)
    assert.are.equal(tspec.read(a .. "/series.csv"), tspec.read(s .. "/series.csv"), "resumed")
    assert.is_true(state(a .. "/checkpoint.tt") == state(s .. "/checkpoint.tt"), "resumed: state")
    assert.are.equal(80, tspec.json(s .. "/params.json").parent.sweep, "resumed: parent kept")
  end)

  it("branches a vesicle with another kappa", function()
    local p = tmp .. "/ves"
    local rc, out = run("vesicle", "nu=4 sweeps=30 sample_every=10 out=" .. p)
    assert.are.equal(0, rc, out)
    rc, out = run("vesicle", "from=" .. p .. "/checkpoint.tt kappa=3 sweeps=20 out=" .. p .. "-b")
    assert.are.equal(0, rc, out)
    local sim = tentacle.icosphere{nu = 4}
    assert(sim:restore(p .. "-b/checkpoint.tt"))
    for i, k in ipairs(sim:values("kappa")) do assert.are.equal(3, k, "kappa of vertex " .. i) end
    assert.are.equal(50, sim:sweeps())
  end)

  it("refuses what a branch cannot do", function()
    local function refused(args, what)
      local rc, out = run("aster", args)
      assert.are.equal(1, rc, out)
      assert.is_truthy(out:find(what, 1, true), out)
    end
    refused("from=" .. ckpt .. " n=300 out=" .. tmp .. "/r1",
            "parameter 'n' cannot change in a branch")
    refused("from=" .. ckpt .. " defect=ring out=" .. tmp .. "/r2",
            "parameter 'defect' cannot change in a branch")
    refused("from=" .. parent .. "/none.tt out=" .. tmp .. "/r3",
            "cannot branch from '" .. parent .. "/none.tt': ")
    refused("from=" .. ckpt .. " out=" .. parent, "needs an out= of its own")
    refused("from=" .. ckpt .. " overwrite=1 out=" .. tmp .. "/../branch/parent",
            "needs an out= of its own")
    assert.is_truthy(tspec.read(ckpt), "the parent's checkpoint is still there")
    refused("from=" .. ckpt .. " resume=" .. parent, "cannot be combined with resume=DIR")
    -- a truncated checkpoint beside its params.json
    local bad = tmp .. "/bad"
    os.execute("mkdir -p " .. tspec.quote(bad))
    local d = tspec.read(ckpt)
    local f = assert(io.open(bad .. "/checkpoint.tt", "wb"))
    f:write(d:sub(1, #d // 2))
    f:close()
    f = assert(io.open(bad .. "/params.json", "wb"))
    f:write(tspec.read(parent .. "/params.json"))
    f:close()
    refused("from=" .. bad .. "/checkpoint.tt out=" .. tmp .. "/r4", "corrupt checkpoint")
    -- a checkpoint without its run's params.json
    os.remove(bad .. "/params.json")
    refused("from=" .. bad .. "/checkpoint.tt out=" .. tmp .. "/r5",
            "cannot branch from '" .. bad .. "/checkpoint.tt': ")
  end)
end)
