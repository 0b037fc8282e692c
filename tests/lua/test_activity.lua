-- test_activity.lua: activity rates against the formula of docs/model.md
-- section 5 on constructed neighbourhoods, the logistic's limits, the
-- mean-field limit, and energy consistency, all through the Lua API
local tentacle = require "tentacle"

describe("activity", function()
  it("gives the activity rates of docs/model.md section 5, their limits and energy consistency",
    function()
    local function L(x) return 1 / (1 + math.exp(x)) end

    -- logistic: exact limits, no NaN
    assert.are.equal(0.0, tentacle.logistic(1e4), "L(1e4)")
    assert.are.equal(1.0, tentacle.logistic(-1e4), "L(-1e4)")
    assert.are.equal(0.0, tentacle.logistic(math.huge), "L(inf)")
    assert.are.equal(1.0, tentacle.logistic(-math.huge), "L(-inf)")
    for x = -30, 30, 0.7 do assert.near(L(x), tentacle.logistic(x), 1e-15, "L(" .. x .. ")") end

    local sim = tentacle.icosphere{nu = 4, seed = 11}
    sim:set_terms{aniso = true}
    sim:set_vertex(sim:all(), {kpar = 20, kperp = 30})
    local N = sim:size()
    -- zone: everything except one neighbour of vertex 1
    local nb = sim:neighbours(1)
    local outside = sim:select{nb[1]}
    local zone = sim:all() - outside
    local n = #zone
    sim:activity{zone = zone, n0plus = 0, initial = 0}
    assert.are.equal(0, sim:activity_info().nplus, "initially none active")
    -- constructed neighbourhood of vertex 1: neighbours 2 and 3 of its ring active, plus 20 far away
    sim:set_active(sim:select{nb[2], nb[3]}, true)
    local far = sim:ball(1, 6):complement()
    local farlist = far:indices()
    local pick = {}
    for i = 1, 20 do pick[i] = farlist[i] end
    sim:set_active(sim:select(pick), true)
    local np = 22
    assert.are.equal(np, sim:activity_info().nplus, "N+ exact")
    local deg = #nb
    for _, case in ipairs{{mu = 10 / n, f = 0.9}, {mu = 0.5, f = 0.1}, {mu = 1e4, f = 0.5},
      {mu = 0, f = 0.3}} do
      sim:activity_set{mu = case.mu, fraction = case.f, ["local"] = true}
      local A, A0 = np - (n - np), 2 * case.f * n - n
      local x = case.mu * (A - A0)
      local pon, poff = sim:activity_rates(1)
      assert.near(np / n * L(x) * 2 / deg, pon, 1e-14, "P(-+) local")
      assert.near((n - np) / n * L(-x) * (deg - 2) / deg, poff, 1e-14, "P(+-) local")
      -- a vertex whose ring holds the non-member and no active vertex
      local pon2 = sim:activity_rates(nb[1])
      assert.are.equal(0, pon2, "non-member: no rate")
      sim:activity_set{["local"] = false}
      pon, poff = sim:activity_rates(1)
      assert.near(np / n * L(x), pon, 1e-14, "P(-+) mean field")
      assert.near((n - np) / n * L(-x), poff, 1e-14, "P(+-) mean field")
      assert.is_truthy(pon == pon and poff == poff, "no NaN")
    end
    -- saturated: mu (A - A0) = +1e4 and -1e4
    sim:activity_set{fraction = 0, ["local"] = true}
    local A, A0 = np - (n - np), -n
    sim:activity_set{mu = 1e4 / (A - A0)}
    local pon, poff = sim:activity_rates(1)
    assert.are.equal(0.0, pon, "P(-+) at +1e4")
    assert.near((n - np) / n * (deg - 2) / deg, poff, 1e-15, "P(+-) at +1e4")
    sim:activity_set{fraction = 1}
    A0 = n
    sim:activity_set{mu = 1e4 / (A0 - A)}
    pon, poff = sim:activity_rates(1)
    assert.near(np / n * 2 / deg, pon, 1e-15, "P(-+) at -1e4")
    assert.are.equal(0.0, poff, "P(+-) at -1e4")

    -- mean field: <N+> = N0+ within 2%
    for _, f in ipairs{0.3, 0.7} do
      sim:activity{zone = sim:all(), fraction = f, ["local"] = false, f_switch = 0.1}
      local sum, count = 0, 0
      for step = 1, 20000 do
        sim:activity_step()
        if step > 500 then sum = sum + sim:activity_info().nplus; count = count + 1 end
      end
      local mean = sum / count
      assert.near(1, mean / (f * N), 0.02, "mean field <N+>/N0+ at " .. f)
    end

    -- switching keeps the energy exact
    sim:set_terms{aniso = true, ll = true}
    sim:set{eps_ll = 6}
    sim:set_vertex(sim:all(), {kpar = 20, kperp = 30})
    sim:activity{zone = sim:halfspace({0, 0, 1}, 0), fraction = 0.5, f_switch = 0.5}
    sim:run{sweeps = 200}
    local info = sim:activity_info()
    assert.is_truthy(info.on > 50 and info.off > 50, "switches happened")
    local e, ef = sim:energy().total, sim:energy_full().total
    assert.near(ef, e, 1e-9 * math.abs(ef), "running energy = full")
    local cp, active = sim:values("cperp"), sim:values("active")
    local cnt = 0
    for i = 1, N do
      if active[i] then cnt = cnt + 1 end
      assert.are.equal(active[i] and 1 or 0, cp[i], "cperp follows the state")
    end
    assert.are.equal(info.nplus, cnt, "N+ = count of active")
    sim:close()
  end)
end)
