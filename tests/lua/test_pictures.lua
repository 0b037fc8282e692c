-- test_pictures.lua: what tentacle render and tentacle movie make of a
-- run (tentacle.pictures): the caption of the final frame says what the
-- run's summary.json says; a movie has as many frames as the run has VTU
-- frames (ffprobe); out=DIR leaves one PNG per frame; without ffmpeg the
-- PNGs stay and the message gives the command; sparse frames are told
-- how to set frame_every.
local tspec = require "tentacle.spec"
local tentacle = require "tentacle"
local pictures = require "tentacle.pictures"
local E = require "testenv"

local function count_png(dir)
  local rc, out = tspec.sh("ls " .. tspec.quote(dir) .. " | grep -c '\\.png$'")
  assert.are.equal(0, rc, out)
  return tonumber(out:match("%d+"))
end

describe("pictures", function()
  teardown(tspec.cleanup)

  it("captions a run's frame and makes a movie of every frame", function()
    if not tentacle.render_available then
      print("skip: the kernel was built without cairo")
      return
    end
    local r = tspec.run("aster", {n = 500, equilibrate = 200, sweeps = 600, frame_every = 100,
                                  seed = 4})
    local frames = assert(pictures.frames(r.dir))
    local rc, out = tspec.sh("ls " .. tspec.quote(r.dir .. "/frames") .. " | grep -c '\\.vtu$'")
    assert.are.equal(0, rc, out)
    local nvtu = tonumber(out:match("%d+"))
    assert.are.equal(nvtu, #frames, "run.pvd lists every VTU frame")

    -- the final frame's caption: protocol, sweep and the summary's numbers
    local S = r.summary
    local cap = pictures.caption(frames[#frames])
    assert.is_truthy(cap:find("aster  sweep " .. S.sweeps, 1, true), cap)
    assert.is_truthy(cap:find(string.format("N+/N %.2f", S.activity.fraction), 1, true), cap)
    assert.is_truthy(cap:find("tubes " .. #S.tubes, 1, true), cap)
    assert.is_truthy(cap:find(string.format("total charge %+g", S.total_charge), 1, true), cap)

    local H = tspec.quote(tspec.host)
    -- a movie: one video frame per VTU frame
    local have_ffmpeg = tspec.sh("command -v ffmpeg && command -v ffprobe") == 0
    if have_ffmpeg then
      local mp4 = r.dir .. "/m.mp4"
      rc, out = tspec.sh(H .. " movie " .. tspec.quote(r.dir) .. " out=" .. tspec.quote(mp4) ..
                         " size=160 view=top color=H")
      assert.are.equal(0, rc, out)
      rc, out = tspec.sh("ffprobe -v error -count_frames -select_streams v:0 " ..
                         "-show_entries stream=nb_read_frames,codec_name,width -of csv=p=0 " ..
                         tspec.quote(mp4))
      assert.are.equal(0, rc, out)
      local codec, width, n = out:match("(%w+),(%d+),(%d+)")
      assert.are.equal("h264", codec, out)
      assert.are.equal(160, tonumber(width), out)
      assert.are.equal(nvtu, tonumber(n), "video frames = VTU frames")
      assert.is_falsy(io.open(mp4 .. ".frames/000001.png"), "the PNGs are removed")
    else
      print("skip: ffmpeg/ffprobe not installed (Debian package ffmpeg): no mp4 check")
    end

    -- out=DIR: the PNG sequence, and the hint for sparse frames
    local seq = r.dir .. "/seq"
    rc, out = tspec.sh(H .. " movie " .. tspec.quote(r.dir) .. " out=" .. tspec.quote(seq) ..
                       " size=96 fps=8")
    assert.are.equal(0, rc, out)
    assert.are.equal(nvtu, count_png(seq), "one PNG per frame")
    assert.is_truthy(out:find("frame_every=10", 1, true), "800 sweeps / (10 s x 8 fps)\n" .. out)

    -- no ffmpeg on the PATH: the PNGs stay, the command is printed
    local bin = r.dir .. "/bin"
    os.execute("mkdir -p " .. tspec.quote(bin))
    for _, p in ipairs{"rm", "mkdir", "ls"} do
      os.execute("ln -sf \"$(command -v " .. p .. ")\" " .. tspec.quote(bin .. "/" .. p))
    end
    local mp4 = r.dir .. "/n.mp4"
    rc, out = tspec.sh("PATH=" .. tspec.quote(bin) .. " " .. H .. " movie " .. tspec.quote(r.dir) ..
                       " out=" .. tspec.quote(mp4) .. " size=96")
    assert.are.equal(1, rc, out)
    assert.is_truthy(out:find("ffmpeg not found", 1, true) and out:find("-framerate 8", 1, true),
                     out)
    assert.are.equal(nvtu, count_png(mp4 .. ".frames"), "the PNGs stay")

    -- bad options are named
    rc, out = tspec.sh(H .. " movie " .. tspec.quote(r.dir) .. " fps=0")
    assert.is_truthy(rc == 2 and out:find("fps 0 outside [1, 120]", 1, true), out)
    rc, out = tspec.sh(H .. " movie " .. tspec.quote(r.dir) .. " colour=H")
    assert.is_truthy(rc == 2 and out:find("unknown option 'colour'", 1, true), out)
    rc, out = tspec.sh(H .. " movie " .. tspec.quote(E.tmp .. "/no-such-run"))
    assert.is_truthy(rc == 1 and out:find("no frames", 1, true), out)
  end)
end)
