--[[
writers/summary.lua: summary.json and final.png at the end of each
invocation (require "tentacle.writers.summary"); listed last, so the
writers before it have added their entries (and a summary saying
complete is the last thing a run writes).

  summary(P) -> writer: the run's record (complete, interrupted,
      stopped, failed, sweeps, stage, energy, acceptance, area, volume,
      activity, times, the charged defects and tubes now), the entries
      the writers before it and opts.summary(summary, sim) of run.run
      added (theirs win), final.png (P.picture_size, P.picture_view; its
      defects marked, captioned as tentacle.pictures.caption_text) and
      tentacle.record's entries of params.json.
]]
local tentacle = require "tentacle"
local run = require "tentacle.run"

return function(P)
  local R
  local w = {}
  function w.open(r) R = r end
  function w.close(sim, added)
    local pos, stages = R.pos, R.stages
    local done = sim:sweeps() - R.sweeps0
    local seconds = tentacle.clock() - R.clock0
    local e, a, act = sim:energy(), sim:acceptance(), sim:activity_info()
    local summary = {
      protocol = R.info and R.info.protocol or "?", version = tentacle.version,
      complete = pos.stage > #stages and not R.failure, interrupted = R.interrupted,
      stopped = R.stopped, failed = R.failure,
      sweeps = sim:sweeps(), stage = pos.stage <= #stages and stages[pos.stage].name or nil,
      stage_sweep = pos.stage <= #stages and pos.k or nil,
      energy = e, acceptance = {shift = a.shift, rotate = a.rotate, flip = a.flip},
      area = sim:area(), volume = sim:volume(),
      activity = act and {nplus = act.nplus, n = act.n, fraction = act.fraction, A = act.A,
                          target = act.n0plus} or nil,
      wall_seconds = pos.wall, cpu_seconds = pos.cpu,
      sweeps_per_second = seconds > 0 and done / seconds or 0,
      invocation = {sweeps = done, wall_seconds = seconds, resumed = R.resumed},
    }
    local defects, tubes, charge = run.analyse(sim, R.c_ref)
    if defects then
      -- lists even when empty (written [] rather than {})
      summary.defects = setmetatable({}, {__json = "array"})
      summary.tubes = setmetatable({}, {__json = "array"})
      summary.total_charge = charge
      for i, d in ipairs(defects) do
        summary.defects[i] = {charge = d.charge, faces = d.nfaces, position = d.x}
      end
      for i, t in ipairs(tubes) do
        summary.tubes[i] = {length = t.length, radius = t.radius, radius_c1 = t.radius_c1,
                            vertices = t.nv, tip = t.tip, base = t.base,
                            tip_charge = t.tip_charge, base_charge = t.base_charge,
                            parent = t.parent}
      end
      summary.tube_c_ref = R.c_ref
    end
    for k, v in pairs(added) do summary[k] = v end
    if R.opts.summary then R.opts.summary(summary, sim) end
    -- the picture and the record first: a summary saying complete is the
    -- last thing a run writes
    if not R.failure and tentacle.render_available then
      local caption = require("tentacle.pictures").caption_text{
        protocol = summary.protocol, sweep = summary.sweeps,
        fraction = summary.activity and summary.activity.fraction,
        tubes = summary.tubes and #summary.tubes, charge = summary.total_charge}
      local ok, err = sim:render(R.out .. "/final.png", {color = "activity",
                                                         width = P.picture_size or 800,
                                                         height = P.picture_size or 800,
                                                         view = P.picture_view or "front",
                                                         defects = summary.defects ~= nil,
                                                         legend = summary.activity ~= nil,
                                                         caption = caption})
      if not ok then R.fail(err) end
    end
    if not R.failure then
      local ok, err = pcall(tentacle.record, {sweeps_done = sim:sweeps(),
                                              interrupted = R.interrupted,
                                              wall_seconds = pos.wall, cpu_seconds = pos.cpu})
      if not ok then R.fail(tostring(err)) end
    end
    summary.complete = pos.stage > #stages and not R.failure
    summary.failed = R.failure
    local ok, err = tentacle.write_json(R.out .. "/summary.json", summary)
    R.summary = summary
    if not ok then
      if not R.failure then tentacle.fatal(err) end
      R.failure_note = "; summary.json not written either: " .. tostring(err)
    end
  end
  return w
end
