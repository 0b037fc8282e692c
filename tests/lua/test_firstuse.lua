-- test_firstuse.lua: what a new user reaches for and gets wrong: resume=DIR
-- without the protocol (taken from DIR/params.json), a misspelt protocol
-- (the installed ones listed, the nearest named) and a misspelt parameter
-- (the nearest declared name suggested).
local tspec = require "tentacle.spec"
local E = require "testenv"

describe("first use", function()
  local H = "'" .. tspec.host .. "'"
  local ves = E.src .. "/protocols/vesicle.lua"
  local tmp = E.tmp .. "/firstuse"
  os.execute("rm -rf '" .. tmp .. "' && mkdir -p '" .. tmp .. "/elsewhere'")

  it("resumes a run from its directory alone", function()
    local dir = tmp .. "/ves"
    local rc, out = tspec.sh(H .. " run '" .. ves .. "' nu=4 sweeps=400 sample_every=50 " ..
                             "stop_after=200 quiet=1 out=" .. dir)
    assert.are.equal(0, rc, out)
    assert.is_false(tspec.json(dir .. "/summary.json").complete, "stopped at 200")
    -- no protocol: the file recorded in params.json (an absolute path here)
    rc, out = tspec.sh(H .. " run resume=" .. dir .. " quiet=1")
    assert.are.equal(0, rc, out)
    local s = tspec.json(dir .. "/summary.json")
    assert.is_true(s.complete, out)
    assert.are.equal(400, s.sweeps)
    local p = tspec.json(dir .. "/params.json")
    assert.are.equal(1, #p.resumed, "one resume recorded")
    assert.are.equal("quiet=1", p.resumed[1].args[2], "its arguments after resume=DIR")
    -- the same as a run given its protocol: an uninterrupted run's series
    local ref = tmp .. "/ref"
    rc, out = tspec.sh(H .. " run '" .. ves .. "' nu=4 sweeps=400 sample_every=50 quiet=1 out=" ..
                       ref)
    assert.are.equal(0, rc, out)
    assert.are.equal(tspec.read(ref .. "/series.csv"), tspec.read(dir .. "/series.csv"),
                     "series.csv as an uninterrupted run's")
  end)

  it("takes the installed protocol when the recorded file is not found", function()
    -- recorded as protocols/vesicle.lua relative to the source tree; run elsewhere
    local dir = tmp .. "/rel"
    local rc, out = tspec.sh("cd '" .. E.src .. "' && " .. H .. " run protocols/vesicle.lua " ..
                             "nu=4 sweeps=200 stop_after=100 quiet=1 out=" .. dir)
    assert.are.equal(0, rc, out)
    assert.are.equal("protocols/vesicle.lua", tspec.json(dir .. "/params.json").file)
    rc, out = tspec.sh("cd '" .. tmp .. "/elsewhere' && " .. H .. " run resume=" .. dir ..
                       " quiet=1")
    assert.are.equal(0, rc, out)
    assert.is_true(tspec.json(dir .. "/summary.json").complete, out)
    -- neither the file nor an installed protocol of the recorded name
    local p = tspec.read(dir .. "/params.json"):gsub('"protocol": *"vesicle"', '"protocol": "mine"')
                                               :gsub('"file": *"[^"]*"', '"file": "mine.lua"')
    local f = assert(io.open(dir .. "/params.json", "w"))
    f:write(p)
    f:close()
    rc, out = tspec.sh("cd '" .. tmp .. "/elsewhere' && " .. H .. " run resume=" .. dir)
    assert.are.equal(1, rc, out)
    assert.is_truthy(out:find("cannot resume from '" .. dir .. "': its protocol mine " ..
                              "(mine.lua) is neither a file here nor installed", 1,
                              true), out)
    os.execute("mkdir -p '" .. tmp .. "/number' && echo 5 > '" .. tmp .. "/number/params.json'")
    rc, out = tspec.sh(H .. " run resume=" .. tmp .. "/number")
    assert.are.equal(1, rc, out)
    assert.is_truthy(out:find("its params.json does not hold a JSON object", 1, true), out)
    rc, out = tspec.sh(H .. " run resume=" .. tmp .. "/none")
    assert.are.equal(1, rc, out)
    assert.is_truthy(out:find("cannot resume from '" .. tmp .. "/none': " .. tmp ..
                              "/none/params.json", 1, true), out)
  end)

  it("lists the installed protocols for a name it cannot find", function()
    local rc, out = tspec.sh(H .. " run astr")
    assert.are.equal(1, rc, out)
    assert.is_truthy(out:find("cannot open astr: no such file, and no installed protocol of " ..
                              "that name (did you mean 'aster'?); the installed protocols (", 1,
                              true), out)
    assert.is_truthy(out:find("): aster, calibrate, nematic_shell, nodefect, noflip, " ..
                              "overexpress, ring, spectrum, vesicle\n", 1, true), out)
    rc, out = tspec.sh(H .. " params xyzzy")
    assert.are.equal(1, rc, out)
    assert.is_truthy(out:find("no installed protocol of that name; the installed", 1, true),
                     "nothing near: no suggestion\n" .. out)
    rc, out = tspec.sh(H .. " check '" .. E.src .. "/protocols/vesicel.lua'")
    assert.are.equal(1, rc, out)
    assert.is_truthy(out:find("vesicel.lua: no such file (did you mean '" .. E.src ..
                              "/protocols/vesicle.lua'?)\n", 1, true), out)
  end)

  it("suggests the nearest parameter for a misspelt one", function()
    local rc, out = tspec.sh(H .. " check aster mun=20 out=" .. tmp .. "/c")
    assert.are.equal(1, rc, out)
    assert.is_truthy(out:find("unknown parameter 'mun'; did you mean 'mu_n'? (known: n, ", 1,
                              true), out)
    rc, out = tspec.sh(H .. " check '" .. ves .. "' kapa=20 out=" .. tmp .. "/c")
    assert.are.equal(1, rc, out)
    assert.is_truthy(out:find("unknown parameter 'kapa'; did you mean 'kappa'?", 1, true), out)
    rc, out = tspec.sh(H .. " check '" .. ves .. "' zzzzzz=1 out=" .. tmp .. "/c")
    assert.are.equal(1, rc, out)
    assert.is_truthy(out:find("unknown parameter 'zzzzzz' (known:", 1, true),
                     "nothing near: no suggestion\n" .. out)
  end)
end)
