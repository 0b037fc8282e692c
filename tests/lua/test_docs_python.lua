-- test_docs_python.lua: the Python snippets of docs/python.md, each taken
-- from the page and run with Debian's /usr/bin/python3 on two small runs
-- (overexpress: a tube; aster: an activity zone smaller than the surface),
-- and what they print checked against the run's summary.json and
-- series.csv as read here. Without pandas, numpy or vtk the test fails
-- when CI is set (scripts/test) and is skipped with a message otherwise.
local tspec = require "tentacle.spec"
local E = require "testenv"

local PY = "/usr/bin/python3"

-- the ```python blocks of the page
local function snippets(text)
  local t = {}
  for code in text:gmatch("```python\n(.-)```") do t[#t + 1] = code end
  return t
end

local function numbers(s)
  local t = {}
  for x in s:gmatch("[-+]?%d+%.?%d*[eE]?[-+]?%d*") do t[#t + 1] = tonumber(x) end
  return t
end

describe("docs/python.md", function()
  local H = "'" .. tspec.host .. "'"
  local tmp = E.tmp .. "/docs_python"
  os.execute("rm -rf '" .. tmp .. "' && mkdir -p '" .. tmp .. "'")
  local code = snippets(assert(tspec.read(E.src .. "/docs/python.md")))

  it("has snippets that read a run directory and print what it holds", function()
    assert.are.equal(3, #code, "three snippets: the standard library, pandas, VTK")
    if not os.execute(PY .. " -c 'import pandas, numpy, vtkmodules' 2>/dev/null") then
      assert.is_falsy(os.getenv("CI"), PY .. " cannot import pandas, numpy and vtk " ..
                      "(Debian python3-pandas, python3-paraview); scripts/setup installs them")
      print("skip: " .. PY .. " cannot import pandas, numpy and vtk")
      return
    end
    for i, c in ipairs(code) do
      local f = assert(io.open(tmp .. "/snippet" .. i .. ".py", "w"))
      f:write(c)
      f:close()
    end
    local runs = {
      overexpress = "overexpress n=300 equilibrate=0 sweeps=1000 sample_every=100 frame_every=500",
      aster = "aster n=300 equilibrate=20 sweeps=100 sample_every=20 frame_every=50",
    }
    for name, args in pairs(runs) do
      local dir = tmp .. "/" .. name
      local rc, out = tspec.sh(H .. " run " .. args .. " picture_size=32 quiet=1 out=" .. dir)
      assert.are.equal(0, rc, out)
      local s = tspec.json(dir .. "/summary.json")
      local series = tspec.csv(dir .. "/series.csv")
      local function py(i)
        local rc_, text = tspec.sh(PY .. " '" .. tmp .. "/snippet" .. i .. ".py' '" .. dir .. "'")
        assert.are.equal(0, rc_, name .. ": snippet " .. i .. "\n" .. text)
        return text
      end

      -- the standard library: summary.json, series.csv, tubes.csv, defects.csv
      local out1 = py(1)
      assert.is_truthy(out1:find("complete: True sweeps: " .. s.sweeps .. "\n", 1, true), out1)
      local _, ntube = out1:gsub("\ntube: length ", "")
      assert.are.equal(#s.tubes, ntube, name .. ": a line per tube\n" .. out1)
      local sweep, e = out1:match("last sample: sweep (%d+) E = (%S+) kT")
      assert.are.equal(s.sweeps, tonumber(sweep), out1)
      assert.are.equal(s.energy.total, tonumber(e), "the last row's energy is the summary's")
      assert.are.equal(#s.tubes, tonumber(out1:match("(%d+) tubes at the last sample")), out1)
      local charges = {}
      for i, d in ipairs(s.defects) do charges[i] = d.charge end
      table.sort(charges)
      assert.are.same(charges, numbers(out1:match("defect charges: (%b[])")), out1)

      -- pandas: the grow stage's mean fraction, tubes per sample, charge per sample
      local out2 = py(2)
      local sum, n, tubes, total = 0, 0, {}, {}
      for i, r in ipairs(series) do
        if r.stage == "grow" then sum, n = sum + r.fraction, n + 1 end
        tubes[i] = r.tubes
        total[r.charge] = true
      end
      local mean = tonumber(out2:match("mean N%+/N over grow: (%S+)"))
      assert.is_true(math.abs(mean - sum / n) <= 1e-12 * math.abs(sum / n), out2)
      assert.are.same(tubes, numbers(out2:match("tubes per sample: (%b[])")), out2)
      assert.are.same({2}, numbers(out2:match("total charge per sample: (%b[])")), out2)
      local seen = {}
      for q in pairs(total) do seen[#seen + 1] = q end
      assert.are.same({2}, seen, "series.csv: charge 2 at every sample")

      -- VTK and numpy: the last frame's activity zone and charge
      local out3 = py(3)
      local fs, nv, nz, frac = out3:match("sweep (%d+): (%d+) vertices, (%d+) in the activity " ..
                                          "zone, N%+/N = (%S+)")
      assert.are.equal(s.sweeps, tonumber(fs), out3)
      assert.are.equal(s.activity.n, tonumber(nz), "the frame's activity zone is the summary's")
      assert.is_true(math.abs(tonumber(frac) - s.activity.fraction) < 1e-6, out3)
      local labels = 0
      for label, count in out3:match("zone labels: (%b{})"):gmatch("(%d+): (%d+)") do
        assert.is_truthy(label == "2" or label == "3" or label == "5", "a hydra label\n" .. out3)
        labels = labels + tonumber(count)
      end
      assert.are.equal(tonumber(nv), labels, "every vertex labelled")
      if name == "aster" then
        assert.is_true(tonumber(nz) < tonumber(nv), "the activity zone is the cap only")
      end
      assert.is_truthy(out3:find("total charge: 2.0\n", 1, true), out3)
    end
  end)
end)
