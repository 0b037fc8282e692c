-- test_extend.lua: extending a run (resume=DIR more=K, or sweeps= larger
-- than recorded). A finished run extended by K sweeps ends bit for bit
-- where a run given the longer schedule from the start does: the state
-- sections of the final checkpoint, series.csv, the observables' logs,
-- the frames and run.pvd; params.json records the extension; a resume
-- cannot shorten a run, and more= needs resume=.
local tspec = require "tentacle.spec"
local E = require "testenv"

describe("extend", function()
  local H = tspec.quote(tspec.host)
  local tmp = E.tmp .. "/extend"
  os.execute("rm -rf " .. tspec.quote(tmp) .. " && mkdir -p " .. tspec.quote(tmp))

  local state = E.checkpoint_state  -- the state sections of a checkpoint
  local function ls(dir)
    local p = io.popen("ls " .. tspec.quote(dir))
    local t = p:read("a")
    p:close()
    return t
  end
  local function same(a, b, logs, what)
    assert.is_true(state(a .. "/checkpoint.tt") == state(b .. "/checkpoint.tt"), what .. ": state")
    for _, f in ipairs{"series.csv", "run.pvd", table.unpack(logs)} do
      assert.are.equal(tspec.read(a .. "/" .. f), tspec.read(b .. "/" .. f), what .. ": " .. f)
    end
    assert.are.equal(ls(a .. "/frames"), ls(b .. "/frames"), what .. ": frames")
    local sm = tspec.json(b .. "/summary.json")
    assert.is_true(sm.complete, what .. ": complete")
  end
  local function run(proto, args)
    return tspec.sh(H .. " run " .. tspec.quote(E.src .. "/protocols/" .. proto .. ".lua") ..
                    " quiet=1 " .. args)
  end

  it("continues a finished vesicle run as the longer run", function()
    local base = "nu=4 sample_every=20 frame_every=40 "
    local rc, out = run("vesicle", base .. "sweeps=200 out=" .. tmp .. "/long")
    assert.are.equal(0, rc, out)
    for _, how in ipairs{"more=70", "sweeps=200"} do
      local dir = tmp .. "/ext-" .. how:gsub("=", "")
      rc, out = run("vesicle", base .. "sweeps=130 out=" .. dir)
      assert.are.equal(0, rc, out)
      assert.is_truthy(tspec.read(dir .. "/frames/frame_00000130.vtu"), "the old end's frame")
      rc, out = run("vesicle", "resume=" .. dir .. " " .. how)
      assert.are.equal(0, rc, out)
      same(tmp .. "/long", dir, {}, how)
      local rec = tspec.json(dir .. "/params.json")
      assert.are.equal(1, #rec.extended, how .. ": one extension")
      assert.are.equal(70, rec.extended[1].more, how .. ": by 70 sweeps")
      assert.are.equal(130, rec.params.sweeps.value, how .. ": the recorded sweeps")
      assert.are.equal(200, tspec.json(dir .. "/summary.json").sweeps, how .. ": sweeps done")
      -- a second resume changes nothing; a shorter schedule is refused
      rc, out = run("vesicle", "resume=" .. dir)
      assert.are.equal(0, rc, out)
      same(tmp .. "/long", dir, {}, how .. ", resumed again")
      rc, out = run("vesicle", "resume=" .. dir .. " sweeps=150")
      assert.are.equal(1, rc, out)
      assert.is_truthy(out:find("cannot shorten", 1, true), out)
    end
    -- an extension twice, the second of a run stopped in it
    local dir = tmp .. "/twice"
    rc, out = run("vesicle", base .. "sweeps=100 out=" .. dir)
    assert.are.equal(0, rc, out)
    rc, out = run("vesicle", "resume=" .. dir .. " more=50 stop_after=120")
    assert.are.equal(0, rc, out)
    rc, out = run("vesicle", "resume=" .. dir .. " more=50")
    assert.are.equal(0, rc, out)
    same(tmp .. "/long", dir, {}, "twice")
    assert.are.equal(2, #tspec.json(dir .. "/params.json").extended, "twice: two extensions")
  end)

  it("continues a hydra run with its observables' logs", function()
    local base = "n=200 equilibrate=20 sample_every=10 frame_every=25 "
    local rc, out = run("aster", base .. "sweeps=90 out=" .. tmp .. "/aster-long")
    assert.are.equal(0, rc, out)
    rc, out = run("aster", base .. "sweeps=50 out=" .. tmp .. "/aster-ext")
    assert.are.equal(0, rc, out)
    rc, out = run("aster", "resume=" .. tmp .. "/aster-ext more=40")
    assert.are.equal(0, rc, out)
    same(tmp .. "/aster-long", tmp .. "/aster-ext", {"events.csv", "defects.csv", "tubes.csv"},
         "aster")
  end)

  it("needs resume= for more=", function()
    local rc, out = run("vesicle", "nu=4 sweeps=10 more=5 out=" .. tmp .. "/bad")
    assert.are.equal(1, rc, out)
    assert.is_truthy(out:find("more=K extends a run", 1, true), out)
  end)
end)
