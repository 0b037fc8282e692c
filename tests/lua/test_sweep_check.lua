-- test_sweep_check.lua: tentacle sweep checks every task before anything
-- starts and counts the failing tasks exactly, whichever task fails first
-- (a bad first grid point, a bad seed, several bad values).
local tspec = require "tentacle.spec"
local E = require "testenv"

describe("sweep check", function()
  local H = "'" .. tspec.host .. "'"
  local ves = "'" .. E.src .. "/protocols/vesicle.lua'"
  local two = "'" .. E.src .. "/tests/lua/fixtures/seed_from_two.lua'"
  local tmp = E.tmp .. "/sweep_check"
  os.execute("rm -rf '" .. tmp .. "' && mkdir -p '" .. tmp .. "'")

  -- the exit status, the first offending task's text and the count of
  -- the others in the refusal
  local function refused(args)
    local rc, out = tspec.sh(H .. " sweep " .. args .. " out=" .. tmp .. "/s")
    assert.are.equal(nil, tspec.read(tmp .. "/s/sweep.json"), "nothing written\n" .. out)
    return rc, out, tonumber(out:match("and (%d+) more tasks fail the check")) or 0
  end

  it("counts the failing tasks when the first grid point fails", function()
    -- 3 kappas x 2 seeds: the two tasks of kappa = -1 fail, not all six
    local rc, out, more = refused(ves .. " kappa=-1,5,10 nu=4 seeds=1-2")
    assert.are.equal(1, rc, out)
    assert.is_truthy(out:find("task 0 (kappa=-1 nu=4 seed=1): parameter 'kappa' must be in " ..
                              "[0, inf], got -1", 1, true), out)
    assert.are.equal(1, more, out)
    -- two bad kappas among six, one seed: one more, not five
    rc, out, more = refused(ves .. " kappa=-1,-2,1,2,3,4 nu=4")
    assert.are.equal(1, rc, out)
    assert.are.equal(1, more, out)
    -- one bad task: no count
    rc, out = refused(ves .. " kappa=5,-1 nu=4")
    assert.are.equal(1, rc, out)
    assert.is_truthy(out:find("task 1 (kappa=-1 nu=4 seed=1)", 1, true), out)
    assert.is_falsy(out:find("more tasks", 1, true), out)
  end)

  it("counts the tasks of a bad seed, the first seed bad too", function()
    -- seeds 1-3 with seeds from 2: seed 1 fails with every kappa; kappa = -1
    -- fails with every seed: 2 + 3 - 1 = 4 of 6 tasks
    local rc, out, more = refused(two .. " kappa=5,-1 seeds=1-3")
    assert.are.equal(1, rc, out)
    assert.is_truthy(out:find("task 0 (kappa=5 seed=1): parameter 'seed' must be in", 1, true), out)
    assert.are.equal(3, more, out)
    -- every task bad: all counted
    rc, out, more = refused(two .. " kappa=-1,-2 seeds=1")
    assert.are.equal(1, rc, out)
    assert.are.equal(1, more, out)
  end)
end)
