--[[
writers/progress.lua: the progress line of a run on stderr (require
"tentacle.writers.progress").

  progress(P) -> writer: in each stage that runs, the stage, its sweeps,
      the rate, the ETA, N+ and the last sample's tubes; on a terminal
      rewritten every 0.5 s, else a line every tenth of the stage. Silent
      with P.quiet.
]]
local tentacle = require "tentacle"
local run = require "tentacle.run"

return function(P)
  local R, st, t_stage, k_stage
  local tty = tentacle.isatty()
  local w = {}

  local function line(s, k, final)
    local dt = tentacle.clock() - t_stage
    local rate = dt > 0 and (k - k_stage) / dt or 0
    local act = s:activity_info()
    local text = string.format("%-11s %9d / %d sweeps  %7.1f sweeps/s  ETA %-7s  N+ %d",
      st.name, k, st.sweeps, rate, rate > 0 and run.fmt_time((st.sweeps - k) / rate) or "?",
      act and act.nplus or 0)
    local last = R.last_row
    if last and last.tubes then text = text .. string.format("  tubes %d", last.tubes) end
    if tty then
      io.stderr:write("\r", text, "\27[K", final and "\n" or "")
    else
      io.stderr:write(text, "\n")
    end
    io.stderr:flush()
  end

  function w.open(r) R = r end
  function w.stage_start(_, stage)
    st = nil
    if P.quiet or R.quiet or stage.upto <= stage.start then return end
    st, t_stage, k_stage = stage, tentacle.clock(), stage.start
    if tty then
      w.hooks = {{seconds = 0.5, fn = function(s, k) line(s, k) end}}
    else
      local step = math.max(1, -(-stage.sweeps // 10))
      w.hooks = {{every = step, fn = function(s, k) if k < stage.sweeps then line(s, k) end end}}
    end
  end
  function w.stage_done(s, k)
    if st then line(s, k, true) end
    w.hooks = nil
  end
  return w
end
