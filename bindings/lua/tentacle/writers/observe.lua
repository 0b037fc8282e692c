--[[
writers/observe.lua: the tentacle observables of a run (require
"tentacle.writers.observe"; tentacle.observe, docs/observables.md).

  observe(P, Z) -> writer: at each sample the tracked defects and tubes
      into events.csv, defects.csv and tubes.csv, and the row's tubes,
      defects, charge and observe.COLUMNS (listed before the series
      writer, it fills those columns of series.csv); the summary's
      observables at the end. Z, the body plan of tentacle.hydra, gives
      the body frame and the apex. Its checkpoint entry "obs" counts the
      logs' rows.
]]
local observe = require "tentacle.observe"

return function(P, Z)
  local R, ctx
  local w = {key = "obs"}
  function w.open(r)
    R = r
    local keep
    if r.resumed and r.saved.obs then
      keep = {r.saved.obs[1], r.saved.obs[2], r.saved.obs[3], series = r.saved.rows}
    end
    ctx = observe.context(P, Z, r.out, keep)
  end
  function w.sample(s, row)
    local r, cols = ctx:sample(s, R.c_ref)
    local defects = r.defects
    row.defects, row.tubes = defects and #defects, defects and #r.tubes or nil
    row.charge = r.total_charge
    for k, v in pairs(cols) do row[k] = v end
  end
  function w.state() return ctx:rows() end
  function w.close(s, summary)
    ctx:close()
    summary.observables = observe.summary(ctx, s, R.c_ref, R.out)
  end
  return w
end
