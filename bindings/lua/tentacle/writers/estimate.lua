--[[
writers/estimate.lua: what the run will cost, said before it is spent
(require "tentacle.writers.estimate").

  estimate(P) -> writer: at the start of each invocation, the frames and
      series rows the rest of the run writes and the disk they take (the
      newest frame's size; 24 bytes a series column), against the free
      space in the run's directory (tentacle.disk_free; the environment
      variable TENTACLE_DISK_FREE, bytes, stands in for it in tests):
      past the free space the run is refused unless P.force, above a
      tenth of it a warning. After the first second of sweeps (or the
      first stage of the invocation, if shorter) the rate gives the time
      the rest takes: a warning above a day. params.json's derived
      estimate records the figures ({frames, rows, disk_bytes,
      free_bytes, seconds, sweeps_per_second}).
]]
local tentacle = require "tentacle"
local run = require "tentacle.run"

local DAY = 86400
local COLUMN_BYTES = 24

local function bytes_text(b)
  for _, u in ipairs{{1e12, "TB"}, {1e9, "GB"}, {1e6, "MB"}, {1e3, "kB"}} do
    if b >= u[1] then return string.format("%.3g %s", b / u[1], u[2]) end
  end
  return string.format("%d bytes", math.floor(b))
end

local function file_size(path)
  local f = io.open(path, "rb")
  if not f then return nil end
  local n = f:seek("end")
  f:close()
  return n
end

return function(P)
  local R, est, timed, t_stage
  local w = {}

  -- sweeps, frames and series rows from the run's position to its end
  local function remaining()
    local sweeps, frames, rows = 0, 0, 0
    local fe, se = P.frame_every or 0, P.sample_every or 1
    for i = R.pos.stage, #R.stages do
      local n = R.stages[i].sweeps
      local from = i == R.pos.stage and R.pos.k or 0
      sweeps = sweeps + n - from
      rows = rows + n // se - from // se
      if fe > 0 and n > from then
        frames = frames + n // fe - from // fe + (n % fe ~= 0 and 1 or 0)
      end
    end
    return sweeps, frames, rows
  end

  local function check(sim)
    local sweeps, frames, rows = remaining()
    local frame_bytes = 0
    if frames > 0 then  -- the newest frame's size (about 200 bytes a vertex without one)
      local list = R.saved.frames
      local newest = list and list[#list] or sim:sweeps()
      frame_bytes = file_size(string.format("%s/frames/frame_%08d.vtu", R.out, newest)) or
                    200 * sim:size()
    end
    local disk = frames * frame_bytes + rows * COLUMN_BYTES * #run.COLUMNS
    local free = tonumber(os.getenv("TENTACLE_DISK_FREE") or "") or tentacle.disk_free(R.out)
    est = {sweeps = sweeps, frames = frames, rows = rows, disk_bytes = disk, free_bytes = free}
    pcall(tentacle.record, {estimate = est})
    if not free then return end
    local what = string.format("the rest of the run (%d sweeps) writes about %s (%d frames of %s, " ..
                               "%d series rows) into %s, which has %s free", sweeps,
                               bytes_text(disk), frames, bytes_text(frame_bytes), rows, R.out,
                               bytes_text(free))
    if disk > free then
      if not P.force then
        tentacle.fatal("tentacle.run: " .. what .. ": fewer sweeps, a larger frame_every or " ..
                       "sample_every, or force=1 to run anyway (resume=" .. R.out ..
                       " force=1 continues this run)")
      end
      io.stderr:write("warning: ", what, " (force=1: running anyway)\n")
    elseif disk > free / 10 then
      io.stderr:write("warning: ", what, ": more than a tenth of it\n")
    end
  end

  -- the time the rest takes at the rate of the invocation's first sweeps
  local function timing(s, k)
    if timed or not R.stage then return end
    local dt = tentacle.clock() - t_stage
    local done = k - R.stage.start
    if done <= 0 or dt <= 0 then return end
    timed = true
    local rate = done / dt
    local left = est.sweeps - (s:sweeps() - R.sweeps0)
    est.sweeps_per_second, est.seconds = rate, left / rate
    pcall(tentacle.record, {estimate = est})
    if est.seconds > DAY then
      io.stderr:write(string.format("warning: at %.1f sweeps/s the rest of the run (%d sweeps) " ..
                                    "takes about %s, more than a day\n", rate, left,
                                    run.fmt_time(est.seconds)))
    end
  end

  function w.open(r)
    R = r
    if r.resumed then check(r.sim) end
  end
  w.start = check
  function w.stage_start() t_stage = tentacle.clock() end
  w.seconds, w.fn = 1, function(s, k) timing(s, k) end
  w.stage_done = timing
  return w
end
