--[[
stats.lua: statistics of Monte Carlo time series, for the validation
script and any protocol that wants error bars.

  stats.mean(x)                     arithmetic mean
  stats.tau(x)                      integrated autocorrelation time in samples,
                                    with Sokal's automatic window (c = 6): tau,
                                    window W, and whether the window fits
                                    (W < n / 4; else tau is a lower bound)
  stats.blocks(x, nb)               mean, standard error from nb equal blocks
                                    (default 20; the tail that does not fill a
                                    block is dropped), block length
  stats.summary(x, every)           {mean, err, tau (in sweeps, x sampled every
                                    `every` sweeps), tau_ok, nb, n, err_tau (the
                                    error from tau: sd sqrt(2 tau / n))}
  stats.wls2(a, b, y, sy)           weighted least squares of y_i = p a_i + q b_i
                                    (no intercept) with errors sy_i: p, q, their
                                    covariance {{vpp, vpq}, {vpq, vqq}}, chi^2, dof

Every function checks its arguments and raises a message naming it.
]]
local stats = {}

local function check_series(x, fn, least)
  if type(x) ~= "table" then error(fn .. ": series must be a table, got " .. type(x), 3) end
  if #x < least then
    error(string.format("%s: need at least %d samples, got %d", fn, least, #x), 3)
  end
  for i = 1, #x do
    if type(x[i]) ~= "number" or x[i] ~= x[i] then
      error(string.format("%s: sample %d is not a number (%s)", fn, i, tostring(x[i])), 3)
    end
  end
end

function stats.mean(x)
  check_series(x, "stats.mean", 1)
  local s = 0
  for i = 1, #x do s = s + x[i] end
  return s / #x
end

function stats.tau(x)
  check_series(x, "stats.tau", 8)
  local n = #x
  local m = stats.mean(x)
  local d = {}
  for i = 1, n do d[i] = x[i] - m end
  local c0 = 0
  for i = 1, n do c0 = c0 + d[i] * d[i] end
  c0 = c0 / n
  if c0 == 0 then return 0.5, 0, true end
  -- rho(w) summed until the window W >= 6 tau(W) (each lag computed only
  -- when reached: O(n W))
  local tau = 0.5
  for w = 1, n // 2 do
    local c = 0
    for i = 1, n - w do c = c + d[i] * d[i + w] end
    tau = tau + c / (n - w) / c0
    if w >= 6 * tau then return tau, w, w < n / 4 end
  end
  return tau, n // 2, false
end

function stats.blocks(x, nb)
  check_series(x, "stats.blocks", 2)
  nb = nb or 20
  if math.type(nb) ~= "integer" or nb < 2 then
    error("stats.blocks: the number of blocks must be an integer >= 2, got " .. tostring(nb), 2)
  end
  local len = #x // nb
  if len < 1 then
    error(string.format("stats.blocks: %d samples cannot fill %d blocks", #x, nb), 2)
  end
  local bm = {}
  for b = 1, nb do
    local s = 0
    for i = (b - 1) * len + 1, b * len do s = s + x[i] end
    bm[b] = s / len
  end
  local m = stats.mean(bm)
  local v = 0
  for b = 1, nb do v = v + (bm[b] - m) ^ 2 end
  v = v / (nb - 1)
  return m, math.sqrt(v / nb), len
end

function stats.summary(x, every, nb)
  check_series(x, "stats.summary", 8)
  every = every or 1
  nb = nb or 20
  if #x < 2 * nb then nb = math.max(2, #x // 4) end
  local m, err = stats.blocks(x, nb)
  local tau, _, ok = stats.tau(x)
  local mean = stats.mean(x)
  local v = 0
  for i = 1, #x do v = v + (x[i] - mean) ^ 2 end
  v = v / (#x - 1)
  return {mean = m, err = err, tau = tau * every, tau_ok = ok, nb = nb, n = #x,
          err_tau = math.sqrt(v * 2 * tau / #x)}
end

function stats.wls2(a, b, y, sy)
  local n = type(y) == "table" and #y or 0
  for _, t in ipairs{{a, "a"}, {b, "b"}, {sy, "sy"}} do
    if type(t[1]) ~= "table" or #t[1] ~= n then
      error("stats.wls2: " .. t[2] .. " must be a table as long as y (" .. n .. ")", 2)
    end
  end
  if n < 2 then error("stats.wls2: need at least 2 points, got " .. n, 2) end
  local saa, sab, sbb, say, sby = 0, 0, 0, 0, 0
  for i = 1, n do
    if not (sy[i] > 0) then
      error(string.format("stats.wls2: error %d must be positive, got %s", i, tostring(sy[i])), 2)
    end
    local w = 1 / sy[i] ^ 2
    saa = saa + w * a[i] * a[i]
    sab = sab + w * a[i] * b[i]
    sbb = sbb + w * b[i] * b[i]
    say = say + w * a[i] * y[i]
    sby = sby + w * b[i] * y[i]
  end
  local det = saa * sbb - sab * sab
  if not (det > 0) then error("stats.wls2: the two regressors are degenerate", 2) end
  local p = (sbb * say - sab * sby) / det
  local q = (saa * sby - sab * say) / det
  local chi2 = 0
  for i = 1, n do chi2 = chi2 + ((y[i] - p * a[i] - q * b[i]) / sy[i]) ^ 2 end
  return p, q, {{sbb / det, -sab / det}, {-sab / det, saa / det}}, chi2, n - 2
end

return stats
