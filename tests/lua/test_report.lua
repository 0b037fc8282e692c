-- test_report.lua: tentacle report opened in a real headless browser
-- (chromium-headless-shell, Debian): every image of the page and its
-- video element load from disk (no failed request), and the numbers of
-- its summary table are summary.json's; a sweep directory's page too.
local tspec = require "tentacle.spec"
local tentacle = require "tentacle"
local E = require "testenv"

-- the browser, or nil
local function browser()
  for _, b in ipairs{"chromium-headless-shell", "chromium"} do
    local rc, out = tspec.sh("command -v " .. b)
    if rc == 0 then return (out:gsub("%s+$", "")) end
  end
end

-- a copy of the page with a checker appended; the DOM after loading:
-- body gets data-images "LOADED/TOTAL" and data-video "ok", "none" or
-- "error CODE"
local CHECK = [[
<script>
window.addEventListener('load', function () {
  var imgs = document.images, ok = 0;
  for (var i = 0; i < imgs.length; i++) if (imgs[i].complete && imgs[i].naturalWidth > 0) ok++;
  document.body.setAttribute('data-images', ok + '/' + imgs.length);
  var v = document.querySelector('video');
  if (!v) { document.body.setAttribute('data-video', 'none'); return; }
  var done = function (s) { document.body.setAttribute('data-video', s); };
  if (v.readyState >= 1) done('ok');
  v.addEventListener('loadedmetadata', function () { done('ok'); });
  v.addEventListener('error', function () { done('error ' + (v.error && v.error.code)); });
  v.load();
});
</script>
</body>]]

local function open_in_browser(bin, page)
  local html = assert(tspec.read(page))
  local probe = page:gsub("%.html$", "") .. ".probe.html"
  local f = assert(io.open(probe, "w"))
  f:write((html:gsub("</body>", function() return CHECK end)))
  f:close()
  local rc, out = tspec.sh("timeout 120 " .. tspec.quote(bin) .. " --headless --no-sandbox " ..
                           "--disable-gpu --allow-file-access-from-files " ..
                           "--virtual-time-budget=10000 --dump-dom 'file://" .. probe .. "'" ..
                           " 2>/dev/null")
  assert.are.equal(0, rc, "browser\n" .. out:sub(1, 2000))
  return out
end

describe("report", function()
  teardown(tspec.cleanup)

  it("opens in a browser with every image and the movie, numbers as summary.json", function()
    local bin = browser()
    if not bin then
      print("skip: no chromium-headless-shell (Debian package chromium-headless-shell)")
      return
    end
    if not tentacle.render_available then
      print("skip: the kernel was built without cairo")
      return
    end
    local H = tspec.quote(tspec.host)
    local r = tspec.run("aster", {n = 500, equilibrate = 200, sweeps = 400, frame_every = 100,
                                  seed = 5})
    local have_ffmpeg = tspec.sh("command -v ffmpeg") == 0
    if have_ffmpeg then
      local rc, out = tspec.sh(H .. " movie " .. tspec.quote(r.dir) .. " size=128")
      assert.are.equal(0, rc, out)
    end
    local rc, out = tspec.sh(H .. " report " .. tspec.quote(r.dir))
    assert.are.equal(0, rc, out)
    local dom = open_in_browser(bin, r.dir .. "/report.html")
    local loaded, total = dom:match('data%-images="(%d+)/(%d+)"')
    assert.is_truthy(total and tonumber(total) >= 3, "pictures and a plot\n" .. dom:sub(1, 500))
    assert.are.equal(total, loaded, "every image loaded")
    local video = dom:match('data%-video="([^"]*)"')
    assert.are.equal(have_ffmpeg and "ok" or "none", video, "the movie")
    -- the summary table's exact values
    local S = r.summary
    local want = {sweeps = S.sweeps, fraction = S.activity.fraction, tubes = #S.tubes,
                  total_charge = S.total_charge, e_total = S.energy.total,
                  wall_seconds = S.wall_seconds}
    for k, v in pairs(want) do
      local shown = dom:match('data%-key="' .. k .. '" data%-value="([^"]*)"')
      assert.is_truthy(shown, "the page shows " .. k)
      assert.are.equal(v, tonumber(shown), k)
    end
    assert.are.equal(S.protocol, dom:match('data%-key="protocol" data%-value="([^"]*)"'))
    -- one row per tube in the tube table
    local rows = 0
    for _ in (dom:match('<table id="tubes">(.-)</table>') or ""):gmatch("<tr>") do rows = rows + 1 end
    assert.are.equal(#S.tubes + 1, rows, "tube table")
  end)

  it("opens a sweep directory's report with no failed request", function()
    local bin = browser()
    if not bin then
      print("skip: no chromium-headless-shell (Debian package chromium-headless-shell)")
      return
    end
    local H = tspec.quote(tspec.host)
    local sw = E.tmp .. "/report-sweep"
    os.execute("rm -rf " .. tspec.quote(sw))
    local rc, out = tspec.sh(H .. " sweep aster n=300 equilibrate=100 sweeps=100 defect=aster,none" ..
                             " seeds=1-2 quiet=1 out=" .. tspec.quote(sw))
    assert.are.equal(0, rc, out)
    rc, out = tspec.sh(H .. " report " .. tspec.quote(sw))
    assert.are.equal(0, rc, out)
    local dom = open_in_browser(bin, sw .. "/report.html")
    local loaded, total = dom:match('data%-images="(%d+)/(%d+)"')
    -- four final pictures and the plot (when gnuplot is there)
    assert.is_truthy(total and tonumber(total) >= 4, dom:sub(1, 500))
    assert.are.equal(total, loaded, "every image loaded")
    assert.is_truthy(dom:find('<table id="results">', 1, true), "results table")
  end)
end)
