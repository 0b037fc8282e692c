-- test_host.lua: the host program: --help, --version, params, name=value
-- checking, script errors (exit status, file:line, traceback, outputs
-- kept), interrupts (clean end, exit 130)
local tspec = require "tentacle.spec"
local E = require "testenv"

describe("host", function()
  it("runs scripts with checked name=value arguments, errors and interrupts", function()
    local H = "'" .. tspec.host .. "'"
    local proto = E.src .. "/protocols/"
    local tmp = E.tmp .. "/host"
    os.execute("rm -rf '" .. tmp .. "' && mkdir -p '" .. tmp .. "'")

    local rc, out = tspec.sh(H .. " --help")
    assert.are.equal(0, rc, "--help status")
    assert.is_truthy(out:find("usage: tentacle run PROTOCOL.lua", 1, true), "--help text")
    rc, out = tspec.sh(H .. " --version")
    assert.are.equal(0, rc, "--version status")
    assert.is_truthy(out:find("^tentacle %d+%.%d+%.%d+"), "--version text")
    rc = tspec.sh(H)
    assert.are.equal(2, rc, "no arguments")
    rc, out = tspec.sh(H .. " frobnicate x.lua")
    assert.are.equal(2, rc, "unknown command")
    assert.is_truthy(out:find("unknown command", 1, true), "unknown command text")
    rc = tspec.sh(H .. " params " .. proto .. "aster.lua n=3")
    assert.are.equal(2, rc, "params takes no name=value")

    -- params listing
    rc, out = tspec.sh(H .. " params " .. proto .. "aster.lua")
    assert.are.equal(0, rc, "params status")
    for _, want in ipairs{"aster: aster +1 defect", "name", "type", "default", "unit", "range",
                          "description", "fraction", "number", "0.9", "[0, 1]", "N0+/N",
                          "aster|ring|none", "seed", "out/aster", "kT", "1/a0"} do
      assert.is_truthy(out:find(want, 1, true), "params lists " .. want)
    end
    for _, p in ipairs{"ring", "nodefect", "noflip", "overexpress", "calibrate", "vesicle"} do
      rc, out = tspec.sh(H .. " params " .. proto .. p .. ".lua")
      assert.are.equal(0, rc, "params " .. p)
      assert.is_truthy(out:find("seed", 1, true), "params " .. p .. " lists seed")
    end
    out = select(2, tspec.sh(H .. " params " .. proto .. "calibrate.lua"))
    assert.is_truthy(out:find("measure", 1, true) and out:find("(0, 1]", 1, true),
      "calibrate's own parameters")

    -- name=value rejection
    local function bad(args, ...)
      local code, text = tspec.sh(H .. " run " .. proto .. "vesicle.lua out=" .. tmp .. "/bad " .. args)
      assert.are.equal(1, code, "exit status for " .. args)
      for _, want in ipairs{...} do assert.is_truthy(text:find(want, 1, true),
        args .. ": message has " .. want .. "\n" .. text) end
    end
    bad("foo=1",
      "unknown parameter 'foo' (known: nu, kappa, sweeps, sample_every, temperature, frame_every,",
      "seed, out, quiet; and resume=DIR, more=K, from=CHECKPOINT, overwrite=1)")
    -- a parameter mistake is one line (issue 16: no traceback)
    rc, out = tspec.sh(H .. " run " .. proto .. "vesicle.lua out=" .. tmp .. "/bad kapa=3")
    assert.are.equal(1, rc, "typo status")
    assert.is_truthy(not out:find("traceback", 1, true) and select(2, out:gsub("\n", "")) == 1,
      "a typo gives one line\n" .. out)
    bad("nu=abc", "parameter 'nu': integer expected, got 'abc'")
    bad("nu=2.5", "parameter 'nu': integer expected, got '2.5'")
    bad("nu=0", "parameter 'nu' must be in [1, 100], got 0")
    bad("kappa=-1", "parameter 'kappa' must be in [0, inf], got -1")
    bad("temperature=0", "parameter 'temperature' must be in (0, inf], got 0")
    bad("nu", "argument 'nu': expected name=value")
    bad("nu=3 nu=4", "parameter 'nu' given twice")
    rc, out = tspec.sh(H .. " run " .. proto .. "aster.lua defect=star out=" .. tmp .. "/bad")
    assert.are.equal(1, rc, "bad choice")
    assert.is_truthy(out:find("parameter 'defect' must be one of aster, ring, none, got 'star'", 1, true), out)
    rc, out = tspec.sh(H .. " run " .. proto .. "aster.lua fraction=1.5 out=" .. tmp .. "/bad")
    assert.is_truthy(rc == 1 and out:find("parameter 'fraction' must be in [0, 1], got 1.5", 1, true), out)
    rc, out = tspec.sh(H .. " run " .. proto .. "aster.lua flips=maybe out=" .. tmp .. "/bad")
    assert.is_truthy(rc == 1 and out:find("parameter 'flips': boolean expected, got 'maybe'", 1, true), out)

    -- a good run records parameters, seed and version
    rc, out = tspec.sh(H .. " run " .. proto .. "vesicle.lua nu=3 sweeps=100 seed=42 out=" .. tmp .. "/ves")
    assert.are.equal(0, rc, "vesicle run\n" .. out)
    local json = tspec.read(tmp .. "/ves/params.json")
    assert.is_truthy(json:find('"seed": 42', 1, true) and json:find('"version": "', 1, true) and
         json:find('"file": "' .. proto .. 'vesicle.lua"', 1, true), "params.json record")
    assert.is_truthy(json:find('"nu": {', 1, true) and json:find('"value": 3', 1, true),
      "params.json values")
    assert.is_truthy(tspec.read(tmp .. "/ves/series.csv"):find("^sweep,stage,e_bend,"),
      "series.csv")
    for _, f in ipairs{"summary.json", "final.png", "checkpoint.tt", "run.pvd"} do
      assert.is_truthy(tspec.read(tmp .. "/ves/" .. f), "the run directory has " .. f)
    end

    -- script errors: file:line, message, traceback, exit 1, outputs kept
    local script = tmp .. "/broken.lua"
    local f = io.open(script, "w")
    f:write([[
local tentacle = require "tentacle"
local P = tentacle.params{{"k", "integer", 1, "1", "a parameter"}}
local out = io.open(P.out .. "/partial.txt", "w") out:write("kept\n") out:close()
local function inner() error("something broke") end
inner()
]])
    f:close()
    rc, out = tspec.sh(H .. " run " .. script .. " out=" .. tmp .. "/broken")
    assert.are.equal(1, rc, "script error status")
    assert.is_truthy(out:find("broken.lua:4: something broke", 1, true),
      "file:line and message\n" .. out)
    assert.is_truthy(out:find("stack traceback:", 1, true) and out:find("in local 'inner'", 1, true), "traceback")
    assert.are.equal("kept\n", tspec.read(tmp .. "/broken/partial.txt"), "earlier output kept")
    assert.is_truthy(tspec.read(tmp .. "/broken/params.json"), "params.json kept")
    -- an error inside a stage callback: its file:line, one traceback
    f = io.open(script, "w")
    f:write([[
local tentacle = require "tentacle"
local sim = tentacle.icosphere{nu = 2}
sim:run{sweeps = 10, every = 5, sample = function(s, k)
  if k == 10 then error("bad sample") end
end}
]])
    f:close()
    rc, out = tspec.sh(H .. " run " .. script)
    assert.are.equal(1, rc, "callback error status")
    assert.is_truthy(out:find("broken.lua:4: bad sample", 1, true), "callback file:line\n" .. out)
    local _, ntb = out:gsub("stack traceback:", "")
    assert.are.equal(1, ntb, "one traceback")
    -- a refused value names it and its domain
    f = io.open(script, "w")
    f:write('local t = require "tentacle"\nlocal s = t.icosphere{nu = 2}\ns:set{sigma = 5}\n')
    f:close()
    rc, out = tspec.sh(H .. " run " .. script)
    assert.is_truthy(rc == 1
      and out:find("broken.lua:3: sim:set: sigma must be in (0, 1], got 5", 1, true), out)
    -- syntax error, missing file
    f = io.open(script, "w") f:write("local x = = 1\n") f:close()
    rc, out = tspec.sh(H .. " run " .. script)
    assert.is_truthy(rc == 1 and out:find("broken.lua:1:", 1, true), "syntax error\n" .. out)
    rc, out = tspec.sh(H .. " run " .. tmp .. "/missing.lua")
    assert.is_truthy(rc == 1 and out:find("cannot open", 1, true), "missing script\n" .. out)

    -- interrupts: SIGINT and SIGTERM end the stage cleanly, outputs finished, exit 130
    for _, sig in ipairs{"INT", "TERM"} do
      local dir = tmp .. "/intr-" .. sig
      rc, out = tspec.sh("timeout --foreground --preserve-status -s " .. sig .. " 1.5 " .. H .. " run " .. proto ..
                     "vesicle.lua nu=10 sweeps=100000000 sample_every=10 out=" .. dir)
      assert.are.equal(130, rc, "exit status after SIG" .. sig .. "\n" .. out)
      assert.is_truthy(out:find("interrupted; outputs finished", 1, true), "interrupt message")
      assert.is_truthy(out:find("vesicle: N = 1002,", 1, true) and out:find("(interrupted)", 1, true),
        "the script finished after the stage\n" .. out)
      local csv = tspec.read(dir .. "/series.csv")
      assert.is_truthy(csv and select(2, csv:gsub("\n", "")) > 2, "series.csv has rows")
    end
  end)
end)
