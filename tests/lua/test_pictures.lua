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

  it("plots a run and a sweep's mean and spread over replicas", function()
    local H = tspec.quote(tspec.host)
    local sw = E.tmp .. "/pictures-sweep"
    os.execute("rm -rf " .. tspec.quote(sw))
    local rc, out = tspec.sh(H .. " sweep aster n=300 equilibrate=100 sweeps=200 sample_every=50" ..
                             " defect=aster,none seeds=1-3 quiet=1 out=" .. tspec.quote(sw))
    assert.are.equal(0, rc, out)
    local D = assert(pictures.plot_data(sw))
    assert.are.equal(2, #D.groups, "two grid points")
    assert.are.equal("defect=aster", D.groups[1].name)
    assert.are.equal(1, #D.stages, "one stage boundary")
    assert.are.equal(100, D.stages[1].sweep, "after the equilibration's last row")
    -- the mean and sample sd of N+/N at sweep 250 over the three replicas,
    -- from their series.csv files
    local series = require "tentacle.series"
    for gi, defect in ipairs{"aster", "none"} do
      local xs = {}
      for seed = 1, 3 do
        local name = string.format("%d_defect-%s_seed-%d", (gi - 1) * 3 + seed - 1, defect, seed)
        for _, r in ipairs(series.read(sw .. "/" .. name .. "/series.csv")) do
          if r.sweep == 250 then xs[#xs + 1] = r.fraction end
        end
      end
      assert.are.equal(3, #xs, "three replicas at sweep 250")
      local m = (xs[1] + xs[2] + xs[3]) / 3
      local sd = math.sqrt(((xs[1] - m) ^ 2 + (xs[2] - m) ^ 2 + (xs[3] - m) ^ 2) / 2)
      local row
      for _, r in ipairs(D.groups[gi].rows) do if r.sweep == 250 then row = r end end
      assert.is_truthy(math.abs(row.fraction[1] - m) < 1e-12, "mean " .. defect)
      assert.is_truthy(math.abs(row.fraction[2] - sd) < 1e-12, "sd " .. defect)
      assert.are.equal(3, row.fraction[3], "count")
    end
    local have_gnuplot = tspec.sh("command -v gnuplot") == 0
    if not have_gnuplot then
      print("skip: gnuplot not installed (Debian package gnuplot-nox): no picture check")
      return
    end
    rc, out = tspec.sh(H .. " plot " .. tspec.quote(sw) .. " out=" .. tspec.quote(sw .. "/p.png"))
    assert.are.equal(0, rc, out)
    rc, out = tspec.sh("/usr/bin/python3 '" .. E.src .. "/tests/png_stats.py' " ..
                       tspec.quote(sw .. "/p.png"))
    assert.are.equal(0, rc, out)
    local w, h = out:match("(%d+) (%d+)")
    -- five panels (tubes, N+/N, apex charge, energy, acceptance) of 220 px
    assert.are.equal(900, tonumber(w), out)
    assert.are.equal(5 * 220 + 40, tonumber(h), out)
    rc, out = tspec.sh(H .. " plot " .. tspec.quote(sw .. "/0_defect-aster_seed-1") .. " out=" ..
                       tspec.quote(sw .. "/p.svg"))
    assert.are.equal(0, rc, out)
    assert.is_truthy((tspec.read(sw .. "/p.svg") or ""):find("<svg", 1, true), "an SVG")
    rc, out = tspec.sh(H .. " plot " .. tspec.quote(sw) .. " out=x.pdf")
    assert.is_truthy(rc == 2 and out:find(".png or .svg", 1, true), out)
  end)
end)
