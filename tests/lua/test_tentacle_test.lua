-- test_tentacle_test.lua: `tentacle test` on a spec that fails on purpose
-- exits non-zero and names the spec file and the line of the failed
-- assertion; on passing specs it exits 0, also from an installed layout;
-- luacheck with the project's .luacheckrc rejects a protocol that reads
-- an undefined global
local tspec = require "tentacle.spec"
local E = require "testenv"

describe("tentacle test", function()
  local H = tspec.quote(tspec.host)
  local fixtures = E.src .. "/tests/lua/fixtures/"

  it("fails on a failing spec and names its file and line", function()
    local rc, out = tspec.sh(H .. " test " .. tspec.quote(fixtures .. "failing_spec.lua"))
    assert.are.equal(1, rc, out)
    assert.is_truthy(out:find("fixtures/failing_spec.lua:6: Expected objects to be equal.", 1, true),
      out)
    assert.is_truthy(out:find("0 successes / 1 failure", 1, true), out)
  end)

  it("passes on passing specs, the module and tentacle.spec found", function()
    local rc, out = tspec.sh(H .. " test " .. tspec.quote(E.src .. "/tests/examples/kernel_spec.lua"))
    assert.are.equal(0, rc, out)
    assert.is_truthy(out:find("3 successes / 0 failures / 0 errors", 1, true), out)
  end)

  it("passes busted's options on", function()
    local rc, out = tspec.sh(H .. " test " .. tspec.quote(fixtures .. "failing_spec.lua") ..
                             " --filter=nothing-matches")
    assert.are.equal(0, rc, out)
    assert.is_truthy(out:find("0 successes / 0 failures", 1, true), out)
  end)

  it("finds tentacle.spec beside the program, as in an installed prefix", function()
    -- PREFIX/bin/tentacle and PREFIX/share/lua/5.4/tentacle/spec.lua, run
    -- from outside the source and build trees, TENTACLE_HOST unset
    finally(tspec.cleanup)
    local prefix = tspec.tmpdir()
    local user = tspec.tmpdir()
    local lua = prefix .. "/share/lua/5.4/tentacle"
    local rc, out = tspec.sh("mkdir -p " .. tspec.quote(prefix .. "/bin") .. " " .. tspec.quote(lua) ..
                             " && cp " .. H .. " " .. tspec.quote(prefix .. "/bin/") ..
                             " && cp -r " .. tspec.quote(E.src .. "/bindings/lua/tentacle") .. "/. " ..
                             tspec.quote(lua) .. " && cp " .. tspec.quote(E.src .. "/protocols") ..
                             "/*.lua " .. tspec.quote(user))
    assert.are.equal(0, rc, out)
    local f = assert(io.open(user .. "/vesicle_spec.lua", "w"))
    f:write([[
local spec = require "tentacle.spec"
describe("vesicle", function()
  teardown(spec.cleanup)
  it("runs", function()
    local r = spec.run(spec.here() .. "/vesicle.lua", {nu = 3, sweeps = 100, sample_every = 10})
    assert.are.equal(10, #r.series)
  end)
end)
]])
    f:close()
    rc, out = tspec.sh("cd " .. tspec.quote(user) .. " && env -u TENTACLE_HOST -u LUA_PATH -u LUA_CPATH " ..
                       tspec.quote(prefix .. "/bin/tentacle") .. " test .")
    assert.are.equal(0, rc, out)
    assert.is_truthy(out:find("1 success / 0 failures / 0 errors", 1, true), out)
  end)

  it("says so when a spec path does not exist", function()
    local rc, out = tspec.sh(H .. " test " .. tspec.quote(fixtures .. "missing_spec.lua"))
    assert.are.equal(1, rc, out)
    assert.is_truthy(out:find("missing_spec.lua", 1, true), out)
  end)
end)

describe("luacheck with .luacheckrc", function()
  it("rejects a protocol with an undefined global", function()
    local src = tspec.quote(E.src)
    local rc, out = tspec.sh("cd " .. src .. " && luacheck --no-color --codes --config .luacheckrc " ..
                             "--filename protocols/undefined_global.lua - < " ..
                             "tests/lua/fixtures/undefined_global.lua")
    assert.are.equal(1, rc, out)
    assert.is_truthy(out:find("protocols/undefined_global.lua:6:18: (W113) accessing undefined " ..
                              "variable 'sweep'", 1, true), out)
  end)
end)
