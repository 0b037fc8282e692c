--[[
writers/frames.lua: the frames of a run (require "tentacle.writers.frames").

  frames(P) -> writer: frames/frame_<sweep>.vtu at the start, every
      P.frame_every sweeps of a stage and at each stage end, and run.pvd,
      the collection by sweep (rewritten after each frame); P.frame_format
      the encoding. Its checkpoint entry "frames" lists the sweeps written,
      so a resumed run's collection names the frames before it (a
      finished run extended drops its stage-end frame when the longer
      schedule has none there).
]]
local tentacle = require "tentacle"

return function(P)
  local R, out
  local sweeps, names, times = {}, {}, {}
  local w = {key = "frames"}

  local function list(sweep)
    names[#names + 1] = string.format("frames/frame_%08d.vtu", sweep)
    times[#times + 1] = sweep
  end
  local function write_pvd()
    local ok, err = tentacle.write_pvd(out .. "/run.pvd", names, times)
    if not ok then return R.fail(err) end
    return true
  end
  local function frame(s)
    if P.frame_every == 0 or R.failure then return not R.failure end
    local sw = s:sweeps()
    if sweeps[#sweeps] == sw then return true end
    local ok, err = s:write_vtu(out .. "/" .. string.format("frames/frame_%08d.vtu", sw),
                                {ascii = P.frame_format == "ascii"})
    if not ok then return R.fail(err) end
    sweeps[#sweeps + 1] = sw
    list(sw)
    return write_pvd()
  end

  function w.open(run)
    R, out = run, run.out
    if P.frame_every > 0 then
      local ok, err = tentacle.mkdir(out .. "/frames")
      if not ok then error(out .. "/frames: " .. tostring(err), 0) end
    end
    for _, sw in ipairs(run.saved.frames or {}) do sweeps[#sweeps + 1] = sw end
    local from = run.extended_from
    if from and P.frame_every > 0 and from % P.frame_every ~= 0 and
       sweeps[#sweeps] == run.sim:sweeps() then
      -- a finished run extended: its stage-end frame is not one the longer
      -- run writes
      os.remove(out .. "/" .. string.format("frames/frame_%08d.vtu", sweeps[#sweeps]))
      sweeps[#sweeps] = nil
    end
    for _, sw in ipairs(sweeps) do list(sw) end
    if run.resumed and (P.frame_every > 0 or #names > 0) then write_pvd() end
  end
  w.start = frame
  w.stage_end = frame
  if P.frame_every > 0 then w.every, w.fn = P.frame_every, frame end
  function w.state() return sweeps end
  function w.close(_, summary) summary.frames = #sweeps end
  return w
end
