--[[
reproduce.lua: the report of scripts/reproduce. Reads the sweeps that
scripts/reproduce ran (DIR/scenarios, DIR/noflip, DIR/overexpress,
DIR/calibrate, each a `tentacle sweep` directory), draws the figures and
writes the reproduction page: one table row per claim of the paper (the
claim, what was measured as mean +- sd over the seeds, the verdict by a
stated criterion).

  tentacle run scripts/reproduce.lua dir=DIR doc=PAGE.md figures=FIGDIR
      [quick=0|1] [command="..."] [machine="..."]

Figures go to FIGDIR (paths in the page are relative to the page). Every
number on the page is read from the runs' summary.json and series.csv;
nothing is typed in.
]]
local tentacle = require "tentacle"
local series = require "tentacle.series"

local opt = {quick = "0", command = "scripts/reproduce", machine = "(not given)"}
for _, a in ipairs(arg) do
  local k, v = a:match("^([%w_]+)=(.*)$")
  if not k then error("reproduce.lua: arguments are name=value, got '" .. a .. "'", 0) end
  opt[k] = v
end
for _, k in ipairs{"dir", "doc", "figures"} do
  if not opt[k] then error("reproduce.lua: missing " .. k .. "=", 0) end
end
local quick = opt.quick == "1"

-- ----------------------------------------------------------------------
-- small helpers

local function stats(xs)
  local n, s = #xs, 0
  for _, x in ipairs(xs) do s = s + x end
  if n == 0 then return {n = 0} end
  local m = s / n
  local v = 0
  for _, x in ipairs(xs) do v = v + (x - m) ^ 2 end
  local sd = n > 1 and math.sqrt(v / (n - 1)) or 0
  local lo, hi = math.huge, -math.huge
  for _, x in ipairs(xs) do lo, hi = math.min(lo, x), math.max(hi, x) end
  return {n = n, mean = m, sd = sd, sem = n > 1 and sd / math.sqrt(n) or 0, min = lo, max = hi}
end

local function pm(st, fmt)
  fmt = fmt or "%.2f"
  if not st or st.n == 0 then return "(no data)" end
  return string.format(fmt .. " +- " .. fmt .. " (n = %d)", st.mean, st.sd, st.n)
end

local function frac(k, n)
  if n == 0 then return "(none)" end
  return string.format("%d/%d = %.2f", k, n, k / n)
end

-- a run's CSV file as rows keyed by column (tentacle.series), nil when
-- the file is not there
local function read_csv(path)
  local f = io.open(path, "r")
  if not f then return nil end
  f:close()
  return series.read(path)
end

-- the tasks of a sweep directory: {name, dir, params, summary, series}
local function tasks_of(dir)
  local m = tentacle.read_json(dir .. "/sweep.json")
  if not m then return nil end
  local out = {}
  for _, t in ipairs(m.tasks) do
    local d = dir .. "/" .. t.name
    local s = tentacle.read_json(d .. "/summary.json")
    if s and s.complete then
      out[#out + 1] = {name = t.name, dir = d, params = t.params, seed = t.seed, summary = s,
                       series = read_csv(d .. "/series.csv") or {}}
    end
  end
  return out, #m.tasks
end

-- the last frame listed in a run's run.pvd
local function last_frame(d)
  local f = io.open(d .. "/run.pvd", "r")
  if not f then return nil end
  local last
  for line in f:lines() do
    local file = line:match('file="([^"]+)"')
    if file then last = file end
  end
  f:close()
  return last and (d .. "/" .. last)
end

local function obs(t) return t.summary.observables or {} end
local function tubes(t) return obs(t).tubes or t.summary.tubes or {} end

local DEFECTS = {"aster", "ring", "none"}
local LABEL = {aster = "aster", ring = "ring", none = "no defect"}

-- ----------------------------------------------------------------------
-- the scenarios

local sc, sc_total = tasks_of(opt.dir .. "/scenarios")
if not sc then error("reproduce.lua: " .. opt.dir .. "/scenarios is not a sweep directory", 0) end
local by = {aster = {}, ring = {}, none = {}}
for _, t in ipairs(sc) do
  local d = t.params.defect
  if by[d] then table.insert(by[d], t) end
end

-- per scenario: lists of per-run values and per-tube counts
local S = {}
for _, d in ipairs(DEFECTS) do
  local r = {count = {}, radius = {}, radius_c1 = {}, apex = {}, apex_plus = {}, first = {},
             even = {}, nplus = {}, clusters = {}, dir_angle = {}, polar = {},
             tips = 0, tips_plus = 0, region = 0, region_zero = 0,
             new_tubes = 0, triplets = 0, charge_samples = 0, charge_two = 0, runs = #by[d]}
  for _, t in ipairs(by[d]) do
    local o = obs(t)
    local tl = tubes(t)
    r.count[#r.count + 1] = #tl
    for _, u in ipairs(tl) do
      r.radius[#r.radius + 1] = u.radius
      r.radius_c1[#r.radius_c1 + 1] = u.radius_c1
      if u.polar_deg then r.polar[#r.polar + 1] = u.polar_deg end
      if u.director_angle_deg then r.dir_angle[#r.dir_angle + 1] = u.director_angle_deg end
      r.tips = r.tips + 1
      if u.tip_charge == 1 then r.tips_plus = r.tips_plus + 1 end
      if u.region_charge ~= nil then
        r.region = r.region + 1
        if u.region_charge == 0 then r.region_zero = r.region_zero + 1 end
      end
    end
    if o.apex_charge_mean then r.apex[#r.apex + 1] = o.apex_charge_mean end
    if o.apex_plus_one then r.apex_plus[#r.apex_plus + 1] = o.apex_plus_one end
    if o.first_tube_sweep then r.first[#r.first + 1] = o.first_tube_sweep end
    if o.spacing and o.spacing.n and o.spacing.n >= 2 then
      r.even[#r.even + 1] = o.spacing.evenness
    end
    if t.summary.activity then r.nplus[#r.nplus + 1] = t.summary.activity.fraction end
    if o.clusters then r.clusters[#r.clusters + 1] = o.clusters.count end
    for _, b in ipairs(o.tube_births or {}) do
      r.new_tubes = r.new_tubes + 1
      if b.triplet then r.triplets = r.triplets + 1 end
    end
    for _, row in ipairs(t.series) do
      if type(row.charge) == "number" then
        r.charge_samples = r.charge_samples + 1
        if math.abs(row.charge - 2) < 1e-9 then r.charge_two = r.charge_two + 1 end
      end
    end
  end
  local lists = {}  -- (no new keys while pairs walks r)
  for k, v in pairs(r) do
    if type(v) == "table" then lists[k] = v end
  end
  for k, v in pairs(lists) do r[k .. "_st"] = stats(v) end
  S[d] = r
end

-- ----------------------------------------------------------------------
-- the other sweeps (any may be missing)

local nf = tasks_of(opt.dir .. "/noflip") or {}
local nf_count = {}
for _, t in ipairs(nf) do nf_count[#nf_count + 1] = #tubes(t) end

local ov = tasks_of(opt.dir .. "/overexpress") or {}
local ov_count, ov_trunk, ov_cap = {}, {}, {}
for _, t in ipairs(ov) do
  local n, trunk = 0, 0
  for _, u in ipairs(tubes(t)) do
    n = n + 1
    if u.polar_deg and u.polar_deg > 90 then trunk = trunk + 1 end
  end
  ov_count[#ov_count + 1] = n
  ov_trunk[#ov_trunk + 1] = trunk
  ov_cap[#ov_cap + 1] = n - trunk
end

-- overexpress over time: the sample with the most trunk tubes (tubes.csv)
local ov_time = {}
for _, t in ipairs(ov) do
  local rows = read_csv(t.dir .. "/tubes.csv") or {}
  local per = {}
  for _, row in ipairs(rows) do
    local s = row.sweep
    if type(s) == "number" then
      per[s] = per[s] or {n = 0, trunk = 0}
      per[s].n = per[s].n + 1
      if type(row.polar_deg) == "number" and row.polar_deg > 90 then
        per[s].trunk = per[s].trunk + 1
      end
    end
  end
  local best
  for s, p in pairs(per) do
    if not best or p.trunk > best.trunk or (p.trunk == best.trunk and s < best.sweep) then
      best = {sweep = s, n = p.n, trunk = p.trunk}
    end
  end
  ov_time[#ov_time + 1] = best
end

local cal, cal_total = tasks_of(opt.dir .. "/calibrate")
cal = cal or {}
local cal_by = {}
for _, t in ipairs(cal) do
  local f = tonumber(t.params.fraction)
  if f then
    cal_by[f] = cal_by[f] or {nplus = {}, tubes = {}}
    local fm = t.summary.fraction_mean
    if fm then table.insert(cal_by[f].nplus, fm) end
    table.insert(cal_by[f].tubes, #tubes(t))
  end
end
local cal_f = {}
for f in pairs(cal_by) do cal_f[#cal_f + 1] = f end
table.sort(cal_f)

-- ----------------------------------------------------------------------
-- figures

local fig = opt.figures
local tmp = os.tmpname()
os.remove(tmp)
assert(tentacle.mkdir(tmp))
local made = {}

local function render(frame, png, view, color, extra)
  if not frame then return false end
  local o = {view = view, color = color, width = 600, height = 600, fill = 0.85}
  for k, v in pairs(extra or {}) do o[k] = v end
  local ok, err = tentacle.render_vtu(frame, png, o)
  if not ok then io.stderr:write("reproduce: ", err, "\n") end
  return ok
end

local function gnuplot(script)
  local path = tmp .. "/plot.gp"
  local f = assert(io.open(path, "w"))
  f:write(script)
  f:close()
  return os.execute("gnuplot '" .. path .. "' 2>&1")
end

-- the run of a scenario to show: the seed whose tube count is the median
local function shown(list)
  if #list == 0 then return nil end
  local sorted = {}
  for _, t in ipairs(list) do sorted[#sorted + 1] = t end
  table.sort(sorted, function(a, b)
    local na, nb = #tubes(a), #tubes(b)
    if na ~= nb then return na < nb end
    return a.seed < b.seed
  end)
  return sorted[(#sorted + 1) // 2]
end

do  -- aster, ring, none side by side, from the side and from the top
  local panels = {}
  for _, d in ipairs(DEFECTS) do
    local t = shown(by[d])
    local frame = t and last_frame(t.dir)
    for _, view in ipairs{"side", "top"} do
      local png = string.format("%s/%s-%s.png", tmp, d, view)
      if render(frame, png, view, "activity") then
        panels[#panels + 1] = {png = png, title = string.format("%s, %s (seed %d, %d tubes)",
          LABEL[d], view, t.seed, #tubes(t))}
      end
    end
  end
  if #panels == 6 then
    local order = {1, 3, 5, 2, 4, 6}  -- row 1: side views, row 2: top views
    local gp = {"set terminal pngcairo size 1500,1050 font 'Sans,12'",
                "set output '" .. fig .. "/reproduction.png'",
                "set multiplot layout 2,3 margins 0.01,0.99,0.01,0.95 spacing 0.01,0.05",
                "unset border; unset tics; unset key; set size ratio -1"}
    for _, i in ipairs(order) do
      gp[#gp + 1] = string.format("set title \"%s\"", panels[i].title)
      gp[#gp + 1] = string.format("plot '%s' binary filetype=png with rgbimage", panels[i].png)
    end
    gp[#gp + 1] = "unset multiplot"
    if gnuplot(table.concat(gp, "\n") .. "\n") then made.scenarios = "reproduction.png" end
  end
end

do  -- overexpression, coloured by mean curvature, with its colour bar
  local t = shown(ov)
  if t and render(last_frame(t.dir), fig .. "/reproduction-overexpress.png", "front", "H",
                  {width = 700, height = 700}) then
    made.overexpress = "reproduction-overexpress.png"
  end
  local u = shown(nf)
  if u and render(last_frame(u.dir), fig .. "/reproduction-noflip.png", "front", "activity",
                  {width = 500, height = 500}) then
    made.noflip = "reproduction-noflip.png"
  end
end

if #cal_f > 0 then  -- the calibration: <N+>/N and the tube count
  local pts = tmp .. "/cal.dat"
  local f = assert(io.open(pts, "w"))
  for _, x in ipairs(cal_f) do
    local a, b = stats(cal_by[x].nplus), stats(cal_by[x].tubes)
    f:write(string.format("%.6g %.6g %.6g %.6g %.6g\n", x, a.mean or 0, a.sd or 0, b.mean or 0,
                          b.sd or 0))
  end
  f:close()
  local reps = 0
  for _, x in ipairs(cal_f) do reps = math.max(reps, #cal_by[x].nplus) end
  local ok = gnuplot(table.concat({
    "set terminal pngcairo size 720,480 font 'Sans,11'",
    "set output '" .. fig .. "/reproduction-calibrate.png'",
    string.format("set title 'steady state against target (%d seeds per point, mean +- sd)'", reps),
    "set xlabel 'N0+/N (target)'", "set ylabel '<N+>/N'", "set y2label 'tubes at the end'",
    "set xrange [0:1]", "set yrange [0:1.05]", "set y2range [0:*]", "set y2tics", "set ytics nomirror",
    "set key top left", "set grid",
    "plot x title '<N+> = N0+' with lines dashtype 2 lc rgb '#888888', \\",
    string.format("  '%s' using 1:2:3 title '<N+>/N' with yerrorlines pt 7 lc rgb '#1f4e9e', \\", pts),
    string.format("  '%s' using 1:4:5 axes x1y2 title 'tubes' with yerrorlines pt 5 lc rgb '#c8102e'", pts),
  }, "\n") .. "\n")
  if ok then made.calibrate = "reproduction-calibrate.png" end
end
os.execute("rm -rf '" .. tmp .. "'")

-- ----------------------------------------------------------------------
-- the verdicts: each a stated criterion on the measured numbers

local function verdict(ok, partly)
  if ok then return "agrees" end
  if partly then return "partly" end
  return "disagrees"
end

local rows = {}
local function claim(text, measured, v, criterion)
  rows[#rows + 1] = {text, measured, v, criterion}
end

local function per_scenario(fn)
  local parts = {}
  for _, d in ipairs(DEFECTS) do parts[#parts + 1] = LABEL[d] .. ": " .. fn(S[d]) end
  return table.concat(parts, "; ")
end

local all3 = function(test)
  for _, d in ipairs(DEFECTS) do if not test(S[d]) then return false end end
  return true
end
local any3 = function(test)
  for _, d in ipairs(DEFECTS) do if test(S[d]) then return true end end
  return false
end

claim("Several tubular tentacles grow around the head, with an aster, a ring or no defect there",
  per_scenario(function(r) return pm(r.count_st, "%.1f") .. " tubes" end),
  verdict(all3(function(r) return (r.count_st.mean or 0) >= 2 and (r.count_st.min or 0) >= 1 end),
          any3(function(r) return (r.count_st.mean or 0) >= 1 end)),
  "agrees: mean >= 2 tubes in each scenario and every seed has one; partly: some scenario has >= 1 on average")

do  -- insensitive to the defect: pairwise differences of the mean counts
  local worst, txt = 0, {}
  for i = 1, 3 do
    for j = i + 1, 3 do
      local a, b = S[DEFECTS[i]].count_st, S[DEFECTS[j]].count_st
      if a.n > 1 and b.n > 1 then
        local se = math.sqrt(a.sem ^ 2 + b.sem ^ 2)
        local z = se > 0 and math.abs(a.mean - b.mean) / se or (a.mean == b.mean and 0 or math.huge)
        worst = math.max(worst, z)
        txt[#txt + 1] = string.format("%s-%s %+.1f (%.1f SE)", DEFECTS[i], DEFECTS[j],
                                      a.mean - b.mean, z)
      end
    end
  end
  claim("Tentacle formation is insensitive to the head defect",
    #txt > 0 and ("differences of the mean tube counts: " .. table.concat(txt, ", ")) or "(too few seeds)",
    #txt > 0 and verdict(worst <= 2, worst <= 3) or "(untested)",
    "agrees: every pairwise difference within 2 combined standard errors; partly: within 3")
end

claim("The emergent number of tentacles nearly agrees with reality (hydra: about 4-8)",
  per_scenario(function(r) return pm(r.count_st, "%.1f") end),
  verdict(all3(function(r) local m = r.count_st.mean or 0 return m >= 4 and m <= 8 end),
          any3(function(r) local m = r.count_st.mean or 0 return m >= 3 and m <= 9 end)),
  "agrees: every scenario's mean in [4, 8]; partly: some scenario's mean in [3, 9]")

claim("Each tube carries a +1 defect at its tip",
  per_scenario(function(r) return frac(r.tips_plus, r.tips) .. " tubes" end),
  verdict(all3(function(r) return r.tips > 0 and r.tips_plus >= 0.8 * r.tips end),
          any3(function(r) return r.tips > 0 and r.tips_plus >= 0.5 * r.tips end)),
  "agrees: >= 80% of the tubes in every scenario; partly: >= 50% in some")

claim("Each tube is charge neutral: its +1 tip is balanced by two -1/2 defects near its base",
  per_scenario(function(r) return frac(r.region_zero, r.region) .. " tubes with region charge 0" end),
  verdict(all3(function(r) return r.region > 0 and r.region_zero >= 0.8 * r.region end),
          any3(function(r) return r.region > 0 and r.region_zero >= 0.5 * r.region end)),
  "agrees: >= 80% of the tubes neutral in every scenario; partly: >= 50% in some")

do
  local k, n = 0, 0
  for _, d in ipairs(DEFECTS) do k, n = k + S[d].charge_two, n + S[d].charge_samples end
  claim("The total charge over the surface is always +2",
    frac(k, n) .. " samples of all scenario runs at exactly +2",
    verdict(n > 0 and k == n, n > 0 and k >= 0.99 * n),
    "agrees: every sample; partly: >= 99%")
end

claim("The pinned head +1 is a place holder where tubes do not form (aster, ring)",
  "fraction of samples with net charge +1 within 3.5 a0 of the apex: aster " ..
  pm(S.aster.apex_plus_st) .. ", ring " .. pm(S.ring.apex_plus_st) ..
  "; mean net apex charge: aster " .. pm(S.aster.apex_st) .. ", ring " .. pm(S.ring.apex_st),
  verdict((S.aster.apex_plus_st.mean or 0) >= 0.8 and (S.ring.apex_plus_st.mean or 0) >= 0.8,
          (S.aster.apex_plus_st.mean or 0) >= 0.5 or (S.ring.apex_plus_st.mean or 0) >= 0.5),
  "agrees: the head reads +1 in >= 80% of the samples with either pinned defect; partly: >= 50% with one")

claim("Tube radius is set by c_perp (preferred 1/c_perp = 1 a0)",
  per_scenario(function(r)
    return "1/c1 " .. pm(r.radius_c1_st) .. ", circumference " .. pm(r.radius_st) .. " a0 per tube"
  end),
  verdict(all3(function(r) local m = r.radius_c1_st.mean return m and m >= 0.8 and m <= 1.5 end),
          any3(function(r) local m = r.radius_c1_st.mean return m and m >= 0.6 and m <= 2 end)),
  "agrees: mean 1/c1 radius in [0.8, 1.5] a0 in every scenario (the mesh cannot resolve much " ..
  "below 1); partly: in [0.6, 2] in some")

claim("Actin is axial on the tubes (directors along the tube axis)",
  per_scenario(function(r) return pm(r.dir_angle_st, "%.0f") .. " deg median angle to the axis" end),
  verdict(all3(function(r) local m = r.dir_angle_st.mean return m and m <= 20 end),
          any3(function(r) local m = r.dir_angle_st.mean return m and m <= 35 end)),
  "agrees: mean <= 20 deg in every scenario; partly: <= 35 deg in some")

claim("Active vertices self-organise into clusters: active and inactive vertices both on the cap",
  per_scenario(function(r)
    return "N+/N " .. pm(r.nplus_st, "%.3f") .. ", clusters " .. pm(r.clusters_st, "%.1f")
  end),
  verdict(all3(function(r) local m = r.nplus_st.mean return m and m < 0.97 and (r.clusters_st.mean or 0) >= 2 end),
          any3(function(r) local m = r.nplus_st.mean return m and m < 0.99 end)),
  "agrees: final N+/N below 0.97 and >= 2 active clusters on average in every scenario; " ..
  "partly: N+/N below 0.99 in some")

claim("A new tube nucleates as a -1/2, +1, -1/2 triplet",
  per_scenario(function(r) return frac(r.triplets, r.new_tubes) .. " new tubes with a triplet born near the base" end),
  (function()
    local k, n = 0, 0
    for _, d in ipairs(DEFECTS) do k, n = k + S[d].triplets, n + S[d].new_tubes end
    if n == 0 then return "(untested)" end
    return verdict(k >= 0.5 * n, k > 0)
  end)(),
  "agrees: >= half of the new tubes have births of net charge 0 with a +1 and -1/2s near " ..
  "their base within the preceding window (docs/observables.md); partly: some")

claim("No tubes grow without link flips",
  #nf_count > 0 and (pm(stats(nf_count), "%.1f") .. " tubes") or "(not run)",
  #nf_count > 0 and verdict(stats(nf_count).max == 0, stats(nf_count).mean < 1) or "(untested)",
  "agrees: no tube in any seed; partly: below one on average")

claim("With c_perp on every vertex, tubes grow all over the body, the trunk included",
  #ov_count > 0 and string.format("at the end: %s tubes, %s on the trunk (base polar angle > 90 deg); " ..
    "at the sample with most trunk tubes: %s", pm(stats(ov_count), "%.1f"), pm(stats(ov_trunk), "%.1f"),
    (function()
      local parts = {}
      for i, b in ipairs(ov_time) do
        parts[#parts + 1] = string.format("seed %d sweep %d: %d of %d", ov[i].seed, b.sweep, b.trunk, b.n)
      end
      return table.concat(parts, ", ")
    end)()) or "(not run)",
  #ov_count > 0 and verdict((stats(ov_trunk).mean or 0) >= 1 and (stats(ov_cap).mean or 0) >= 1,
                            (stats(ov_trunk).mean or 0) > 0) or "(untested)",
  "agrees: on average >= 1 tube on the trunk and >= 1 on the cap at the end; partly: some trunk tube")

do  -- calibration: monotone, sigmoid, threshold near 0.5
  local means = {}
  for _, x in ipairs(cal_f) do means[#means + 1] = stats(cal_by[x].nplus).mean or 0 / 0 end
  local mono = #means >= 3
  for i = 2, #means do if not (means[i] >= means[i - 1] - 0.02) then mono = false end end
  local below, above = {}, {}
  for _, x in ipairs(cal_f) do
    local c = stats(cal_by[x].tubes).mean or 0
    if x < 0.45 then below[#below + 1] = c elseif x > 0.55 then above[#above + 1] = c end
  end
  local txt = {}
  for i, x in ipairs(cal_f) do
    txt[#txt + 1] = string.format("%.1f: %.3f / %.1f", x, means[i], stats(cal_by[x].tubes).mean or 0)
  end
  claim("<N+>/N rises monotonically with N0+/N (the paper: along a sigmoid; the shape is in the figure)",
    #txt > 0 and ("N0+/N: <N+>/N / tubes = " .. table.concat(txt, ", ")) or "(not run)",
    #means >= 3 and verdict(mono, false) or "(untested)",
    "agrees: the mean never falls by more than 0.02 from one N0+/N to the next")
  local b, a = stats(below), stats(above)
  claim("No tubes form below a threshold N0+/N of about 0.5",
    #txt > 0 and string.format("mean tubes below 0.45: %s; above 0.55: %s", pm(b, "%.1f"),
                               pm(a, "%.1f")) or "(not run)",
    (#below > 0 and #above > 0) and
      verdict(b.max == 0 and (a.mean or 0) >= 1, (b.mean or 0) < (a.mean or 0)) or "(untested)",
    "agrees: no tube at any N0+/N below 0.45 and >= 1 on average above 0.55; partly: fewer below than above")
end

-- ----------------------------------------------------------------------
-- the page

local L = {}
local function w(s) L[#L + 1] = s or "" end
local function esc(s) return (tostring(s):gsub("|", "\\|")) end

w("# Reproduction of Mukherjee & Sain")
w()
w("Written by `scripts/reproduce` from the runs it made (the last section by")
w("`scripts/resolution`); every number below is read from the runs'")
w("`summary.json` and `series.csv`. Do not edit by hand.")
w()
if quick then
  w("**This is a `--quick` run: few seeds and short, small runs. Its numbers are")
  w("indicative only; the verdicts of the full run are the ones to quote.**")
  w()
end
w("| | |")
w("| --- | --- |")
w("| command | `" .. esc(opt.command) .. "` |")
w("| machine | " .. esc(opt.machine) .. " |")
w("| date | " .. os.date("!%Y-%m-%d %H:%M UTC") .. " |")
w(string.format("| scenario runs | %d complete of %d (aster, ring, no defect) |", #sc, sc_total))
do
  local t = sc[1]
  if t then
    local p = tentacle.read_json(t.dir .. "/params.json") or {}
    local v = p.params or p
    local keys = {"n", "equilibrate", "sweeps", "reading", "kappa", "body_ratio", "kpar", "kperp",
                  "eps_ll", "c_perp", "fraction", "mu_n", "f_switch", "zones"}
    local parts = {}
    for _, k in ipairs(keys) do
      local x = v[k]
      if type(x) == "table" then x = x.value end
      if x ~= nil then parts[#parts + 1] = k .. " = " .. tostring(x) end
    end
    w("| scenario parameters | " .. esc(table.concat(parts, ", ")) .. " |")
  end
end
w()
w("## Verdicts")
w()
w("| the paper's claim | measured (mean +- sd over seeds) | verdict | criterion |")
w("| --- | --- | --- | --- |")
for _, r in ipairs(rows) do
  w(string.format("| %s | %s | **%s** | %s |", esc(r[1]), esc(r[2]), esc(r[3]), esc(r[4])))
end
w()
w("## Per scenario")
w()
w("| scenario | runs | tubes | first tube (sweep) | base polar angle (deg) | " ..
  "evenness of the ring | N+/N at the end | active clusters |")
w("| --- | ---: | --- | --- | --- | --- | --- | --- |")
for _, d in ipairs(DEFECTS) do
  local r = S[d]
  w(string.format("| %s | %d | %s | %s | %s | %s | %s | %s |", LABEL[d], r.runs, pm(r.count_st, "%.1f"),
    pm(r.first_st, "%.0f"), pm(r.polar_st, "%.0f"), pm(r.even_st), pm(r.nplus_st, "%.3f"),
    pm(r.clusters_st, "%.1f")))
end
w()
w("Tube counts per seed:")
w()
for _, d in ipairs(DEFECTS) do
  local parts = {}
  for _, t in ipairs(by[d]) do parts[#parts + 1] = string.format("seed %d: %d", t.seed, #tubes(t)) end
  w("- " .. LABEL[d] .. ": " .. table.concat(parts, ", "))
end
w()
if made.scenarios then
  w("## The three head scenarios")
  w()
  w("![aster, ring and no defect at the head, from the side and from the top](" .. made.scenarios .. ")")
  w()
  w("Final frames of the seed with the median tube count; active vertices yellow,")
  w("inactive (and the body, outside the activity zone) blue.")
  w()
end
if #cal_f > 0 then
  w("## Calibration")
  w()
  if made.calibrate then w("![<N+>/N and the tube count against N0+/N](" .. made.calibrate .. ")") w() end
  w(string.format("%d runs complete of %d.", #cal, cal_total or 0))
  w()
  w("| N0+/N | <N+>/N | tubes at the end | seeds |")
  w("| ---: | --- | --- | ---: |")
  for _, x in ipairs(cal_f) do
    w(string.format("| %.2f | %s | %s | %d |", x, pm(stats(cal_by[x].nplus), "%.3f"),
                    pm(stats(cal_by[x].tubes), "%.1f"), #cal_by[x].nplus))
  end
  w()
end
if made.overexpress or made.noflip then
  w("## Overexpression and no link flips")
  w()
  if made.overexpress then
    w("![overexpression: c_perp on every vertex, coloured by the mean curvature H (1/a0)](" ..
      made.overexpress .. ")")
    w()
  end
  if made.noflip then
    w("![no link flips](" .. made.noflip .. ")")
    w()
  end
end

-- the section scripts/resolution writes into the page (between its
-- markers) is kept as it is
do
  local old = io.open(opt.doc, "r")
  local text = old and old:read("a")
  if old then old:close() end
  local block = text and text:match("\n(<!%-%- resolution %-%->.-<!%-%- /resolution %-%->)")
  if block then
    w(block)
    w()
  end
end

local f = assert(io.open(opt.doc .. ".tmp", "w"))
assert(f:write(table.concat(L, "\n"), "\n"))
assert(f:close())
assert(os.rename(opt.doc .. ".tmp", opt.doc))
print("reproduce: " .. opt.doc)
