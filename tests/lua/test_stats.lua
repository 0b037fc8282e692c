-- test_stats.lua: the time-series statistics of tentacle.stats against
-- processes whose answers are known in closed form
require "tentacle.spec"  -- assert.error_contains
local stats = require "tentacle.stats"

describe("stats", function()
  it("gives the time-series statistics of tentacle.stats", function()
    -- an AR(1) series x_t = phi x_t-1 + e_t (unit normal e) has variance
    -- 1 / (1 - phi^2) and integrated autocorrelation time (1 + phi) / (2 (1 -
    -- phi)) = 4.5 at phi = 0.8, so the standard error of the mean of n samples
    -- is sqrt(var 2 tau / n)
    math.randomseed(12345)
    local function normal()
      local u1, u2 = 1 - math.random(), math.random()
      return math.sqrt(-2 * math.log(u1)) * math.cos(2 * math.pi * u2)
    end
    local phi, n = 0.8, 200000
    local x, prev = {}, 0
    for i = 1, n do prev = phi * prev + normal(); x[i] = prev end
    local tau, w, ok = stats.tau(x)
    -- the windowed estimator's standard deviation is tau sqrt(2 (2W + 1) / n)
    -- (Madras & Sokal 1988): 0.1 here; 4 of those allowed (0.42: a tau missing
    -- its 1/2 fails)
    assert.is_truthy(ok, "window fits") assert.is_truthy(w >= 6 * 4, "window " .. w)
    assert.near(4.5, tau, 4 * 4.5 * math.sqrt(2 * (2 * w + 1) / n), "AR(1) tau")
    local m, err = stats.blocks(x, 20)
    local want = math.sqrt(1 / (1 - phi ^ 2) * 2 * 4.5 / n)
    -- 20 blocks of 10000 samples (2200 tau): the error of the error is 1 / sqrt(2 x 19)
    -- = 16%; 3 of those allowed, and the mean itself within 4 standard errors
    assert.near(want, err, 3 * 0.16 * want, "AR(1) block error")
    assert.near(0, m, 4 * want, "AR(1) mean")
    local s = stats.summary(x, 10)
    assert.near(45, s.tau, 10 * 4 * 4.5 * math.sqrt(2 * (2 * w + 1) / n), "tau in sweeps")
    assert.near(want, s.err_tau, 0.2 * want, "error from tau")
    assert.are.equal(n, s.n, "summary n") assert.are.equal(20, s.nb, "summary blocks")
    -- independent samples: tau = 1/2
    local iid = {}
    for i = 1, n do iid[i] = normal() end
    assert.near(0.5, (stats.tau(iid)), 0.05, "iid tau")
    assert.near(3, stats.mean{1, 2, 3, 6}, 0, "mean")

    -- weighted least squares through the origin: exact data give the
    -- parameters back to rounding; noisy data with the stated errors give
    -- chi^2 near its dof, and parameters within 4 of their standard errors
    local a, b, y, sy = {}, {}, {}, {}
    for l = 2, 12 do
      a[#a + 1] = (l - 1) * (l + 2) * l * (l + 1)
      b[#b + 1] = (l - 1) * (l + 2)
      y[#y + 1] = 10 * a[#a] + 3 * b[#b]
      sy[#sy + 1] = 0.05 * y[#y]
    end
    local p, q, _, chi2, dof = stats.wls2(a, b, y, sy)
    assert.near(10, p, 1e-10, "wls p")
    assert.near(3, q, 1e-8, "wls q")
    assert.near(0, chi2, 1e-12, "wls chi2")
    assert.are.equal(9, dof, "dof")
    local pulls, c2 = {}, 0
    for trial = 1, 200 do
      local yn = {}
      for i = 1, #y do yn[i] = y[i] + sy[i] * normal() end
      local pn, _, cn, ch = stats.wls2(a, b, yn, sy)
      pulls[trial] = (pn - 10) / math.sqrt(cn[1][1])
      c2 = c2 + ch / 200
    end
    local v = 0
    for i = 1, #pulls do v = v + pulls[i] ^ 2 / #pulls end
    -- 200 trials: the mean chi^2 has sd sqrt(2 x 9 / 200) = 0.3, the pull
    -- variance sd sqrt(2 / 200) = 0.1: 4 of each allowed
    assert.near(9, c2, 1.2, "mean chi^2") assert.near(1, v, 0.4, "pull variance")

    assert.error_contains(function() stats.tau{1, 2} end,
      "stats.tau: need at least 8 samples, got 2")
    assert.error_contains(function() stats.blocks({1, 2, 3}, 5) end,
      "stats.blocks: 3 samples cannot fill 5 blocks")
    assert.error_contains(function() stats.mean{1, "x"} end, "stats.mean: sample 2 is not a number")
    assert.error_contains(function() stats.wls2({1, 2}, {1}, {1, 2}, {1, 1}) end,
      "b must be a table as long as y")
    assert.error_contains(function() stats.wls2({1, 2}, {2, 4}, {1, 2}, {1, 1}) end, "degenerate")
    assert.error_contains(function() stats.wls2({1, 2}, {2, 3}, {1, 2}, {1, 0}) end,
      "error 2 must be positive")
  end)
end)
