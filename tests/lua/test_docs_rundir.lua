-- test_docs_rundir.lua: docs/run-directory.md against the run
-- directories small runs leave, both ways: its Files table names every
-- file a run wrote (and which runs write it) and no file a run did not
-- write, the columns of the CSV logs and of series.csv are the files'
-- headers, its summary.json table names every key (and the fields of
-- every object) the summaries hold and none they do not, and its frames
-- table names every array of a frame. The runs: overexpress (a hydra
-- protocol: directors, an activity, a tube at n = 300 in 1000 sweeps), vesicle (no
-- directors), a vesicle stopped by stop_after (stage, stage_sweep) and
-- one whose frame cannot be written (failed).
local tspec = require "tentacle.spec"
local E = require "testenv"
local tentacle = require "tentacle"

-- the rows of the first table after the heading line `heading`: a list of
-- cell lists (the header and separator rows dropped)
local function table_after(text, heading)
  local rows, seen, inside = {}, false, false
  for line in (text .. "\n"):gmatch("([^\n]*)\n") do
    if line == heading then
      seen = true
    elseif seen and line:sub(1, 1) == "|" then
      inside = true
      local cells = {}
      for c in line:sub(2):gmatch("%s*(.-)%s*|") do cells[#cells + 1] = c end
      rows[#rows + 1] = cells
    elseif inside then
      break
    end
  end
  assert.is_true(#rows > 2, "docs/run-directory.md: a table after '" .. heading .. "'")
  return {table.unpack(rows, 3)}
end

local function ticked(s)
  local t = {}
  for name in s:gmatch("`([^`]+)`") do t[#t + 1] = name end
  return t
end

local function set(list)
  local s = {}
  for _, x in ipairs(list) do s[x] = true end
  return s
end

-- "a, b" of the names in want missing from have
local function missing(want, have)
  local m = {}
  for k in pairs(want) do if not have[k] then m[#m + 1] = k end end
  table.sort(m)
  return table.concat(m, ", ")
end

local function files_in(dir)
  local p = assert(io.popen("cd '" .. dir .. "' && find . -type f | sed 's|^\\./||' | sort"))
  local t = {}
  for line in p:lines() do t[#t + 1] = line end
  p:close()
  return t
end

local function header(path)
  local f = assert(io.open(path))
  local line = f:read("l")
  f:close()
  local t = {}
  for c in (line .. ","):gmatch("([^,]*),") do t[#t + 1] = c end
  return t
end

describe("docs/run-directory.md", function()
  local H = "'" .. tspec.host .. "'"
  local tmp = E.tmp .. "/docs_rundir"
  os.execute("rm -rf '" .. tmp .. "' && mkdir -p '" .. tmp .. "'")
  local doc = assert(tspec.read(E.src .. "/docs/run-directory.md"))
  local small = " sample_every=50 frame_every=50 picture_size=32 quiet=1"
  local runs = {
    hydra = {args = "overexpress n=300 equilibrate=0 sweeps=1000 sample_every=100 " ..
                    "frame_every=500 picture_size=32 quiet=1", hydra = true},
    vesicle = {args = "vesicle nu=4 sweeps=100" .. small},
    stopped = {args = "vesicle nu=4 sweeps=100 stop_after=50" .. small},
    failed = {args = "vesicle nu=4 sweeps=100" .. small, status = 1,
              before = "frames/frame_00000050.vtu"},  -- a directory where a frame goes
  }
  for name, r in pairs(runs) do
    r.dir = tmp .. "/" .. name
    if r.before then os.execute("mkdir -p '" .. r.dir .. "/" .. r.before .. "'") end
    local rc, out = tspec.sh(H .. " run " .. r.args .. " out=" .. r.dir)
    assert.are.equal(r.status or 0, rc, name .. ": " .. out)
    r.summary = assert(tentacle.read_json(r.dir .. "/summary.json"))
  end
  assert.is_true(#runs.hydra.summary.tubes > 0, "the hydra run has a tube")
  assert.are.equal("run", runs.stopped.summary.stage, "the stopped run says where")
  assert.is_truthy(runs.failed.summary.failed, "the failed run says why")

  it("names every file a run leaves, and which runs leave it", function()
    local rows = table_after(doc, "## Files")
    for _, name in ipairs{"hydra", "vesicle"} do
      local r = runs[name]
      local files = files_in(r.dir)
      local matched = {}
      for _, row in ipairs(rows) do
        local file, by = ticked(row[1])[1], row[2]
        assert.is_truthy(by == "every run" or by == "hydra protocols",
                         file .. ": 'written by' is 'every run' or 'hydra protocols', not " .. by)
        local pat = "^" .. file:gsub("[%.%-]", "%%%0"):gsub("NNNNNNNN", ("%%d"):rep(8)) .. "$"
        local n = 0
        for _, f in ipairs(files) do
          if f:find(pat) then n, matched[f] = n + 1, true end
        end
        local expect = by == "every run" or r.hydra
        if file == "final.png" and not tentacle.render_available then expect = false end
        if expect then
          assert.is_true(n > 0, name .. " run: the table names " .. file .. ", not written")
        else
          assert.are.equal(0, n, name .. " run: " .. file .. " written, the table says " .. by)
        end
        -- the logs' columns as the table gives them
        local cols = row[3]:match("columns: (.-)%. ") or row[3]:match("columns: (.-) %(")
        if cols and n > 0 then
          assert.are.same(ticked(cols), header(r.dir .. "/" .. file), file .. "'s columns")
        end
      end
      for _, f in ipairs(files) do
        assert.is_true(matched[f] == true, name .. " run wrote " .. f .. ", not in the table")
      end
    end
    -- frames at the start, every frame_every sweeps of a stage, each stage end
    local frames = {}
    for _, f in ipairs(files_in(runs.hydra.dir)) do
      frames[#frames + 1] = f:match("^frames/frame_(%d+)%.vtu$")
    end
    assert.are.same({"00000000", "00000500", "00001000"}, frames, "the frames' sweeps")
  end)

  it("names every series.csv column", function()
    local cols = {}
    for _, row in ipairs(table_after(doc, "### series.csv")) do
      for _, c in ipairs(ticked(row[1])) do cols[#cols + 1] = c end
    end
    for _, name in ipairs{"hydra", "vesicle"} do
      local have = header(runs[name].dir .. "/series.csv")
      assert.are.equal("", missing(set(have), set(cols)), name .. ": columns not in the table")
      assert.are.equal("", missing(set(cols), set(have)), name .. ": columns the run lacks")
      assert.are.equal(#have, #cols, "each column once")
    end
  end)

  it("names every summary.json key and the fields of each object", function()
    local keys, fields, optional = {}, {}, {}
    for _, row in ipairs(table_after(doc, "### summary.json")) do
      local k = ticked(row[1])
      for _, x in ipairs(k) do keys[x] = true end
      if row[2] ~= "" then
        assert.are.equal(1, #k, "fields are given for one key at a time: " .. row[1])
        fields[k[1]] = set(ticked(row[2]))
        optional[k[1]] = {}
        for f in row[2]:gmatch("`([^`]+)` %(only") do optional[k[1]][f] = true end
      end
    end
    local have, have_fields = {}, {}
    for _, r in pairs(runs) do
      for k, v in pairs(r.summary) do
        have[k] = true
        if fields[k] and type(v) == "table" then
          have_fields[k] = have_fields[k] or {}
          local items = #v > 0 and v or {v}
          for _, item in ipairs(items) do
            for f in pairs(item) do have_fields[k][f] = true end
          end
        end
      end
    end
    assert.are.equal("", missing(have, keys), "summary keys not in the table")
    assert.are.equal("", missing(keys, have), "keys in the table no summary holds")
    for k, doc_fields in pairs(fields) do
      local got = have_fields[k] or {}
      assert.are.equal("", missing(got, doc_fields), "fields of " .. k .. " not in the table")
      local absent = {}
      for f in pairs(doc_fields) do
        if not got[f] and not optional[k][f] then absent[f] = true end
      end
      assert.are.equal("", missing(absent, {}), "fields of " .. k .. " in the table, in no summary")
    end
  end)

  it("names every array of a frame", function()
    local point, cell = {}, {}
    for _, row in ipairs(table_after(doc, "### Frames")) do
      for _, a in ipairs(ticked(row[1])) do
        if row[1]:find("(cell)", 1, true) then cell[a] = true else point[a] = true end
      end
    end
    local text = assert(tspec.read(runs.hydra.dir .. "/frames/frame_00001000.vtu"))
    local function arrays(section)
      local body = text:match("<" .. section .. "[^>]*>(.-)</" .. section .. ">")
      assert.is_truthy(body, "the frame's " .. section)
      local t = {}
      for a in body:gmatch('Name="([^"]+)"') do t[a] = true end
      return t
    end
    local p, c = arrays("PointData"), arrays("CellData")
    assert.are.equal("", missing(p, point), "point arrays not in the table")
    assert.are.equal("", missing(point, p), "point arrays in the table, not in the frame")
    assert.are.equal("", missing(c, cell), "cell arrays not in the table")
    assert.are.equal("", missing(cell, c), "cell arrays in the table, not in the frame")
  end)
end)
