-- test_render.lua: pictures from Lua (sim:render, tentacle.render_vtu) and
-- from the host (tentacle render FRAME.vtu OUT.png ...): PNGs of the
-- requested size, the object covering a plausible part of the image
-- (a sphere drawn at fill 0.8 of the shorter side covers pi 0.4^2 h/w),
-- both activity colours on a half-active surface, every colour and view,
-- and bad options rejected by name.
local tspec = require "tentacle.spec"
local E = require "testenv"
local tentacle = require "tentacle"

describe("render", function()
  it("draws PNGs of the requested size and rejects bad options", function()
    local tmp = E.tmp .. "/render"
    os.execute("rm -rf '" .. tmp .. "' && mkdir -p '" .. tmp .. "'")

    if not tentacle.render_available then
      print("skip: the kernel was built without cairo")
      return
    end

    local function stats(path)
      local rc, out = tspec.sh("/usr/bin/python3 '" .. E.src .. "/tests/png_stats.py' '" .. path .. "'")
      assert.are.equal(0, rc, "png_stats " .. path .. "\n" .. out)
      local w, h, ink, y, b = out:match("(%d+) (%d+) ([%d.]+) ([%d.]+) ([%d.]+)")
      return tonumber(w), tonumber(h), tonumber(ink), tonumber(y), tonumber(b)
    end

    local sim = tentacle.icosphere{nu = 6, seed = 3}
    sim:set_terms{aniso = true, ll = true}
    sim:activity{zone = sim:all(), fraction = 0.5}
    assert.are.equal((#sim:all() + 1) // 2, #sim:active(), "half active")

    -- activity colours on a half-active sphere
    local png = tmp .. "/half.png"
    assert.is_truthy(sim:render(png, {width = 320, height = 240}), "render")
    local w, h, ink, yellow, blue = stats(png)
    assert.are.equal(320, w, "width") assert.are.equal(240, h, "height")
    local disc = math.pi * 0.4 ^ 2 * 240 / 320
    assert.is_truthy(ink > 0.8 * disc and ink < 1.2 * disc,
      string.format("covered %.3f, a disc %.3f", ink, disc))
    assert.is_truthy(yellow > 0.25 * ink and blue > 0.25 * ink,
      string.format("both colours: yellow %.3f blue %.3f of %.3f", yellow, blue, ink))

    -- every colour and view; scalar colours carry no activity colours
    for _, c in ipairs{"H", "K", "c1", "c2", "kappa", "cperp"} do
      for _, v in ipairs{"front", "side", "top", "iso"} do
        local p = string.format("%s/%s-%s.png", tmp, c, v)
        assert.is_truthy(sim:render(p, {color = c, view = v, width = 64, height = 48}), p)
      end
    end
    w, h, ink = stats(tmp .. "/H-top.png")
    assert.is_truthy(w == 64 and h == 48 and ink > 0.2, "a scalar picture")

    -- bad options raise by name; files fail with a message
    assert.error_contains(function() sim:render(png, {color = "mood"}) end, "invalid color 'mood'")
    assert.error_contains(function() sim:render(png, {view = "below"}) end, "invalid view 'below'")
    assert.error_contains(function() sim:render(png, {width = 4}) end,
      "option 'width' must be in [16, 8192], got 4")
    assert.error_contains(function() sim:render(png, {colour = "H"}) end, "unknown option 'colour'")
    local ok, err = sim:render(tmp .. "/no/such/dir/x.png")
    assert.is_truthy(ok == nil and err:find("x.png", 1, true), "unwritable path: " .. tostring(err))

    -- from a frame, in Lua and through the host
    local frame = tmp .. "/frame.vtu"
    assert.is_truthy(sim:write_vtu(frame), "frame")
    assert.is_truthy(tentacle.render_vtu(frame, tmp .. "/frame.png", {width = 200, height = 200}),
      "render_vtu")
    w, h, ink, yellow, blue = stats(tmp .. "/frame.png")
    assert.is_truthy(w == 200 and h == 200 and yellow > 0.25 * ink and blue > 0.25 * ink,
      "frame colours")
    local H = "'" .. tspec.host .. "'"
    local rc, out = tspec.sh(H .. " render '" .. frame .. "' '" .. tmp .. "/host.png' view=side width=150 height=100")
    assert.are.equal(0, rc, "tentacle render\n" .. out)
    w, h, ink, yellow, blue = stats(tmp .. "/host.png")
    assert.is_truthy(w == 150 and h == 100 and yellow > 0.2 * ink and blue > 0.2 * ink,
      "host picture")
    rc, out = tspec.sh(H .. " render '" .. frame .. "' '" .. tmp .. "/hostH.png' color=H")
    assert.are.equal(0, rc, "color=H\n" .. out)
    assert.are.equal(800, stats(tmp .. "/hostH.png"), "default size")
    rc, out = tspec.sh(H .. " render '" .. frame .. "' '" .. tmp .. "/x.png' colour=H")
    assert.is_truthy(rc == 2 and out:find("unknown option 'colour'", 1, true),
      "host rejects by name\n" .. out)
    rc, out = tspec.sh(H .. " render '" .. frame .. "' '" .. tmp .. "/x.png' width=big")
    assert.is_truthy(rc == 2 and out:find("option 'width': number expected, got 'big'", 1, true),
      out)
    rc, out = tspec.sh(H .. " render '" .. frame .. "' '" .. tmp .. "/x.png' view=under")
    assert.is_truthy(rc == 2 and out:find("invalid view 'under'", 1, true), out)
    rc, out = tspec.sh(H .. " render '" .. tmp .. "/missing.vtu' '" .. tmp .. "/x.png'")
    assert.is_truthy(rc == 1 and out:find("missing.vtu", 1, true), "missing frame\n" .. out)
    local f = assert(io.open(tmp .. "/bad.vtu", "w")) f:write("<VTKFile>nonsense") f:close()
    rc, out = tspec.sh(H .. " render '" .. tmp .. "/bad.vtu' '" .. tmp .. "/x.png'")
    assert.is_truthy(rc == 1 and out:find("bad.vtu", 1, true), "corrupt frame\n" .. out)
    rc = tspec.sh(H .. " render '" .. frame .. "'")
    assert.are.equal(2, rc, "render needs two files")
  end)
end)
