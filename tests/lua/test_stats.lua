-- test_stats.lua: the time-series statistics of protocols/stats.lua against
-- processes whose answers are known in closed form
local T = require "check"
local stats = require "tentacle.stats"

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
T.ok(ok, "window fits") T.ok(w >= 6 * 4, "window " .. w)
T.near(tau, 4.5, 4 * 4.5 * math.sqrt(2 * (2 * w + 1) / n), "AR(1) tau")
local m, err = stats.blocks(x, 20)
local want = math.sqrt(1 / (1 - phi ^ 2) * 2 * 4.5 / n)
-- 20 blocks of 10000 samples (2200 tau): the error of the error is 1 / sqrt(2 x 19)
-- = 16%; 3 of those allowed, and the mean itself within 4 standard errors
T.near(err, want, 3 * 0.16 * want, "AR(1) block error")
T.near(m, 0, 4 * want, "AR(1) mean")
local s = stats.summary(x, 10)
T.near(s.tau, 45, 10 * 4 * 4.5 * math.sqrt(2 * (2 * w + 1) / n), "tau in sweeps")
T.near(s.err_tau, want, 0.2 * want, "error from tau")
T.eq(s.n, n, "summary n") T.eq(s.nb, 20, "summary blocks")
-- independent samples: tau = 1/2
local iid = {}
for i = 1, n do iid[i] = normal() end
T.near((stats.tau(iid)), 0.5, 0.05, "iid tau")
T.near(stats.mean{1, 2, 3, 6}, 3, 0, "mean")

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
local p, q, cov, chi2, dof = stats.wls2(a, b, y, sy)
T.near(p, 10, 1e-10, "wls p") T.near(q, 3, 1e-8, "wls q") T.near(chi2, 0, 1e-12, "wls chi2")
T.eq(dof, 9, "dof")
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
T.near(c2, 9, 1.2, "mean chi^2") T.near(v, 1, 0.4, "pull variance")

T.raises(function() stats.tau{1, 2} end, "stats.tau: need at least 8 samples, got 2")
T.raises(function() stats.blocks({1, 2, 3}, 5) end, "stats.blocks: 3 samples cannot fill 5 blocks")
T.raises(function() stats.mean{1, "x"} end, "stats.mean: sample 2 is not a number")
T.raises(function() stats.wls2({1, 2}, {1}, {1, 2}, {1, 1}) end, "b must be a table as long as y")
T.raises(function() stats.wls2({1, 2}, {2, 4}, {1, 2}, {1, 1}) end, "degenerate")
T.raises(function() stats.wls2({1, 2}, {2, 3}, {1, 2}, {1, 0}) end, "error 2 must be positive")
T.done("stats")
