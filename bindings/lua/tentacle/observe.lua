--[[
observe.lua: the tentacle observables of a run (docs/observables.md),
on top of sim:observe (bindings/lobserve.c). Policy lives here, the
measuring in C.

  observe.params() -> the declarations of the observables' settings
      (tentacle.run's run.params adds them to every run)
  observe.spacing(azimuths) -> how evenly angles ring the axis: {n, gaps
      (sorted, rad), mean, sd, cv, evenness, order}
  observe.tracker{match =, group =, next_id =, next_group =} -> a defect
      tracker: tracker:step(sweep, defects) -> event rows
  observe.tube_tracker{match =, next_id =, next_group =} -> a tube tracker:
      :step(sweep, tubes) -> event rows
  observe.tube_births(rows, window, near) -> per new tube, the defects
      born near its base in the window before it
  observe.frame_reference(sim, Z) -> the body frame's reference
      (tentacle.hydra's build)
  observe.context(P, Z, out, keep) -> ctx: ctx:sample(sim, c_ref) ->
      observation, columns; ctx:rows() (the logs' row counts); ctx:close()
  observe.summary(ctx, sim, c_ref, out) -> the summary's observables
  observe.tube_probe(sweep, reaches, st) -> the defects round each tube
      at one state (probe rows); observe.probe_columns(reaches)

Event rows (events.csv, one row per defect or tube taking part): sweep,
event, group (rows of one event share it), role (born, died, present,
tube), id (the defect's or tube's tracking id), charge (units; for a
tube the charge of its region), x, y, z (the defect's position, or the
tube's base centroid).
]]
local csv = require "tentacle.series"

local observe = {}

local TWO_PI = 2 * math.pi
local DEG = 180 / math.pi

observe.EVENT_COLUMNS = {"sweep", "event", "group", "role", "id", "charge", "x", "y", "z"}
observe.DEFECT_COLUMNS = {"sweep", "id", "charge", "x", "y", "z"}
observe.TUBE_COLUMNS = {"sweep", "id", "length", "radius", "radius_c1", "polar_deg",
                        "azimuth_deg", "tip_charge", "base_charge", "region_charge",
                        "director_angle_deg", "nv", "base_x", "base_y", "base_z"}
observe.COLUMNS = {"apex_charge", "clusters", "cluster_max", "gap_sd_deg", "evenness",
                   "ring_order"}

--[[ observe.params() -> the declarations of the observables' settings ]]
function observe.params()
  return {
    {"apex_reach", "number", 3.5, "a0", "radius of the apex's net charge (apex_charge)", min = 0},
    {"defect_link", "number", 2.5, "a0",
     "charged faces with centroids this close make one defect (sim:defects' link)", above = 0},
    {"track_match", "number", 3, "a0",
     "a defect keeps its id when one of its charge is this close at the next sample", above = 0},
    {"track_group", "number", 4, "a0",
     "defects born or gone within this distance of each other make one event", min = 0},
    {"tube_match", "number", 4, "a0",
     "a tube keeps its id when a base is this close at the next sample", above = 0},
    {"tube_memory", "integer", 1000, "sweeps",
     "a lost tube that is back within this many sweeps keeps its id (tube_back)", min = 0},
    {"birth_window", "integer", 1000, "sweeps",
     "a new tube's births: those within this many sweeps before it", min = 0},
    {"birth_near", "number", 6, "a0", "a new tube's births: those this close to its base",
     min = 0},
  }
end

local function dist(a, b)
  local dx, dy, dz = a[1] - b[1], a[2] - b[2], a[3] - b[3]
  return math.sqrt(dx * dx + dy * dy + dz * dz)
end

--[[ observe.spacing(azimuths) -> nil for none, else {n, gaps, mean, sd,
cv, evenness, order}: the n gaps between neighbouring angles around the
circle (sorted ascending, rad, summing to 2 pi), their mean 2 pi / n and
population sd, cv = sd / mean, evenness = 1 - sum |gap - mean| / (4 pi (1
- 1/n)) (1: evenly spaced, 0: all at one angle; 1 for n = 1), and order
= |mean of exp(i n phi)| (the n-fold circular order: 1 for evenly spaced
angles and also for coincident ones, about 1/sqrt(n) for random) ]]
function observe.spacing(az)
  local n = #az
  if n == 0 then return nil end
  local a = {}
  for i, x in ipairs(az) do a[i] = x % TWO_PI end
  table.sort(a)
  local gaps = {}
  for i = 1, n - 1 do gaps[i] = a[i + 1] - a[i] end
  gaps[n] = a[1] + TWO_PI - a[n]
  table.sort(gaps)
  local mean = TWO_PI / n
  local ss, dev = 0, 0
  for _, g in ipairs(gaps) do
    ss = ss + (g - mean) ^ 2
    dev = dev + math.abs(g - mean)
  end
  local sd = math.sqrt(ss / n)
  local c, s = 0, 0
  for _, x in ipairs(a) do
    c, s = c + math.cos(n * x), s + math.sin(n * x)
  end
  return {n = n, gaps = gaps, mean = mean, sd = sd, cv = sd / mean,
          evenness = n > 1 and 1 - dev / (2 * TWO_PI * (1 - 1 / n)) or 1,
          order = math.sqrt(c * c + s * s) / n}
end

-- greedy matching of prev to cur: pairs allowed by ok(p, c) within d,
-- nearest first (ties by index); returns cur -> prev and prev -> cur
local function match(prev, cur, d, pos, ok)
  local pairs_ = {}
  for i, p in ipairs(prev) do
    for j, c in ipairs(cur) do
      if ok(p, c) then
        local r = dist(pos(p), pos(c))
        if r <= d then pairs_[#pairs_ + 1] = {r, i, j} end
      end
    end
  end
  table.sort(pairs_, function(a, b)
    if a[1] ~= b[1] then return a[1] < b[1] end
    if a[2] ~= b[2] then return a[2] < b[2] end
    return a[3] < b[3]
  end)
  local of_cur, of_prev = {}, {}
  for _, pr in ipairs(pairs_) do
    local i, j = pr[2], pr[3]
    if not of_prev[i] and not of_cur[j] then of_prev[i], of_cur[j] = j, i end
  end
  return of_cur, of_prev
end

local function row(sweep, event, group, role, id, charge, x)
  return {sweep = sweep, event = event, group = group, role = role, id = id, charge = charge,
          x = x[1], y = x[2], z = x[3]}
end

-- the kind of an event from its born and gone defects
local function classify(nb, nd, qb, qd)
  if nd == 0 then return (nb >= 2 and qb == 0) and "nucleate" or "appear" end
  if nb == 0 then return (nd >= 2 and qd == 0) and "annihilate" or "vanish" end
  if qb ~= qd then return "change" end
  if nd == 1 and nb >= 2 then return "split" end
  if nb == 1 and nd >= 2 then return "merge" end
  if nb == 1 and nd == 1 then return "jump" end
  return "regroup"
end

--[[ observe.tracker{match = 3, group = 4, next_id = 1, next_group = 1}
-> tracker. tracker:step(sweep, defects) matches the defects ({charge,
x}) to those of the previous step: pairs of equal charge within match
a0, nearest first, keep the previous defect's id; the rest are born
(new ids) or died. The born and died defects are grouped by single
linkage within group a0, each group one event: nucleate (only born,
two or more, net charge 0: a pair or triplet created), appear (only
born, otherwise), annihilate (only died, two or more, net 0), vanish
(only died, otherwise), split (one died, two or more born, charge
kept), merge (two or more died, one born, charge kept), jump (one died,
one born of the same charge: it moved beyond match), regroup (more of
each, charge kept), change (charge not kept within the group). The first
step reports every defect as present. Returns the event rows, one
per defect taking part; tracker.current holds {id, charge, x} now. ]]
function observe.tracker(o)
  o = o or {}
  local T = {match = o.match or 3, group = o.group or 4, next_id = o.next_id or 1,
             next_group = o.next_group or 1, current = nil}
  function T:step(sweep, defects)
    local rows = {}
    local cur = {}
    for i, d in ipairs(defects) do cur[i] = {charge = d.charge, x = d.x} end
    if not self.current then
      local g = self.next_group
      self.next_group = g + (#cur > 0 and 1 or 0)
      for _, c in ipairs(cur) do
        c.id = self.next_id
        self.next_id = self.next_id + 1
        rows[#rows + 1] = row(sweep, "present", g, "present", c.id, c.charge, c.x)
      end
      self.current = cur
      return rows
    end
    local prev = self.current
    local of_cur, of_prev = match(prev, cur, self.match, function(p) return p.x end,
                                  function(p, c) return p.charge == c.charge end)
    local loose = {}
    for j, c in ipairs(cur) do
      if of_cur[j] then c.id = prev[of_cur[j]].id
      else
        c.id = self.next_id
        self.next_id = self.next_id + 1
        loose[#loose + 1] = {role = "born", d = c}
      end
    end
    for i, p in ipairs(prev) do
      if not of_prev[i] then loose[#loose + 1] = {role = "died", d = p} end
    end
    -- single linkage within group: union-find over the loose ones
    local parent = {}
    for i = 1, #loose do parent[i] = i end
    local function find(i)
      while parent[i] ~= i do i = parent[i] end
      return i
    end
    for i = 1, #loose do
      for j = i + 1, #loose do
        if dist(loose[i].d.x, loose[j].d.x) <= self.group then
          local a, b = find(i), find(j)
          if a ~= b then parent[math.max(a, b)] = math.min(a, b) end
        end
      end
    end
    local groups, order = {}, {}
    for i = 1, #loose do
      local r = find(i)
      if not groups[r] then groups[r] = {} order[#order + 1] = r end
      table.insert(groups[r], loose[i])
    end
    for _, r in ipairs(order) do
      local gr = groups[r]
      local nb, nd, qb, qd = 0, 0, 0, 0
      for _, m in ipairs(gr) do
        if m.role == "born" then nb, qb = nb + 1, qb + m.d.charge
        else nd, qd = nd + 1, qd + m.d.charge end
      end
      local kind = classify(nb, nd, qb, qd)
      local g = self.next_group
      self.next_group = g + 1
      for _, m in ipairs(gr) do
        rows[#rows + 1] = row(sweep, kind, g, m.role, m.d.id, m.d.charge, m.d.x)
      end
    end
    self.current = cur
    return rows
  end
  return T
end

--[[ observe.tube_tracker{match = 4, memory = 1000, next_id = 1,
next_group = 1} -> tracker. tracker:step(sweep, tubes [, next_group])
matches the tubes by their base centroids (nearest first, within match
a0) to those of the previous step; the rest are matched the same way to
the tubes lost at most memory sweeps before (event tube_back: a tube the
detector missed for a while keeps its id); a tube still without a match
is new (tube_new, role tube, charge its region_charge), one without a
successor is lost (tube_lost). next_group, when given, is where group
numbers go on; tracker.current holds {id, charge, base}, tracker.lost
{id, charge, base, sweep}. ]]
function observe.tube_tracker(o)
  o = o or {}
  local T = {match = o.match or 4, memory = o.memory or 1000, next_id = o.next_id or 1,
             next_group = o.next_group or 1, current = {}, lost = {}}
  local function at(p) return p.base end
  local function any() return true end
  function T:event(sweep, kind, t)
    local r = row(sweep, kind, self.next_group, "tube", t.id, t.charge, t.base)
    self.next_group = self.next_group + 1
    return r
  end
  function T:step(sweep, tubes, groups)
    if groups then self.next_group = groups end
    local rows = {}
    local cur = {}
    for i, t in ipairs(tubes) do cur[i] = {base = t.base, charge = t.region_charge or 0} end
    local prev = self.current
    local of_cur, of_prev = match(prev, cur, self.match, at, any)
    local rest, recent = {}, {}
    for j, c in ipairs(cur) do
      if of_cur[j] then c.id = prev[of_cur[j]].id else rest[#rest + 1] = c end
    end
    for _, l in ipairs(self.lost) do
      if l.sweep >= sweep - self.memory then recent[#recent + 1] = l end
    end
    local back = match(recent, rest, self.match, at, any)
    local taken = {}
    for j, c in ipairs(rest) do
      if back[j] then
        c.id = recent[back[j]].id
        taken[c.id] = true
        rows[#rows + 1] = self:event(sweep, "tube_back", c)
      else
        c.id = self.next_id
        self.next_id = self.next_id + 1
        rows[#rows + 1] = self:event(sweep, "tube_new", c)
      end
    end
    local lost = {}
    for _, l in ipairs(recent) do if not taken[l.id] then lost[#lost + 1] = l end end
    for i, p in ipairs(prev) do
      if not of_prev[i] then
        rows[#rows + 1] = self:event(sweep, "tube_lost", p)
        lost[#lost + 1] = {id = p.id, charge = p.charge, base = p.base, sweep = sweep}
      end
    end
    self.current, self.lost = cur, lost
    return rows
  end
  return T
end

--[[ observe.tube_births(rows, window, near) -> list, one per tube_new
row: {sweep, tube (id), base {x, y, z}, region_charge, births = list of
{sweep, id, charge, distance} (the born defects, role born, at most
window sweeps before the tube and at most near a0 from its base,
earliest first), positive, negative (their summed charges), triplet
(positive = +1 and negative = -1: the paper's -1/2, +1, -1/2)} ]]
function observe.tube_births(rows, window, near)
  local out = {}
  for _, r in ipairs(rows) do
    if r.event == "tube_new" then
      local base = {r.x, r.y, r.z}
      local b = {sweep = r.sweep, tube = r.id, base = base, region_charge = r.charge,
                 births = {}, positive = 0, negative = 0}
      for _, d in ipairs(rows) do
        if d.role == "born" and d.sweep <= r.sweep and d.sweep >= r.sweep - window then
          local dd = dist({d.x, d.y, d.z}, base)
          if dd <= near then
            b.births[#b.births + 1] = {sweep = d.sweep, id = d.id, charge = d.charge, distance = dd}
            if d.charge > 0 then b.positive = b.positive + d.charge
            else b.negative = b.negative + d.charge end
          end
        end
      end
      b.triplet = b.positive == 1 and b.negative == -1
      out[#out + 1] = b
    end
  end
  return out
end

--[[ observe.frame_reference(sim, Z) -> {foot = selection, offset = a0}
or nil: the foot of the body plan and the distance along the body axis
from the foot's centroid to the cap's centre (0, 0, z_cap), taken on the
built body; nil without a foot or Z ]]
function observe.frame_reference(sim, Z)
  if not Z or not Z.z_cap then return nil end
  local foot = sim:tag("foot")
  if #foot == 0 then return nil end
  local origin, axis = sim:body_axis(foot)
  if not origin then return nil end
  local offset = 0
  for k, c in ipairs{0, 0, Z.z_cap} do offset = offset + (c - origin[k]) * axis[k] end
  return {foot = foot, offset = offset}
end

-- the body frame now: {centre, axis} or nil
local function frame(sim, ref)
  if not ref then return nil end
  local origin, axis = sim:body_axis(ref.foot)
  if not origin then return nil end
  local c = {}
  for k = 1, 3 do c[k] = origin[k] + ref.offset * axis[k] end
  return {centre = c, axis = axis}
end

-- the tracking state after the last sample of series.csv, from the
-- kept rows of the logs: next ids and group, and both trackers' current
local function continue_logs(out, ev, dl, tl, nrows)
  local series = csv.read(out .. "/series.csv")
  local st = {id = 1, tube = 1, group = 1}
  nrows = math.min(nrows or #series, #series)
  local last = series[nrows] and series[nrows].sweep
  if not last then return st end
  for _, r in ipairs(ev) do
    if r.role == "tube" then st.tube = math.max(st.tube, r.id + 1)
    else st.id = math.max(st.id, r.id + 1) end
    st.group = math.max(st.group, r.group + 1)
  end
  st.defects, st.tubes, st.lost = {}, {}, {}
  local lost = {}
  for _, r in ipairs(ev) do
    if r.event == "tube_lost" then
      lost[r.id] = {id = r.id, charge = r.charge, base = {r.x, r.y, r.z}, sweep = r.sweep}
    elseif r.event == "tube_back" then
      lost[r.id] = nil
    end
  end
  for _, r in ipairs(ev) do  -- in the order they were lost
    if r.event == "tube_lost" and lost[r.id] and lost[r.id].sweep == r.sweep then
      st.lost[#st.lost + 1] = lost[r.id]
    end
  end
  for _, r in ipairs(dl) do
    if r.sweep == last then
      st.defects[#st.defects + 1] = {id = r.id, charge = r.charge, x = {r.x, r.y, r.z}}
    end
  end
  for _, r in ipairs(tl) do
    if r.sweep == last then
      st.tubes[#st.tubes + 1] = {id = r.id, charge = r.region_charge or 0,
                                 base = {r.base_x, r.base_y, r.base_z}}
    end
  end
  return st
end

local function num_or_nil(x, scale)
  return x and x * (scale or 1) or nil
end

--[[ observe.context(P, Z, out, keep) -> ctx, the observables of a
run, with three logs in out: events.csv (the trackers' event rows),
defects.csv (every sample's charged defects with their tracking ids)
and tubes.csv (every sample's tubes with their ids and observables).
keep = {events, defects, tubes [, series =]} row counts continues
existing logs (as series.writer), the trackers taken up where the last
sample of series.csv (its row keep.series when given: the rows the
checkpoint kept) left them, so a resumed run logs what an uninterrupted
one does. The body frame comes from Z.frame (tentacle.hydra.build), the apex from
Z.apex; P holds the settings of observe.params(). ]]
function observe.context(P, Z, out, keep)
  local paths = {out .. "/events.csv", out .. "/defects.csv", out .. "/tubes.csv"}
  local logs = {csv.writer(paths[1], observe.EVENT_COLUMNS, keep and keep[1]),
                csv.writer(paths[2], observe.DEFECT_COLUMNS, keep and keep[2]),
                csv.writer(paths[3], observe.TUBE_COLUMNS, keep and keep[3])}
  local st = {id = 1, tube = 1, group = 1}
  if keep then
    st = continue_logs(out, csv.read(paths[1]), csv.read(paths[2]),
                       csv.read(paths[3]), keep.series)
  end
  local ctx = {P = P, Z = Z, log = logs[1], logs = logs, ref = Z and Z.frame or nil,
               defects = observe.tracker{match = P.track_match, group = P.track_group,
                                         next_id = st.id, next_group = st.group},
               tubes = observe.tube_tracker{match = P.tube_match, memory = P.tube_memory,
                                            next_id = st.tube}}
  ctx.defects.current = st.defects
  if st.tubes then ctx.tubes.current, ctx.tubes.lost = st.tubes, st.lost end
  function ctx:observe(s, c_ref)
    local f = frame(s, self.ref)
    return s:observe{c_ref = c_ref, centre = f and f.centre, axis = f and f.axis,
                     apex = self.Z and self.Z.apex, apex_reach = self.P.apex_reach,
                     link = self.P.defect_link}, f
  end
  function ctx:sample(s, c_ref)
    local r = self:observe(s, c_ref)
    local sweep = s:sweeps()
    if r.defects then
      for _, e in ipairs(self.defects:step(sweep, r.defects)) do self.logs[1]:row(e) end
      for _, d in ipairs(self.defects.current) do
        self.logs[2]:row{sweep = sweep, id = d.id, charge = d.charge, x = d.x[1], y = d.x[2],
                         z = d.x[3]}
      end
    end
    for _, e in ipairs(self.tubes:step(sweep, r.tubes, self.defects.next_group)) do
      self.logs[1]:row(e)
    end
    self.defects.next_group = self.tubes.next_group
    for i, t in ipairs(r.tubes) do
      self.logs[3]:row{sweep = sweep, id = self.tubes.current[i].id, length = t.length,
                       radius = t.radius, radius_c1 = t.radius_c1,
                       polar_deg = num_or_nil(t.polar, DEG),
                       azimuth_deg = num_or_nil(t.azimuth, DEG), tip_charge = t.tip_charge,
                       base_charge = t.base_charge, region_charge = t.region_charge,
                       director_angle_deg = num_or_nil(t.director_angle, DEG), nv = t.nv,
                       base_x = t.base[1], base_y = t.base[2], base_z = t.base[3]}
    end
    local az = {}
    for _, t in ipairs(r.tubes) do az[#az + 1] = t.azimuth end
    local sp = #az == #r.tubes and observe.spacing(az) or nil
    local cols = {apex_charge = r.apex_charge, clusters = r.clusters and #r.clusters,
                  cluster_max = r.clusters and (r.clusters[1] or 0),
                  gap_sd_deg = sp and sp.sd * DEG, evenness = sp and sp.evenness,
                  ring_order = sp and sp.order}
    return r, cols
  end
  function ctx:rows() return {self.logs[1].rows, self.logs[2].rows, self.logs[3].rows} end
  function ctx:close() for _, l in ipairs(self.logs) do l:close() end end
  return ctx
end

local function degrees(list)
  local t = {}
  for i, x in ipairs(list) do t[i] = x * DEG end
  return t
end

--[[ observe.summary(ctx, sim, c_ref, out) -> the summary's observables:
{frame, first_tube_sweep (the first sample of series.csv with a tube),
apex_charge (now), apex_charge_mean and apex_plus_one (the mean apex
charge over the samples of series.csv, and the fraction of them at +1),
tubes (now: id-free, longest first: length, radius, radius_c1,
polar_deg, azimuth_deg, tip_charge, region_charge, director_angle_deg),
spacing (of the tubes' azimuths, degrees), apex_charge, clusters
{count, largest, sizes}, events (rows per event kind), tube_births
(observe.tube_births over events.csv)} ]]
function observe.summary(ctx, sim, c_ref, out)
  local P = ctx.P
  local r, f = ctx:observe(sim, c_ref)
  local S = {frame = f, apex_charge = r.apex_charge, apex_reach = P.apex_reach}
  local na, plus, sum = 0, 0, 0
  for _, row_ in ipairs(csv.read(out .. "/series.csv")) do
    if not S.first_tube_sweep and type(row_.tubes) == "number" and row_.tubes > 0 then
      S.first_tube_sweep = row_.sweep
    end
    if type(row_.apex_charge) == "number" then
      na, sum = na + 1, sum + row_.apex_charge
      if row_.apex_charge == 1 then plus = plus + 1 end
    end
  end
  if na > 0 then S.apex_charge_mean, S.apex_plus_one = sum / na, plus / na end
  S.tubes = {}
  local az = {}
  for i, t in ipairs(r.tubes) do
    S.tubes[i] = {length = t.length, radius = t.radius, radius_c1 = t.radius_c1,
                  polar_deg = t.polar and t.polar * DEG, azimuth_deg = t.azimuth and t.azimuth * DEG,
                  tip_charge = t.tip_charge, region_charge = t.region_charge,
                  director_angle_deg = t.director_angle and t.director_angle * DEG,
                  band_vertices = t.nband, vertices = t.nv, base = t.base}
    az[#az + 1] = t.azimuth
  end
  local sp = #az == #r.tubes and observe.spacing(az) or nil
  if sp then
    S.spacing = {n = sp.n, gaps_deg = degrees(sp.gaps), mean_deg = sp.mean * DEG,
                 sd_deg = sp.sd * DEG, cv = sp.cv, evenness = sp.evenness, order = sp.order}
  end
  if r.clusters then
    local sizes = {}
    for i = 1, math.min(#r.clusters, 50) do sizes[i] = r.clusters[i] end
    S.clusters = {count = #r.clusters, largest = r.clusters[1] or 0, sizes = sizes}
  end
  local rows = csv.read(out .. "/events.csv")
  local kinds = {}
  for _, e in ipairs(rows) do kinds[e.event] = (kinds[e.event] or 0) + 1 end
  S.events = kinds
  S.tube_births = observe.tube_births(rows, P.birth_window, P.birth_near)
  return S
end

-- the reach values of the probe (tube radii)
observe.PROBE_REACHES = {1, 1.5, 2, 2.5, 3, 3.5, 4, 5, 6, 8}

local function reach_key(r) return "region_q_" .. (string.format("%g", r):gsub("%.", "_")) end

--[[ observe.probe_columns(reaches) -> the columns of observe.tube_probe's
rows ]]
function observe.probe_columns(reaches)
  local c = {"sweep", "tube", "radius", "length", "base_x", "base_y", "base_z", "polar_deg"}
  for _, r in ipairs(reaches) do c[#c + 1] = reach_key(r) end
  for _, k in ipairs{"screening", "half_spacing", "minus1", "minus2"} do c[#c + 1] = k end
  return c
end

--[[ observe.tube_probe(sweep, reaches, st) -> rows, one per tube of
st.tubes (sim:tubes{vertices = true}: radius, length, base, vertices a
selection; polar, if given, in rad), with st.faces (sim:faces()), st.q
(sim:charges()), st.x (sim:positions()) and st.defects ({charge, x}):
sweep, tube (index), radius, length, base_x, base_y, base_z, polar_deg,
region_q_<r> for r in reaches (the net charge of the faces with a vertex
in the tube, its tip included, and of the faces with no vertex in any
tube whose centroid lies within r of its radii of its base centroid:
each tube's disc on its own, overlaps counted for both), screening (the
smallest r of reaches with region_q_<r> <= 0; nil if none), half_spacing
(half the distance of its base to the nearest other tube's base, in its
radii; nil alone), minus1, minus2 (the distances of the two nearest -1/2
defects to its base, in its radii) ]]
function observe.tube_probe(sweep, reaches, st)
  local tubes, faces, q, x = st.tubes, st.faces, st.q, st.x
  local owner = {}
  for i, t in ipairs(tubes) do
    for _, v in ipairs(t.vertices:indices()) do owner[v] = i end
  end
  local rows = {}
  for i, t in ipairs(tubes) do
    rows[i] = {sweep = sweep, tube = i, radius = t.radius, length = t.length,
               base_x = t.base[1], base_y = t.base[2], base_z = t.base[3],
               polar_deg = num_or_nil(t.polar, DEG)}
    for _, r in ipairs(reaches) do rows[i][reach_key(r)] = 0 end
  end
  for f = 1, #q do
    local qf = q[f]
    if qf ~= 0 then
      local a, b, c = faces[3 * f - 2], faces[3 * f - 1], faces[3 * f]
      local mine = {}
      for _, v in ipairs{a, b, c} do if owner[v] then mine[owner[v]] = true end end
      if next(mine) then
        for i in pairs(mine) do
          for _, r in ipairs(reaches) do
            local k = reach_key(r)
            rows[i][k] = rows[i][k] + qf
          end
        end
      else
        local cx = {}
        for k = 1, 3 do cx[k] = (x[3 * a - 3 + k] + x[3 * b - 3 + k] + x[3 * c - 3 + k]) / 3 end
        for i, t in ipairs(tubes) do
          local d = dist(cx, t.base) / t.radius
          for _, r in ipairs(reaches) do
            if d <= r then
              local k = reach_key(r)
              rows[i][k] = rows[i][k] + qf
            end
          end
        end
      end
    end
  end
  for i, t in ipairs(tubes) do
    local w = rows[i]
    for _, r in ipairs(reaches) do
      if w[reach_key(r)] <= 0 and not w.screening then w.screening = r end
    end
    local near = math.huge
    for j, u in ipairs(tubes) do
      if j ~= i then near = math.min(near, dist(t.base, u.base)) end
    end
    if near < math.huge then w.half_spacing = 0.5 * near / t.radius end
    local d = {}
    for _, def in ipairs(st.defects or {}) do
      if def.charge == -0.5 then d[#d + 1] = dist(def.x, t.base) / t.radius end
    end
    table.sort(d)
    w.minus1, w.minus2 = d[1], d[2]
  end
  return rows
end

return observe
