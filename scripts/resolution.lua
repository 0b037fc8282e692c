--[[
resolution.lua: the cells and the report of scripts/resolution.

  tentacle run scripts/resolution.lua mode=cell n=N base=B [quick=0|1]
      prints the cell's run parameters: c_perp and the analysis lengths
      scaled by s = R_body(N) / R_body(B) from the n = B values (c_perp 1,
      apex_reach 3.5, track_match 3, track_group 4, tube_match 4,
      birth_near 6, defect_link 2.5 a0), the sweeps and the sampling
  tentacle run scripts/resolution.lua mode=report dir=DIR cells=N1,N2
      base=B doc=PAGE.md figures=FIGDIR [quick=0|1] [command=] [machine=]
      reads the sweeps DIR/nN and writes the page and its figure (partial=1:
      unfinished runs too, for a look while they run)
]]
local tentacle = require "tentacle"

local opt = {quick = "0", command = "scripts/resolution", machine = "(not given)"}
for _, a in ipairs(arg) do
  local k, v = a:match("^([%w_]+)=(.*)$")
  if not k then error("resolution.lua: arguments are name=value, got '" .. a .. "'", 0) end
  opt[k] = v
end
local quick = opt.quick == "1"

-- the body radius of the body plan at n vertices
local function radius(n)
  local s = tentacle.hydra{n = n}
  local r = s:info().radius
  s:close()
  return r
end

-- the n = base values of the lengths that scale with the body (a0)
local LENGTHS = {apex_reach = 3.5, track_match = 3, track_group = 4, tube_match = 4,
                 birth_near = 6, defect_link = 2.5}
local LENGTH_ORDER = {"apex_reach", "track_match", "track_group", "tube_match", "birth_near",
                      "defect_link"}

-- the production sweeps of a cell: the tube count levels later on finer meshes
local function sweeps(n, base)
  if quick then return 10000 end
  local s = radius(n) / radius(base)
  if s < 1.25 then return 20000 elseif s < 1.75 then return 30000 end
  return 40000
end

local function cell(n, base)
  local s = radius(n) / radius(base)
  local t = {string.format("c_perp=%.6g", 1 / s)}
  for _, k in ipairs(LENGTH_ORDER) do t[#t + 1] = string.format("%s=%.6g", k, LENGTHS[k] * s) end
  t[#t + 1] = "sweeps=" .. sweeps(n, base)
  t[#t + 1] = "equilibrate=1000"
  t[#t + 1] = "sample_every=20"
  t[#t + 1] = "probe_every=500"
  t[#t + 1] = "frame_every=0"
  t[#t + 1] = "checkpoint_every=2000"
  return table.concat(t, " ")
end

if opt.mode == "cell" then
  print(cell(tonumber(opt.n), tonumber(opt.base)))
  return
end
if opt.mode ~= "report" then error("resolution.lua: mode=cell or mode=report", 0) end
for _, k in ipairs{"dir", "doc", "figures", "cells", "base"} do
  if not opt[k] then error("resolution.lua: missing " .. k .. "=", 0) end
end
local series = require "tentacle.series"

-- ----------------------------------------------------------------------
-- helpers

local function stats(xs)
  local n, s = #xs, 0
  if n == 0 then return {n = 0} end
  for _, x in ipairs(xs) do s = s + x end
  local m, v = s / n, 0
  for _, x in ipairs(xs) do v = v + (x - m) ^ 2 end
  return {n = n, mean = m, sd = n > 1 and math.sqrt(v / (n - 1)) or 0}
end

local function pm(xs, fmt)
  local st = stats(xs)
  fmt = fmt or "%.2f"
  if st.n == 0 then return "(none)" end
  return string.format(fmt .. " +- " .. fmt .. " (n = %d)", st.mean, st.sd, st.n)
end

local function frac(k, n)
  if n == 0 then return "(none)" end
  return string.format("%d/%d = %.2f", k, n, k / n)
end

local function read_csv(path)
  local f = io.open(path, "r")
  if not f then return {} end
  f:close()
  return series.read(path)
end

local function num(x) return type(x) == "number" and x or nil end

-- the complete tasks of a sweep directory, and the number of tasks
local function tasks_of(dir)
  local m = tentacle.read_json(dir .. "/sweep.json")
  if not m then return {}, 0 end
  local out = {}
  for _, t in ipairs(m.tasks) do
    local d = dir .. "/" .. t.name
    local sm = tentacle.read_json(d .. "/summary.json")
    if sm and (sm.complete or opt.partial == "1") then
      local rec = tentacle.read_json(d .. "/params.json") or {}
      out[#out + 1] = {name = t.name, dir = d, params = t.params, seed = t.seed, summary = sm,
                       record = rec}
    end
  end
  return out, #m.tasks
end

local DEFECTS = {"aster", "ring", "none"}
local LABEL = {aster = "aster", ring = "ring", none = "no defect"}

-- ----------------------------------------------------------------------
-- one run's measures

-- the value of a recorded parameter (params.json: {name = {value, ...}})
local function param(t, k)
  local p = t.record.params and t.record.params[k]
  if type(p) == "table" then return p.value end
  return p
end

local function measure(t, n)
  local R = radius(n)
  local Z = {z_cap = nil}
  local probe = read_csv(t.dir .. "/probe.csv")
  local ser = read_csv(t.dir .. "/series.csv")
  local eq, sw = param(t, "equilibrate") or 1000, param(t, "sweeps") or 20000
  local from = eq + sw / 2  -- the second half of the production stage
  local M = {seed = t.seed, R = R, count = {}, screening = {}, half = {}, local_neutral = 0,
             probed = 0, unscreened = 0, minus1 = {}, minus2 = {}, radius = {},
             heights = {}, head_tubes = 0, clusters = {}, largest = {}, others = {}}
  local sim = tentacle.hydra{n = n}
  local info = sim:info()
  Z.z_cap = info.z_cap
  local apex = {0, 0, info.z_cap + info.radius}
  local reach = param(t, "apex_reach") or 3.5
  -- the tube count against sweeps (series), and the samples' apex charge
  M.curve = {}
  local ap, plus, screened = 0, 0, 0
  for _, r in ipairs(ser) do
    if num(r.tubes) then M.curve[#M.curve + 1] = {r.sweep, r.tubes} end
    if r.sweep > from then
      if num(r.apex_charge) then
        ap = ap + 1
        if r.apex_charge == 1 then plus = plus + 1 end
        if r.apex_charge <= 0 then screened = screened + 1 end
      end
      if num(r.clusters) then M.clusters[#M.clusters + 1] = r.clusters end
      if num(r.cluster_max) then M.largest[#M.largest + 1] = r.cluster_max end
    end
  end
  M.apex_samples, M.apex_plus, M.apex_screened = ap, plus, screened
  local last = ser[#ser]
  M.final_tubes = last and num(last.tubes) or 0
  -- the probe: per tube and probe in the second half
  for _, r in ipairs(probe) do
    if r.sweep > from then
      M.probed = M.probed + 1
      M.radius[#M.radius + 1] = r.radius / R
      if num(r.screening) then M.screening[#M.screening + 1] = r.screening
      else M.unscreened = M.unscreened + 1 end
      if num(r.half_spacing) then
        M.half[#M.half + 1] = r.half_spacing
        if num(r.screening) and r.screening < r.half_spacing then
          M.local_neutral = M.local_neutral + 1
        end
      end
      if num(r.minus1) then M.minus1[#M.minus1 + 1] = r.minus1 end
      if num(r.minus2) then M.minus2[#M.minus2 + 1] = r.minus2 end
      local d = math.sqrt((r.base_x - apex[1]) ^ 2 + (r.base_y - apex[2]) ^ 2 +
                          (r.base_z - apex[3]) ^ 2)
      if d <= reach then M.head_tubes = M.head_tubes + 1 end
    end
  end
  -- the -1/2 defects' heights over the cap's rim (z_cap), in R_body
  local defs = read_csv(t.dir .. "/defects.csv")
  M.final_defects = {}
  local lastsweep = defs[#defs] and defs[#defs].sweep
  for _, d in ipairs(defs) do
    if d.sweep > from and d.charge == -0.5 then M.heights[#M.heights + 1] = (d.z - Z.z_cap) / R end
    if d.sweep == lastsweep then M.final_defects[#M.final_defects + 1] = d end
  end
  M.final_tubes_rows = {}
  for _, r in ipairs(probe) do
    if r.sweep == (probe[#probe] and probe[#probe].sweep) then
      M.final_tubes_rows[#M.final_tubes_rows + 1] = r
    end
  end
  -- active cluster sizes at the end (summary), and the new tubes' births
  local o = t.summary.observables or {}
  for i, c in ipairs(o.clusters and o.clusters.sizes or {}) do
    if i > 1 then M.others[#M.others + 1] = c end
  end
  M.zone = t.record.derived and t.record.derived.zone_size
  M.new_tubes, M.neutral_births, M.triplets = 0, 0, 0
  for _, b in ipairs(o.tube_births or {}) do
    M.new_tubes = M.new_tubes + 1
    if #b.births > 0 and b.positive + b.negative == 0 and b.positive > 0 then
      M.neutral_births = M.neutral_births + 1
    end
    if b.triplet then M.triplets = M.triplets + 1 end
  end
  -- the cylinder's directors at the end: mean |d_z| (1: axial)
  if sim:restore(t.dir .. "/checkpoint.tt") then
    local dir, s, k = sim:directors(), 0, 0
    for _, i in ipairs(sim:tag("cylinder"):indices()) do s, k = s + math.abs(dir[3 * i]), k + 1 end
    M.axial = k > 0 and s / k or nil
    local top, kt = 0, 0  -- the top tenth of the cylinder, next to the cap
    local x = sim:positions()
    for _, i in ipairs(sim:tag("cylinder"):indices()) do
      if x[3 * i] > info.z_cap - 0.1 * info.length then top, kt = top + math.abs(dir[3 * i]), kt + 1 end
    end
    M.axial_top = kt > 0 and top / kt or nil
  end
  sim:close()
  return M
end

-- ----------------------------------------------------------------------
-- the cells

local cells = {}
for c in opt.cells:gmatch("[^,]+") do cells[#cells + 1] = tonumber(c) end
local base = tonumber(opt.base)
local C = {}  -- C[n][trunk][defect] = list of measures
local ran = {}
for _, n in ipairs(cells) do
  local tasks, total = tasks_of(opt.dir .. "/n" .. n)
  C[n] = {}
  ran[#ran + 1] = {n = n, done = #tasks, total = total, tasks = tasks}
  for _, t in ipairs(tasks) do
    local td = t.params.trunk_directors or "held"
    local d = t.params.defect
    C[n][td] = C[n][td] or {}
    C[n][td][d] = C[n][td][d] or {}
    table.insert(C[n][td][d], measure(t, n))
  end
end

-- values of field over the runs of a cell (per run: f(M) -> number or nil)
local function over(list, f)
  local xs = {}
  for _, M in ipairs(list or {}) do
    local v = f(M)
    if v then xs[#xs + 1] = v end
  end
  return xs
end

local function pooled(list, field)
  local xs = {}
  for _, M in ipairs(list or {}) do for _, v in ipairs(M[field]) do xs[#xs + 1] = v end end
  return xs
end

local function sum(list, field)
  local s = 0
  for _, M in ipairs(list or {}) do s = s + (M[field] or 0) end
  return s
end

local function quartiles(xs)
  if #xs == 0 then return "(none)" end
  table.sort(xs)
  local function q(p) return xs[math.max(1, math.min(#xs, math.floor(p * (#xs - 1) + 1.5)))] end
  return string.format("%.2f / %.2f / %.2f (n = %d)", q(0.25), q(0.5), q(0.75), #xs)
end

local function above(xs, x0)
  local k = 0
  for _, x in ipairs(xs) do if x > x0 then k = k + 1 end end
  return frac(k, #xs)
end

-- ----------------------------------------------------------------------
-- the figure: defects over the cap from the top, one panel per cell and
-- scenario (the lowest seed's last sample), tube bases ringed

local function gnuplot(script)
  local path = os.tmpname()
  local f = assert(io.open(path, "w"))
  f:write(script)
  f:close()
  local ok = os.execute("gnuplot '" .. path .. "' >/dev/null 2>&1")
  os.remove(path)
  return ok
end

local figure
do
  local tmp = os.tmpname()
  os.remove(tmp)
  assert(tentacle.mkdir(tmp))
  local gp = {string.format("set terminal pngcairo size %d,%d font 'Sans,10'", 420 * #cells, 1150),
              "set output '" .. opt.figures .. "/resolution.png'",
              string.format("set multiplot layout 3,%d", #cells),
              "set size ratio -1", "set xrange [-1.25:1.25]", "set yrange [-1.25:1.25]",
              "unset key", "set tics font 'Sans,8'", "set parametric", "set trange [0:2*pi]"}
  local panels = 0
  for _, d in ipairs(DEFECTS) do
    for _, n in ipairs(cells) do
      local list = C[n].held and C[n].held[d] or {}
      table.sort(list, function(a, b) return a.seed < b.seed end)
      local M = list[1]
      local files = {}
      if M then
        local info = tentacle.hydra{n = n}
        local zc = info:info().z_cap
        info:close()
        for _, q in ipairs{1, 0.5, -0.5} do
          local path = string.format("%s/d%d-%s-%g.dat", tmp, n, d, q)
          local f = assert(io.open(path, "w"))
          for _, x in ipairs(M.final_defects) do
            if x.charge == q and x.z > zc - 0.2 * M.R then
              f:write(string.format("%.5f %.5f\n", x.x / M.R, x.y / M.R))
            end
          end
          f:close()
          files[q] = path
        end
        local path = string.format("%s/t%d-%s.dat", tmp, n, d)
        local f = assert(io.open(path, "w"))
        for _, r in ipairs(M.final_tubes_rows) do
          f:write(string.format("%.5f %.5f %.5f\n", r.base_x / M.R, r.base_y / M.R, r.radius / M.R))
        end
        f:close()
        files.tubes = path
        panels = panels + 1
      end
      gp[#gp + 1] = string.format("set title '%s, n = %d%s' font 'Sans,10'", LABEL[d], n,
                                  M and string.format(" (seed %d, %d tubes)", M.seed,
                                                      #M.final_tubes_rows) or ": no run")
      if M then
        gp[#gp + 1] = table.concat({
          "plot cos(t), sin(t) lc rgb '#999999' dt 2",
          string.format("'%s' using 1:2:3 with circles lc rgb '#2ca02c' lw 1.5", files.tubes),
          string.format("'%s' using 1:2 with points pt 9 ps 1.6 lc rgb '#d62728'", files[1]),
          string.format("'%s' using 1:2 with points pt 7 ps 1.0 lc rgb '#ff7f0e'", files[0.5]),
          string.format("'%s' using 1:2 with points pt 11 ps 1.3 lc rgb '#1f77b4'", files[-0.5]),
        }, ", ")
      else
        gp[#gp + 1] = "plot cos(t), sin(t) lc rgb '#999999' dt 2"
      end
    end
  end
  gp[#gp + 1] = "unset multiplot"
  if panels > 0 and gnuplot(table.concat(gp, "\n") .. "\n") then figure = "resolution.png" end
  os.execute("rm -rf '" .. tmp .. "'")
end

-- ----------------------------------------------------------------------
-- the page

local L = {}
local function w(s) L[#L + 1] = s end
local function row(cols) w("| " .. table.concat(cols, " | ") .. " |") end

w("# Resolution series: the defect claims at a finer mesh")
w("")
w("Written by `scripts/resolution` from the runs it made (the head scenarios of")
w("`protocols/resolution.lua` through `tentacle sweep`); every number is read")
w("from the runs' `series.csv`, `probe.csv`, `defects.csv` and `summary.json`.")
w("Do not edit by hand." .. (quick and " **Quick mode: indicative only.**" or ""))
w("")
row{"", ""}
row{"---", "---"}
row{"command", "`" .. opt.command .. "`"}
row{"machine", opt.machine}
row{"date", os.date("!%Y-%m-%d %H:%M UTC")}
local rl = {}
for _, r in ipairs(ran) do
  rl[#rl + 1] = string.format("n = %d: %d of %d", r.n, r.done, r.total)
end
row{"runs complete", table.concat(rl, "; ")}
w("")
for _, r in ipairs(ran) do
  local names = {}
  for _, t in ipairs(r.tasks) do names[#names + 1] = "`" .. t.name .. "`" end
  table.sort(names)
  w(string.format("Complete at n = %d: %s.", r.n, #names > 0 and table.concat(names, ", ") or "none"))
  w("")
end
w("The tasks not listed did not run (or did not finish) here: the same command")
w("continues them.")
w("")
w("Each cell keeps the physical shape of the n = " .. base .. " body: the lattice")
w("spacing a0 shrinks as the body radius R_body grows, c_perp x R_body stays the")
w("n = " .. base .. " value and every analysis length (apex_reach, the defect")
w("tracking and linking distances, birth_near) is scaled with R_body; the")
w("tube region and the probe's discs are in tube radii. Cell parameters:")
w("")
for _, n in ipairs(cells) do
  w(string.format("- n = %d (R_body = %.2f a0): `%s`", n, radius(n), cell(n, base)))
end
w("")
w("Statistics are over the second half of the production stage (every 20")
w("sweeps for series and defects, every 500 for the probe), pooled over the")
w("seeds where a list of per-tube values is pooled; mean +- sd (n = values).")
w("The trunk's directors are held (`trunk_directors=held`) unless a row says")
w("free.")
w("")
local verdict_at = #L + 1  -- the verdicts go here (written last, below)

-- the table per resolution and claim
local head = {"measure"}
for _, n in ipairs(cells) do head[#head + 1] = "n = " .. n end
row(head)
local sep = {"---"}
for _ = 1, #cells do sep[#sep + 1] = "---" end
row(sep)
local function line(name, f)
  local cols = {name}
  for _, n in ipairs(cells) do cols[#cols + 1] = f(C[n].held or {}, n) end
  row(cols)
end
local function per_defect(f)
  return function(H, n)
    local t = {}
    for _, d in ipairs(DEFECTS) do
      if H[d] then t[#t + 1] = LABEL[d] .. ": " .. f(H[d], n, d) end
    end
    return #t > 0 and table.concat(t, "; ") or "(no run)"
  end
end
local function all(H)
  local l = {}
  for _, d in ipairs(DEFECTS) do for _, M in ipairs(H[d] or {}) do l[#l + 1] = M end end
  return l
end
line("tubes at the end (per run)", per_defect(function(l)
  return pm(over(l, function(M) return M.final_tubes end), "%.1f")
end))
line("tube radius / R_body", function(H) return pm(pooled(all(H), "radius"), "%.3f") end)
line("tube radius x c_perp (1: the preferred 1/c_perp)", function(H, n)
  local s = radius(n) / radius(base)
  local xs = {}
  for _, x in ipairs(pooled(all(H), "radius")) do xs[#xs + 1] = x * radius(n) / s end
  return pm(xs, "%.2f")
end)
line("screening radius (tube radii; region charge first <= 0)", function(H)
  return pm(pooled(all(H), "screening"), "%.2f") .. "; none within 8: " ..
         frac(sum(all(H), "unscreened"), sum(all(H), "probed"))
end)
line("half the distance to the nearest tube (tube radii)", function(H)
  return pm(pooled(all(H), "half"), "%.2f")
end)
line("**locally neutral**: screening radius < half-spacing", function(H)
  return frac(sum(all(H), "local_neutral"), #pooled(all(H), "half")) .. " tube-samples"
end)
line("nearest -1/2 to a base (tube radii)", function(H)
  return pm(pooled(all(H), "minus1"), "%.2f")
end)
line("second nearest -1/2 (tube radii)", function(H)
  return pm(pooled(all(H), "minus2"), "%.2f")
end)
line("**new tubes after births of net charge 0 (with a +1) near the base**", function(H)
  return frac(sum(all(H), "neutral_births"), sum(all(H), "new_tubes"))
end)
line("**new tubes after a -1/2, +1, -1/2 triplet**", function(H)
  return frac(sum(all(H), "triplets"), sum(all(H), "new_tubes"))
end)
line("**head: samples with +1 within apex_reach**", per_defect(function(l, _, d)
  if d == "none" then return "(no head)" end
  return frac(sum(l, "apex_plus"), sum(l, "apex_samples"))
end))
line("head: samples at 0 or below (+1 screened)", per_defect(function(l, _, d)
  if d == "none" then return "(no head)" end
  return frac(sum(l, "apex_screened"), sum(l, "apex_samples"))
end))
line("claim: tube bases within apex_reach of the apex (tube-samples)", per_defect(function(l)
  return frac(sum(l, "head_tubes"), sum(l, "probed"))
end))
line("-1/2 heights over the cap's rim (R_body): quartiles", function(H)
  return quartiles(pooled(all(H), "heights"))
end)
line("-1/2 on the cap (above the rim)", function(H)
  return above(pooled(all(H), "heights"), 0)
end)
line("active clusters (count)", function(H) return pm(pooled(all(H), "clusters"), "%.1f") end)
line("largest active cluster (vertices)", function(H)
  return pm(pooled(all(H), "largest"), "%.0f")
end)
line("other active clusters at the end (vertices)", function(H)
  return pm(pooled(all(H), "others"), "%.1f")
end)
line("activity zone (vertices)", function(H)
  return pm(over(all(H), function(M) return M.zone end), "%.0f")
end)
w("")
w("The activity rule ties the model to the lattice: its neighbour factor n+/n")
w("acts over one ring of vertices at every resolution, so the small active")
w("clusters (the last rows) are a number of vertices, not a physical size: at")
w("a finer mesh they cover a smaller part of the cap (the zone's vertices grow")
w("as R_body^2).")
w("")

-- direction of the three disagreeing claims with refinement
local function fraction_of(n, num_f, den_f)
  local H = all(C[n].held or {})
  local a, b = sum(H, num_f), (type(den_f) == "function" and den_f(H) or sum(H, den_f))
  return b > 0 and a / b or nil, b
end
local function direction(name, f)
  local first, last = cells[1], cells[#cells]
  local a, na = f(first)
  local b, nb = f(last)
  if not a or not b then return string.format("- %s: not enough runs to compare.", name) end
  local se = math.sqrt(a * (1 - a) / math.max(na, 1) + b * (1 - b) / math.max(nb, 1))
  local dir = "stays"
  if b - a > 2 * se and b - a > 0.05 then dir = "moves toward the paper"
  elseif a - b > 2 * se and a - b > 0.05 then dir = "moves away from the paper" end
  return string.format("- %s: %.2f at n = %d, %.2f at n = %d (binomial SE of the difference " ..
                       "%.2f): **%s**.", name, a, first, b, last, se, dir)
end
w("## The three disagreeing claims as the mesh is refined")
w("")
w(direction("Neutral tubes (fraction of tube-samples with the screening radius inside " ..
            "the half-spacing)", function(n)
  return fraction_of(n, "local_neutral", function(H) return #pooled(H, "half") end)
end))
w(direction("Triplet nucleation (fraction of new tubes after a -1/2, +1, -1/2 birth)",
            function(n) return fraction_of(n, "triplets", "new_tubes") end))
w(direction("The pinned head reads +1 (the reproduction's head verdict, now the observation " ..
            "above; fraction of samples, aster and ring)", function(n)
  local H = {}
  for _, d in ipairs{"aster", "ring"} do
    for _, M in ipairs(C[n].held and C[n].held[d] or {}) do H[#H + 1] = M end
  end
  local a, b = sum(H, "apex_plus"), sum(H, "apex_samples")
  return b > 0 and a / b or nil, b
end))
w("")
w("Samples of one run are correlated, so the binomial error understates the")
w("true one; a change is called only when it exceeds twice that error and 0.05.")
w("")

-- the trunk study
local bt = C[base]
if bt and bt.free then
  w("## The trunk's directors: held against free (n = " .. base .. ")")
  w("")
  row{"measure", "held", "free"}
  row{"---", "---", "---"}
  local function tline(name, f)
    row{name, f(bt.held or {}), f(bt.free or {})}
  end
  tline("tubes at the end", per_defect(function(l)
    return pm(over(l, function(M) return M.final_tubes end), "%.1f")
  end))
  tline("cylinder mean abs(d_z) at the end (1: axial)", function(H)
    return pm(over(all(H), function(M) return M.axial end), "%.2f")
  end)
  tline("top tenth of the cylinder, mean abs(d_z)", function(H)
    return pm(over(all(H), function(M) return M.axial_top end), "%.2f")
  end)
  tline("locally neutral tube-samples", function(H)
    return frac(sum(all(H), "local_neutral"), #pooled(all(H), "half"))
  end)
  tline("screening radius (tube radii)", function(H)
    return pm(pooled(all(H), "screening"), "%.2f")
  end)
  tline("new tubes after a triplet", function(H)
    return frac(sum(all(H), "triplets"), sum(all(H), "new_tubes"))
  end)
  tline("head +1 samples (aster, ring)", function(H)
    local l = {}
    for _, d in ipairs{"aster", "ring"} do for _, M in ipairs(H[d] or {}) do l[#l + 1] = M end end
    return frac(sum(l, "apex_plus"), sum(l, "apex_samples"))
  end)
  tline("-1/2 on the cap (above the rim)", function(H)
    return above(pooled(all(H), "heights"), 0)
  end)
  w("")
end

-- the tube count against sweeps
w("## The tube count against sweeps")
w("")
w("Mean tube count over the seeds at fractions of the production stage")
w("(does it level?).")
w("")
row{"cell", "scenario", "1/4", "1/2", "3/4", "end"}
row{"---", "---", "---:", "---:", "---:", "---:"}
for _, n in ipairs(cells) do
  for _, td in ipairs{"held", "free"} do
    for _, d in ipairs(DEFECTS) do
      local l = C[n][td] and C[n][td][d]
      if l and #l > 0 then
        local cols = {string.format("n = %d, %s", n, td), LABEL[d]}
        for _, q in ipairs{0.25, 0.5, 0.75, 1} do
          local xs = {}
          for _, M in ipairs(l) do
            local k = #M.curve
            local i0 = math.floor(k * 0.05)  -- after the equilibration's share
            local i = math.max(1, math.min(k, i0 + math.floor((k - i0) * q + 0.5)))
            if M.curve[i] then xs[#xs + 1] = M.curve[i][2] end
          end
          local st = stats(xs)
          cols[#cols + 1] = st.n > 0 and string.format("%.1f", st.mean) or ""
        end
        row(cols)
      end
    end
  end
end
w("")
do
  local rising = {}
  for _, n in ipairs(cells) do
    for _, d in ipairs(DEFECTS) do
      local l = C[n].held and C[n].held[d]
      if l and #l > 0 then
        local a, b = {}, {}
        for _, M in ipairs(l) do
          local k = #M.curve
          local i0 = math.floor(k * 0.05)
          local i = math.max(1, math.min(k, i0 + math.floor((k - i0) * 0.75 + 0.5)))
          if M.curve[i] then a[#a + 1], b[#b + 1] = M.curve[i][2], M.curve[k][2] end
        end
        local sa, sb = stats(a), stats(b)
        if sa.n > 0 and sb.mean - sa.mean >= 0.5 then
          rising[#rising + 1] = string.format("n = %d %s (%.1f to %.1f)", n, LABEL[d], sa.mean,
                                              sb.mean)
        end
      end
    end
  end
  if #rising > 0 then
    w("Not levelled: the mean count still rises by half a tube or more over the last")
    w("quarter in " .. table.concat(rising, ", ") .. "; those counts are lower bounds")
    w("and longer runs are needed there.")
  else
    w("Every cell's mean count changes by less than half a tube over the last quarter.")
  end
  w("")
end
if figure then
  w("## Defects over the cap, from the top")
  w("")
  w("![defect positions over the cap seen from the top, per resolution](" .. figure .. ")")
  w("")
  w("Last sample of the lowest seed of each cell, held trunk directors; x and y")
  w("over R_body, the dashed circle the cap's rim; red triangles +1, orange dots")
  w("+1/2, blue inverted triangles -1/2 (defects above 0.2 R_body below the rim), green")
  w("circles the tube bases with the tube's radius.")
  w("")
end
w("## Commands")
w("")
w("```sh")
w("scripts/resolution            # the series above (continues where it stopped)")
w("scripts/resolution --quick    # a smaller check, under 15 minutes on 2 cores")
w("scripts/resolution --cells=4000,9000,16000   # with an n = 16000 cell")
w("```")
w("")

-- ----------------------------------------------------------------------
-- the verdicts per cell, for the page and the reproduction page

local function verdicts(n)
  local H = C[n].held or {}
  local A = all(H)
  local V = {}
  local function add(claim, measured, verdict) V[#V + 1] = {claim, measured, verdict} end
  -- tubes round the head in every scenario
  local lo, some, parts = math.huge, false, {}
  for _, d in ipairs(DEFECTS) do
    local st = stats(over(H[d], function(M) return M.final_tubes end))
    if st.n > 0 then
      lo = math.min(lo, st.mean)
      some = some or st.mean >= 1
      parts[#parts + 1] = string.format("%s %.1f", LABEL[d], st.mean)
    end
  end
  add("Several tubes grow round the head, with an aster, a ring or no defect there",
      #parts > 0 and table.concat(parts, ", ") .. " tubes" or "(no run)",
      #parts == 0 and "-" or lo >= 2 and "agrees" or some and "partly" or "disagrees")
  local rc = {}
  for _, x in ipairs(pooled(A, "radius")) do rc[#rc + 1] = x * radius(base) end
  local st = stats(rc)
  add("Tube radius is set by c_perp (radius x c_perp = 1)",
      st.n > 0 and string.format("%.2f +- %.2f", st.mean, st.sd) or "(no tube)",
      st.n == 0 and "-" or (st.mean >= 0.8 and st.mean <= 1.5) and "agrees" or
      (st.mean >= 0.6 and st.mean <= 2) and "partly" or "disagrees")
  local k, m = sum(A, "local_neutral"), #pooled(A, "half")
  add("Each tube is charge neutral: two -1/2 near its base balance its +1 tip (screening " ..
      "radius inside half the spacing)", frac(k, m) .. " tube-samples",
      m == 0 and "-" or k >= 0.8 * m and "agrees" or k >= 0.5 * m and "partly" or "disagrees")
  k, m = sum(A, "triplets"), sum(A, "new_tubes")
  add("A new tube nucleates as a -1/2, +1, -1/2 triplet", frac(k, m) .. " new tubes",
      m == 0 and "-" or k >= 0.5 * m and "agrees" or k > 0 and "partly" or "disagrees")
  local P = {}
  for _, d in ipairs{"aster", "ring"} do for _, M in ipairs(H[d] or {}) do P[#P + 1] = M end end
  k, m = sum(P, "head_tubes"), sum(P, "probed")
  add("Claim: no tube forms at the pinned head (aster, ring)",
      frac(k, m) .. " tube-samples with a base within apex_reach",
      m == 0 and "-" or k == 0 and "agrees" or k <= 0.05 * m and "partly" or "disagrees")
  local a, b, c = sum(P, "apex_screened"), sum(P, "apex_plus"), sum(P, "apex_samples")
  add("Observation (not a claim): the pinned +1 is screened by adjacent -1/2s",
      string.format("net apex charge 0 or below in %s samples, +1 in %s", frac(a, c), frac(b, c)),
      "observation")
  return V
end

local main_lines = L
L = {}
w("## Verdicts per resolution")
w("")
do
  local hh = {"the paper's claim"}
  for _, n in ipairs(cells) do hh[#hh + 1] = "n = " .. n end
  hh[#hh + 1] = "holds at"
  row(hh)
  local ss = {"---"}
  for _ = 1, #cells + 1 do ss[#ss + 1] = "---" end
  row(ss)
  local per = {}
  for _, n in ipairs(cells) do per[n] = verdicts(n) end
  for i, v in ipairs(per[cells[1]]) do
    local cols, at = {v[1]}, {}
    for _, n in ipairs(cells) do
      local x = per[n][i]
      cols[#cols + 1] = x[2] .. (x[3] ~= "observation" and (" (**" .. x[3] .. "**)") or "")
      if x[3] == "agrees" then at[#at + 1] = tostring(n) end
    end
    cols[#cols + 1] = per[cells[1]][i][3] == "observation" and "-" or
                      (#at > 0 and ("n = " .. table.concat(at, ", ")) or "none of those run")
    row(cols)
  end
end
w("")
w("Criteria: tubes: agrees if every scenario averages >= 2; radius: mean in")
w("[0.8, 1.5] / c_perp; neutral: >= 80% of the tube-samples; triplet: >= half")
w("of the new tubes; head: no tube base within apex_reach of the apex.")
w("")
local verdict_lines = L
L = main_lines
for i, x in ipairs(verdict_lines) do table.insert(L, verdict_at + i - 1, x) end

local f = assert(io.open(opt.doc, "w"))
f:write(table.concat(L, "\n"), "\n")
f:close()
-- the reproduction page's section on the resolution (non-quick runs):
-- the verdicts, between markers that scripts/reproduce keeps
if not quick and opt.reproduction then
  local B = {"<!-- resolution -->", "## At a finer mesh, with the trunk's directors held", "",
             "Written by `scripts/resolution` (" .. os.date("!%Y-%m-%d") .. "; the runs and the " ..
             "measures in [resolution.md](resolution.md)). The runs above predate held trunk " ..
             "directors (they ran as `trunk_directors=free` does now); these run at the " ..
             "defaults, held, at n = " .. opt.cells:gsub(",", ", ") .. ".", ""}
  for _, x in ipairs(verdict_lines) do
    if not x:match("^## ") then B[#B + 1] = x end
  end
  B[#B + 1] = "<!-- /resolution -->"
  local fr = io.open(opt.reproduction, "r")
  local text = fr and fr:read("a") or ""
  if fr then fr:close() end
  local block = table.concat(B, "\n")
  local s0, e0 = text:find("<!%-%- resolution %-%->.-<!%-%- /resolution %-%->")
  if s0 then text = text:sub(1, s0 - 1) .. block .. text:sub(e0 + 1)
  else text = text:gsub("\n*$", "\n\n") .. block .. "\n" end
  local fw = assert(io.open(opt.reproduction .. ".tmp", "w"))
  assert(fw:write(text))
  assert(fw:close())
  assert(os.rename(opt.reproduction .. ".tmp", opt.reproduction))
end
print("resolution: wrote " .. opt.doc .. (figure and (" and " .. opt.figures .. "/" .. figure) or ""))
