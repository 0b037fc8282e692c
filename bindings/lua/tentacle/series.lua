--[[
series.lua: the CSV files of a run (series.csv, events.csv, defects.csv,
tubes.csv): a writer that flushes every row and can continue a file from
a checkpoint, and a reader.

  series.writer(path, columns [, keep]) -> writer (:row(t), :try_row(t),
      :close(), :try_close(), .rows)
  series.read(path) -> the rows of such a file
]]
local series = {}

--[[ series.writer(path, columns [, keep]) -> writer: a CSV file with a
header row; writer:row(t) writes t[column] for each column and flushes,
raising when the write or the flush fails (a full disk); writer:try_row(t)
-> true, or nil and the message, instead; writer.rows counts the rows
written whole; writer:close() (raises) or writer:try_close(). keep = k
continues an existing file: its header and first k rows are kept (written
to path.tmp and renamed over path, so a failure leaves the old file), the
rest dropped. ]]
function series.writer(path, columns, keep)
  local header = table.concat(columns, ",")
  local f
  local function check(what, ok, err)
    if not ok then error(path .. ": " .. what .. " failed: " .. tostring(err), 3) end
    return ok
  end
  if keep then
    local old = io.open(path, "r")
    if not old then error(path .. ": missing (cannot continue the series)", 2) end
    local lines = {}
    for line in old:lines() do
      lines[#lines + 1] = line
      if #lines > keep then break end
    end
    old:close()
    if lines[1] ~= header then
      error(path .. ": its header is not this run's (" .. tostring(lines[1]) .. ")", 2)
    end
    if #lines < keep + 1 then
      error(string.format("%s: has %d rows, the checkpoint counts %d", path, #lines - 1, keep), 2)
    end
    local tmp = path .. ".tmp"
    local t = check("open", io.open(tmp, "w"))
    check("write", t:write(table.concat(lines, "\n", 1, keep + 1), "\n"))
    check("flush", t:flush())
    check("close", t:close())
    check("rename", os.rename(tmp, path))
    f = check("open", io.open(path, "a"))
  else
    f = check("open", io.open(path, "w"))
    check("write", f:write(header, "\n"))
  end
  check("flush", f:flush())
  local w = {rows = keep or 0}
  function w:try_row(t)
    local out = {}
    for i, c in ipairs(columns) do
      local v = t[c]
      if math.type(v) == "float" then out[i] = string.format("%.17g", v)
      else out[i] = tostring(v == nil and "" or v) end
    end
    if not f then return nil, path .. ": write after close" end
    local ok, err = f:write(table.concat(out, ","), "\n")
    if ok then ok, err = f:flush() end
    if not ok then return nil, path .. ": write failed: " .. tostring(err) end
    self.rows = self.rows + 1
    return true
  end
  function w:row(t)
    local ok, err = self:try_row(t)
    if not ok then error(err, 2) end
  end
  function w:try_close()
    if not f then return true end
    local ok, err = f:close()
    f = nil
    if not ok then return nil, path .. ": close failed: " .. tostring(err) end
    return true
  end
  function w:close()
    local ok, err = self:try_close()
    if not ok then error(err, 2) end
  end
  return w
end

--[[ series.read(path) -> list of rows (tables by column name;
numbers where the text is one) ]]
function series.read(path)
  local f = io.open(path, "r")
  if not f then error(path .. ": cannot open", 2) end
  local cols, rows = nil, {}
  for line in f:lines() do
    local t = {}
    for v in (line .. ","):gmatch("([^,]*),") do t[#t + 1] = v end
    if not cols then cols = t
    else
      local r = {}
      for i, c in ipairs(cols) do r[c] = tonumber(t[i]) or t[i] end
      rows[#rows + 1] = r
    end
  end
  f:close()
  return rows
end

return series
