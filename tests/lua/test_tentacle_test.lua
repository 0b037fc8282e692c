-- test_tentacle_test.lua: `tentacle test` on a spec that fails on purpose
-- exits non-zero and names the spec file and the line of the failed
-- assertion; on passing specs it exits 0; luacheck with the project's
-- .luacheckrc rejects a protocol that reads an undefined global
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
