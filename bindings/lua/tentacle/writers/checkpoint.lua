--[[
writers/checkpoint.lua: the checkpoints of a run (require
"tentacle.writers.checkpoint").

  checkpoint(P) -> writer: checkpoint.tt (sim:checkpoint, with the run's
      position and every writer's entry as its blob) at the start, every
      P.checkpoint_every sweeps of a stage, every P.checkpoint_seconds of
      wall time, at each stage end, on SIGINT/SIGTERM, after P.stop_after
      sweeps and at the end. The summary's last_checkpoint is the sweep of
      the last one (this invocation or the one resumed).
]]
return function(P)
  local R
  local w = {hooks = {}}

  local function save(s, k)
    if R.failure then return false end
    local ok, err = s:checkpoint(R.out .. "/checkpoint.tt", R.blob(k))
    if not ok then return R.fail(err) end
    R.last_checkpoint = s:sweeps()
    return true
  end

  function w.open(run)
    R = run
    if run.resumed then R.last_checkpoint = run.sim:sweeps() end
  end
  w.start = save
  function w.after_stage(s, i) if i < #R.stages then return save(s) end end
  if P.checkpoint_every > 0 then w.hooks[#w.hooks + 1] = {every = P.checkpoint_every, fn = save} end
  if P.checkpoint_seconds > 0 then
    w.hooks[#w.hooks + 1] = {seconds = P.checkpoint_seconds, fn = save}
  end
  w.finish = save
  function w.close(_, summary) summary.last_checkpoint = R.last_checkpoint end
  return w
end
