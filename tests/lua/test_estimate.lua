-- test_estimate.lua: the run's estimate at its start (tentacle.writers.
-- estimate). Frames and series rows are counted from the schedule
-- (checked against the counts the parameters give by hand), the disk
-- use from the first frame's size; past the free disk (a small figure
-- through TENTACLE_DISK_FREE, or an absurd sweep count against the real
-- one) the run is refused unless force=1, above a tenth of it and above
-- a day of sweeps it warns.
local tspec = require "tentacle.spec"
local E = require "testenv"
local series = require "tentacle.series"

describe("estimate", function()
  local H = tspec.quote(tspec.host)
  local tmp = E.tmp .. "/estimate"
  os.execute("rm -rf " .. tspec.quote(tmp) .. " && mkdir -p " .. tspec.quote(tmp))
  local proto = tspec.quote(E.src .. "/protocols/vesicle.lua")
  local function run(env, args)
    return tspec.sh((env and "TENTACLE_DISK_FREE=" .. env .. " " or "") .. H .. " run " .. proto ..
                    " quiet=1 " .. args)
  end
  local function size(path)
    local f = assert(io.open(path, "rb"))
    local n = f:seek("end")
    f:close()
    return n
  end

  it("refuses a run past the free disk unless force=1", function()
    local dir = tmp .. "/small"
    local rc, out = run(100000, "nu=4 sweeps=2000 frame_every=100 sample_every=50 out=" .. dir)
    assert.are.equal(1, rc, out)
    assert.is_truthy(out:find("which has 100 kB free", 1, true), out)
    assert.is_truthy(out:find("force=1", 1, true), out)
    local est = tspec.json(dir .. "/params.json").derived.estimate
    assert.are.equal(20, est.frames, "frames 100, 200, ..., 2000")
    assert.are.equal(40, est.rows, "a row every 50 of 2000 sweeps")
    local frame = size(dir .. "/frames/frame_00000000.vtu")
    assert.are.equal(20 * frame + 40 * 24 * #require("tentacle.run").COLUMNS, est.disk_bytes)
    assert.are.equal(0, #series.read(dir .. "/series.csv"), "no sweeps ran")

    rc, out = run(100000, "resume=" .. dir .. " force=1")
    assert.are.equal(0, rc, out)
    assert.is_truthy(out:find("force=1: running anyway", 1, true), out)
    assert.is_true(tspec.json(dir .. "/summary.json").complete, "complete with force=1")

    -- above a tenth of the free disk a warning, below none
    rc, out = run(math.floor(5 * est.disk_bytes), "nu=4 sweeps=2000 frame_every=100 out=" .. tmp .. "/tenth")
    assert.are.equal(0, rc, out)
    assert.is_truthy(out:find("more than a tenth of it", 1, true), out)
    rc, out = run(math.floor(20 * est.disk_bytes), "nu=4 sweeps=2000 frame_every=100 out=" .. tmp .. "/fine")
    assert.are.equal(0, rc, out)
    assert.is_falsy(out:find("warning", 1, true), out)
  end)

  it("refuses an absurd sweep count against the real free disk", function()
    local rc, out = run(nil, "nu=4 sweeps=1e15 out=" .. tmp .. "/absurd")
    assert.are.equal(1, rc, out)
    assert.is_truthy(out:find("(1000000000000000 sweeps)", 1, true), out)
    assert.is_truthy(out:find("1000000000000 frames", 1, true), out)
  end)

  it("warns when the rest of the run takes more than a day", function()
    local dir = tmp .. "/long"
    local rc, out = run(nil, "nu=8 sweeps=100000000000 frame_every=0 sample_every=1000000000 " ..
                        "stop_after=300 out=" .. dir)
    assert.are.equal(0, rc, out)
    assert.is_truthy(out:find("more than a day", 1, true), out)
    local est = tspec.json(dir .. "/params.json").derived.estimate
    assert.is_true(est.seconds > 86400, "the time estimate")
    assert.is_true(math.abs(est.seconds * est.sweeps_per_second - (1e11 - 300)) < 1e3,
                   "seconds = sweeps left / rate")
  end)
end)
