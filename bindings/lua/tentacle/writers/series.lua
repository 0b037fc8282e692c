--[[
writers/series.lua: series.csv, a row of run.COLUMNS every P.sample_every
sweeps of a stage (require "tentacle.writers.series").

  series(P) -> writer: each sample's row (the columns a writer before it
      set, such as tentacle.writers.observe's, and the standard ones of
      run.sample; tubes, defects and charge by run.analyse unless a writer
      before it set them). Its checkpoint entry "rows" counts the rows
      written, so a resumed run keeps those and drops the rest.
]]
local run = require "tentacle.run"

return function()
  local R, file
  local w = {key = "rows"}
  function w.open(r)
    R = r
    file = run.series(r.out .. "/series.csv", run.COLUMNS, r.resumed and r.saved.rows or nil)
  end
  function w.sample(s, row)
    if row.tubes == nil and row.defects == nil and row.charge == nil then
      local defects, tubes, charge = run.analyse(s, R.c_ref)
      row.defects, row.tubes, row.charge = defects and #defects, tubes and #tubes, charge
    end
    for k, v in pairs(run.state_row(s, R.stage.name)) do
      if row[k] == nil then row[k] = v end
    end
    local ok, err = file:try_row(row)
    if not ok then return R.fail(err) end
  end
  function w.state() return file.rows end
  function w.close(_, summary)
    summary.series_rows = file.rows
    return file:try_close()
  end
  return w
end
