-- test_held.lua: trunk_directors=held (sim:hold) under zones=label: after
-- a run every held director is the unit tangent projection of its held
-- direction to 1e-9 (protocheck.check_held); sim:hold snaps directors
-- with exact energy bookkeeping; a held geometric-zones run stopped and
-- resumed is bit for bit the full run (test_held_geometry.lua and
-- test_held_free.lua run the other settings: one protocol per process).
local tentacle = require "tentacle"
local tspec = require "tentacle.spec"
local E = require "testenv"
local PC = require "protocheck"

describe("held trunk directors", function()
  it("hold the body's directors along the axis (zones=label)", function()
    local sim, Z, P = PC.run("aster", {"n=600", "sweeps=400", "equilibrate=50", "quiet=1",
                                       "seed=5"}, "held")
    PC.check_held(sim, Z, P)
  end)

  it("hold snaps a director and keeps the energy bookkeeping exact", function()
    local sim = tentacle.hydra{n = 400, seed = 2}
    sim:set_terms{aniso = true, ll = true}
    sim:set_vertex(sim:all(), {kpar = 20, kperp = 30, c_par = 0.3})
    sim:set{eps_ll = 6}
    sim:set_directors(sim:all(), "random")
    local cyl = sim:tag("cylinder")
    local left = sim:hold(cyl, {0, 0, 1})
    assert.are.equal(0, #left, "every cylinder vertex held")
    assert.is_truthy(PC.held_error(sim, cyl, function() return {0, 0, 1} end) < 1e-12, "snapped")
    local e = sim:energy()
    local f = sim:energy_full()
    for _, k in ipairs{"par", "perp", "ll", "total"} do
      assert.near(f[k], e[k], 1e-9 * (1 + math.abs(f[k])), k .. " after hold")
    end
    local apex = sim:tag("apex")
    assert.are.equal(1, #sim:hold(apex, {0, 0, 1}), "the apex normal is along the axis")
    assert.are.equal(0, #(sim:held() * apex), "the apex is left free")
    sim:hold(cyl, false)
    assert.are.equal(0, #sim:held(), "released")
    sim:close()
  end)

  it("resumes a held geometric-zones run bit for bit", function()
    local H = "'" .. tspec.host .. "'"
    local proto = "'" .. E.src .. "/protocols/aster.lua'"
    local tmp = E.tmp .. "/held-resume"
    os.execute("rm -rf '" .. tmp .. "' && mkdir -p '" .. tmp .. "'")
    local args = "n=300 equilibrate=20 sweeps=300 zones=geometry rezone_every=30 " ..
                 "sample_every=10 checkpoint_every=40 frame_every=0 quiet=1"
    local rc, out = tspec.sh(H .. " run " .. proto .. " " .. args .. " out=" .. tmp .. "/full")
    assert.are.equal(0, rc, out)
    rc, out = tspec.sh(H .. " run " .. proto .. " " .. args .. " stop_after=170 out=" ..
                       tmp .. "/part")
    assert.are.equal(0, rc, out)
    rc, out = tspec.sh(H .. " run " .. proto .. " resume=" .. tmp .. "/part quiet=1")
    assert.are.equal(0, rc, out)
    local function state(path)  -- every section but the host's blob
      local d = tspec.read(path)
      local p, parts, tags = 41, {}, {}
      for _ = 1, string.unpack("=I4", d, 17) do
        local tag, es, n = string.unpack("=c4I4I8", d, p)
        local bytes = es * n
        tags[tag] = true
        if tag ~= "XTRA" then parts[#parts + 1] = d:sub(p, p + 15 + bytes) end
        p = p + 16 + bytes + (8 - bytes % 8) % 8
      end
      return table.concat(parts), tags
    end
    local a, tags = state(tmp .. "/full/checkpoint.tt")
    assert.is_truthy(tags.HOLD, "the checkpoint holds the held flags")
    assert.is_truthy(a == state(tmp .. "/part/checkpoint.tt"), "final state bit-identical")
    assert.are.equal(tspec.read(tmp .. "/full/series.csv"), tspec.read(tmp .. "/part/series.csv"),
      "series.csv identical")
  end)
end)
