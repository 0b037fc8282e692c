-- test_resume.lua: checkpoints and resume through the host. A run of S1 +
-- S2 sweeps equals, bit for bit (every section of the final checkpoint
-- but the host's blob: mesh, parameters, directors, activity, generator,
-- counters) and row for row (series.csv and the observables' logs
-- events.csv, defects.csv, tubes.csv byte for byte), the same run
-- stopped part-way (stop_after, in either stage; also with threads=2),
-- interrupted by SIGTERM, or killed with SIGKILL (twice) and resumed with
-- resume=DIR. Corrupted
-- and truncated checkpoints are refused with the kernel's message and exit
-- status 1, never a crash; resume rejects parameters that would change
-- the run; resuming a finished run changes nothing.
local T = require "check"
local H = "'" .. T.host .. "'"
local proto = "'" .. T.src .. "/protocols/aster.lua'"
local tmp = T.tmp .. "/resume"
os.execute("rm -rf '" .. tmp .. "' && mkdir -p '" .. tmp .. "'")

-- the state sections of a checkpoint (everything but XTRA), and the blob
local function state(path)
  local d = T.read(path)
  T.ok(d and #d > 40, path .. " exists")
  local nsect = string.unpack("=I4", d, 17)
  local p, parts, blob = 41, {}, nil
  for _ = 1, nsect do
    local tag, es, n = string.unpack("=c4I4I8", d, p)
    local bytes = es * n
    if tag == "XTRA" then blob = d:sub(p + 16, p + 15 + bytes)
    else parts[#parts + 1] = d:sub(p, p + 15 + bytes) end
    p = p + 16 + bytes + (8 - bytes % 8) % 8
  end
  T.eq(p, #d + 1, path .. ": sections cover the file")
  return table.concat(parts), blob
end

local function same_run(a, b, what)
  local sa, sb = state(a .. "/checkpoint.tt"), state(b .. "/checkpoint.tt")
  T.ok(#sa > 1000, "state sections")
  T.ok(sa == sb, what .. ": final state bit-identical")
  T.eq(T.read(b .. "/series.csv"), T.read(a .. "/series.csv"), what .. ": series.csv identical")
  for _, log in ipairs{"events", "defects", "tubes"} do
    T.eq(T.read(b .. "/" .. log .. ".csv"), T.read(a .. "/" .. log .. ".csv"),
         what .. ": " .. log .. ".csv identical")
  end
  T.eq(T.read(b .. "/run.pvd"), T.read(a .. "/run.pvd"), what .. ": run.pvd identical")
  local sm = require("tentacle").read_json(b .. "/summary.json")
  T.ok(sm and sm.complete, what .. ": summary says complete")
end

local function run(args, out, prefix)
  return T.sh((prefix or "") .. H .. " run " .. proto .. " " .. args .. " out=" .. out)
end

-- 1. stop_after in the production stage and in the equilibration stage
local small = "n=200 equilibrate=50 sweeps=450 sample_every=10 frame_every=100 " ..
              "checkpoint_every=60 quiet=1 picture_size=64"
local rc, out = run(small, tmp .. "/full")
T.eq(rc, 0, "full run\n" .. out)
for _, S in ipairs{250, 30} do
  local dir = tmp .. "/stop" .. S
  rc, out = run(small .. " stop_after=" .. S, dir)
  T.eq(rc, 0, "stopped run\n" .. out)
  local sm = require("tentacle").read_json(dir .. "/summary.json")
  T.ok(sm.stopped and not sm.complete and sm.sweeps == S, "stopped at " .. S)
  local _, blob = state(dir .. "/checkpoint.tt")
  T.ok(blob:find("rows " .. (S // 10) .. "\n", 1, true), "the blob counts the series rows\n" .. blob)
  rc, out = T.sh(H .. " run " .. proto .. " resume=" .. dir .. " quiet=1")
  T.eq(rc, 0, "resumed run\n" .. out)
  same_run(tmp .. "/full", dir, "stop_after=" .. S .. " + resume")
  T.eq(T.read(dir .. "/frames/frame_00000500.vtu"), T.read(tmp .. "/full/frames/frame_00000500.vtu"),
       "final frames byte-identical")
  local rec = require("tentacle").read_json(dir .. "/params.json")
  T.ok(rec.resumed and #rec.resumed == 1 and rec.resume == dir, "params.json records the resume")
end

-- the same with split sweeps (threads=2): the second thread's generator is
-- seeded from the sim's every sweep, so the checkpoint holds all there is
rc, out = run(small .. " threads=2", tmp .. "/full2")
T.eq(rc, 0, "full run, two threads\n" .. out)
T.ok(state(tmp .. "/full2/checkpoint.tt") ~= state(tmp .. "/full/checkpoint.tt"),
     "two threads: another chain")
rc, out = run(small .. " threads=2 stop_after=250", tmp .. "/stop2")
T.eq(rc, 0, "stopped run, two threads\n" .. out)
rc, out = T.sh(H .. " run " .. proto .. " resume=" .. tmp .. "/stop2 quiet=1")
T.eq(rc, 0, "resumed run, two threads\n" .. out)
same_run(tmp .. "/full2", tmp .. "/stop2", "threads=2: stop_after=250 + resume")

-- resuming a finished run changes nothing
local before = T.read(tmp .. "/stop250/series.csv")
rc, out = T.sh(H .. " run " .. proto .. " resume=" .. tmp .. "/stop250")
T.ok(rc == 0 and out:find("already complete", 1, true), "finished run\n" .. out)
T.eq(T.read(tmp .. "/stop250/series.csv"), before, "nothing rewritten")

-- 2. SIGTERM and SIGKILL part-way through a longer run
local long = "n=200 equilibrate=50 sweeps=8000 sample_every=50 checkpoint_every=200 " ..
             "frame_every=2000 quiet=1 picture_size=64"
local clock = require("tentacle").clock
local t0 = clock()
rc, out = run(long, tmp .. "/long")
T.eq(rc, 0, "long run\n" .. out)
-- the signals come at fractions of the run's own duration, so they land
-- part-way through on a fast machine as on a slow one (a checkpoint is due
-- every 2.5% of it)
local dur = clock() - t0
local function at(f) return string.format("%.2f", math.max(0.1, f * dur)) end
-- --foreground: timeout signals the run once (without it, the process group
-- again: a second signal, which kills at once by design)
rc, out = run(long, tmp .. "/term", "timeout --foreground --preserve-status -s TERM " .. at(0.4) .. " ")
T.eq(rc, 130, "SIGTERM: exit 130\n" .. out)
local sm = require("tentacle").read_json(tmp .. "/term/summary.json")
T.ok(sm.interrupted and not sm.complete and sm.sweeps < 8050, "interrupted summary")
rc, out = T.sh(H .. " run " .. proto .. " resume=" .. tmp .. "/term quiet=1")
T.eq(rc, 0, "resume after SIGTERM\n" .. out)
same_run(tmp .. "/long", tmp .. "/term", "SIGTERM + resume")

rc, out = run(long, tmp .. "/kill", "timeout -s KILL " .. at(0.35) .. " ")
T.eq(rc, 137, "killed\n" .. out)
T.ok(T.read(tmp .. "/kill/checkpoint.tt"), "a checkpoint survived kill -9")
T.eq(T.read(tmp .. "/kill/summary.json"), nil, "no summary after kill -9")
-- the second time with checkpoints on the clock too (a runtime parameter):
-- the last one before the kill is then at an arbitrary sweep
rc, out = T.sh("timeout -s KILL " .. at(0.35) .. " " .. H .. " run " .. proto .. " resume=" .. tmp ..
               "/kill quiet=1 checkpoint_seconds=0.05")
T.ok(rc == 137 or rc == 0, "resumed, killed again\n" .. out)
rc, out = T.sh(H .. " run " .. proto .. " resume=" .. tmp .. "/kill quiet=1")
T.eq(rc, 0, "resume after kill -9\n" .. out)
same_run(tmp .. "/long", tmp .. "/kill", "kill -9 (twice) + resume")

-- 3. damaged checkpoints: refused by name, exit 1, files left as they were
local good = T.read(tmp .. "/stop30/checkpoint.tt")
local dmg = tmp .. "/damaged"
local function damaged(bytes, what)
  os.execute("rm -rf '" .. dmg .. "' && mkdir -p '" .. dmg .. "'")
  rc, out = run(small .. " stop_after=30", dmg)
  T.eq(rc, 0, "stopped run for damage\n" .. out)
  local f = assert(io.open(dmg .. "/checkpoint.tt", "wb")) f:write(bytes) f:close()
  local series = T.read(dmg .. "/series.csv")
  rc, out = T.sh(H .. " run " .. proto .. " resume=" .. dmg)
  T.eq(rc, 1, what .. ": exit status 1 (not a crash)\n" .. out)
  T.ok(out:find("cannot resume: ", 1, true) and out:find("corrupt checkpoint", 1, true),
       what .. ": the message says so\n" .. out)
  T.eq(T.read(dmg .. "/series.csv"), series, what .. ": series.csv untouched")
  return out
end
local stopped = T.read(tmp .. "/stop30/checkpoint.tt")
T.ok(stopped == good, "copy")
-- run once to get this directory's own checkpoint, then damage it
os.execute("rm -rf '" .. dmg .. "'")
run(small .. " stop_after=30", dmg)
good = T.read(dmg .. "/checkpoint.tt")
math.randomseed(5)
local offsets = {0, 8, 39, 40, 41, #good // 2, #good - 1}
for _ = 1, 3 do offsets[#offsets + 1] = math.random(41, #good - 1) end
for _, n in ipairs(offsets) do
  damaged(good:sub(1, n), "truncated at " .. n)
end
for _, at in ipairs{1, 13, 30, 38, 60, #good // 3, #good - 5, math.random(41, #good)} do
  local b = good:byte(at)
  local bad = good:sub(1, at - 1) .. string.char(b ~ 0x10) .. good:sub(at + 1)
  damaged(bad, "byte " .. at .. " flipped")
end
out = damaged(good:sub(1, #good - 100), "truncated payload")
T.ok(out:find("truncated", 1, true), "a truncation is named\n" .. out)
out = damaged(good:sub(1, 100) .. string.char(good:byte(101) ~ 1) .. good:sub(102), "flipped")
T.ok(out:find("checksum", 1, true), "a bad checksum is named\n" .. out)
-- the intact file resumes
local f = assert(io.open(dmg .. "/checkpoint.tt", "wb")) f:write(good) f:close()
rc, out = T.sh(H .. " run " .. proto .. " resume=" .. dmg .. " quiet=1")
T.eq(rc, 0, "the intact checkpoint resumes after failed attempts\n" .. out)
same_run(tmp .. "/full", dmg, "resume after refused attempts")

-- 3b. a calibration point (fraction_mean: the mean of the measured part of
-- the whole series.csv, written into summary.json) resumes exactly: the
-- stopped run's summary, after the resume, holds the uninterrupted value
local cal = T.src .. "/protocols/calibrate.lua"
local cargs = "n=200 sweeps=200 sample_every=10 fraction=0.8"
rc, out = T.sh(H .. " run '" .. cal .. "' " .. cargs .. " out=" .. tmp .. "/cal-full")
T.eq(rc, 0, "calibration\n" .. out)
rc, out = T.sh(H .. " run '" .. cal .. "' " .. cargs .. " stop_after=120 out=" .. tmp .. "/cal-part")
T.eq(rc, 0, "stopped calibration\n" .. out)
rc, out = T.sh(H .. " run '" .. cal .. "' resume=" .. tmp .. "/cal-part")
T.eq(rc, 0, "resumed calibration\n" .. out)
same_run(tmp .. "/cal-full", tmp .. "/cal-part", "calibration point")
local sf = assert(require("tentacle").read_json(tmp .. "/cal-full/summary.json"))
local sp = assert(require("tentacle").read_json(tmp .. "/cal-part/summary.json"))
T.eq(sp.fraction_samples, 10, "the measured half: 10 samples")
T.eq(string.pack("d", sp.fraction_mean), string.pack("d", sf.fraction_mean),
     "fraction_mean after the resume")

-- 4. what resume refuses
rc, out = T.sh(H .. " run " .. proto .. " resume=" .. tmp .. "/full n=300")
T.ok(rc == 1 and out:find("parameter 'n' cannot be given with resume=DIR", 1, true) and
     out:find("(only checkpoint_seconds, stop_after, quiet may be given)", 1, true),
     "a parameter with resume\n" .. out)
rc, out = T.sh(H .. " run " .. proto .. " resume=" .. tmp .. "/nowhere")
T.ok(rc == 1 and out:find("cannot resume from '" .. tmp .. "/nowhere'", 1, true), "no run there\n" .. out)
rc, out = T.sh(H .. " run '" .. T.src .. "/protocols/ring.lua' resume=" .. tmp .. "/full")
T.ok(rc == 1 and out:find("of protocol 'aster', not 'ring'", 1, true), "another protocol\n" .. out)
os.execute("rm -f '" .. tmp .. "/stop250/checkpoint.tt'")
rc, out = T.sh(H .. " run " .. proto .. " resume=" .. tmp .. "/stop250")
T.ok(rc == 1 and out:find("checkpoint.tt does not exist", 1, true), "no checkpoint\n" .. out)
T.done("resume")
