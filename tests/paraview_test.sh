#!/usr/bin/env bash
# ctest paraview_script: tentacle-paraview.py opens a small aster run in
# ParaView offscreen and renders it: a PNG of the size asked for, showing
# both activity colours, and a state file naming the run's collection.
#   paraview_test.sh HOST SCRIPT TMPDIR PVPYTHON XVFB_RUN
# Exit status 0 pass, 1 fail, 77 skipped (no pvpython or xvfb-run).
set -euo pipefail
host=$1 script=$2 tmp=$3 pvpython=${4:-} xvfb=${5:-}
here=$(cd "$(dirname "$0")" && pwd)
if [[ -z $pvpython || $pvpython == *NOTFOUND || -z $xvfb || $xvfb == *NOTFOUND ]]; then
  echo "paraview_script: SKIPPED: needs pvpython and xvfb-run (Debian packages paraview," \
       "python3-paraview, xvfb)"
  exit 77
fi
rm -rf "$tmp" && mkdir -p "$tmp"
"$host" run aster n=500 equilibrate=200 sweeps=300 frame_every=100 seed=2 quiet=1 \
  out="$tmp/run" >/dev/null
ls "$tmp"/run/frames/defects_*.vtp >/dev/null
# xvfb-run's server is sometimes not there yet when ParaView connects
# ("bad X server connection"): that, and only that, is tried again
for try in 1 2 3; do
  if timeout 300 "$xvfb" -a -s "-screen 0 1280x1024x24" "$pvpython" --force-offscreen-rendering \
       "$script" "$tmp/run" --png "$tmp/pv.png" --size 320 >"$tmp/pv.log" 2>&1; then
    break
  fi
  grep -q "bad X server connection" "$tmp/pv.log" && ((try < 3)) || { cat "$tmp/pv.log"; exit 1; }
  echo "paraview_script: no X server yet (try $try), again"
  sleep 2
done
read -r w h ink yellow blue < <(python3 "$here/png_stats.py" "$tmp/pv.png")
echo "pv.png: $w x $h, ink $ink, yellow $yellow, blue $blue"
[[ $w == 320 && $h == 320 ]] || { echo "size $w x $h, expected 320 x 320"; exit 1; }
awk -v y="$yellow" -v b="$blue" 'BEGIN { exit !(y > 0.02 && b > 0.05) }' ||
  { echo "the activity colours are missing"; exit 1; }
grep -q "run.pvd" "$tmp/run/run.pvsm" || { echo "the state does not name run.pvd"; exit 1; }
echo "paraview_script: passed"
