#!/usr/bin/env bash
# The installed package, from outside the source tree (ctest install_*):
#   run.sh BUILD_DIR SOURCE_DIR WORK_DIR host|lua|pkgconfig
# installs BUILD_DIR into WORK_DIR/prefix (cmake --install), then
#   host       checks the pages --help names are installed, runs a protocol
#              by name with the installed PREFIX/bin/tentacle
#              from WORK_DIR (not the source tree), and a copied prefix too
#              (a prefix can move)
#   lua        requires tentacle and tentacle.run from stock lua5.4 with only
#              LUA_PATH / LUA_CPATH set for the prefix, and runs a few sweeps
#   pkgconfig  compiles example.c with pkg-config --cflags --libs tentacle
#              (PKG_CONFIG_PATH=PREFIX/lib/pkgconfig) and runs it
set -euo pipefail
build=$1 src=$2 work=$3 what=$4
p=$work/$what/prefix
rm -rf "${work:?}/${what:?}"
mkdir -p "$work/$what"
cmake --install "$build" --prefix "$p" >/dev/null
cd "$work/$what"
unset LUA_PATH LUA_CPATH
case $what in
  host)
    for f in bin/tentacle lib/lua/5.4/tentacle.so lib/pkgconfig/tentacle.pc \
             share/lua/5.4/tentacle/run.lua share/lua/5.4/tentacle/hydra.lua \
             share/lua/5.4/tentacle/writers/series.lua share/lua/5.4/tentacle/writers/observe.lua \
             share/lua/5.4/tentacle/pictures.lua share/tentacle/tentacle-paraview.py \
             share/tentacle/protocols/aster.lua; do
      [ -e "$p/$f" ] || { echo "not installed: $f" >&2; exit 1; }
    done
    # every page --help names is installed where it says
    "$p/bin/tentacle" --help > help.txt
    grep -q "documentation is in $p/share/doc/tentacle:" help.txt ||
      { echo "--help does not name $p/share/doc/tentacle" >&2; exit 1; }
    pages=$(grep -o -E '(README|docs/[a-z-]+)\.md' help.txt | sort -u)
    [ "$(echo "$pages" | wc -l)" -ge 5 ] || { echo "--help names too few pages: $pages" >&2; exit 1; }
    for f in $pages; do
      [ -f "$p/share/doc/tentacle/$f" ] || { echo "--help names $f, not installed" >&2; exit 1; }
    done
    "$p/bin/tentacle" run aster n=200 sweeps=20 equilibrate=10 sample_every=10 quiet=1 out=run
    grep -q '"complete": true' run/summary.json || { echo "aster: not complete" >&2; exit 1; }
    "$p/bin/tentacle" plot run out=run/plot.svg >/dev/null 2>&1 ||
      { command -v gnuplot >/dev/null && { echo "plot failed" >&2; exit 1; }; }
    rows=$(($(wc -l < run/series.csv) - 1))
    [ "$rows" = 3 ] || { echo "aster: $rows rows in series.csv, expected 3" >&2; exit 1; }
    # require takes the search path only, not the script's directory
    mkdir -p sub
    echo 'return 1' > sub/sibling.lua
    echo 'require "sibling"' > sub/needs.lua
    if "$p/bin/tentacle" run sub/needs.lua > needs.log 2>&1 ||
       ! grep -q "module 'sibling' not found" needs.log; then
      echo "require found a module beside the script" >&2; exit 1
    fi
    # the prefix moved: the program still finds its modules and protocols
    mv "$p" moved
    moved/bin/tentacle run vesicle.lua nu=3 sweeps=10 sample_every=5 quiet=1 out=ves
    grep -q '"complete": true' ves/summary.json || { echo "vesicle: not complete" >&2; exit 1; }
    moved/bin/tentacle params aster > params.txt
    grep -q '^  c_perp ' params.txt || { echo "params aster: no c_perp" >&2; exit 1; }
    ;;
  lua)
    export LUA_PATH="$p/share/lua/5.4/?.lua;$p/share/lua/5.4/?/init.lua;;"
    export LUA_CPATH="$p/lib/lua/5.4/?.so;;"
    lua5.4 - <<'LUA'
local tentacle = require "tentacle"
local run = require "tentacle.run"
local hydra = require "tentacle.hydra"
assert(package.searchpath("tentacle", package.cpath):find("/lib/lua/5.4/tentacle.so", 1, true))
assert(package.searchpath("tentacle.run", package.path):find("/share/lua/5.4/tentacle/run.lua", 1, true))
assert(package.searchpath("tentacle.writers.frames", package.path):find(
  "/share/lua/5.4/tentacle/writers/frames.lua", 1, true))
local sim = tentacle.icosphere{nu = 4, seed = 2}
sim:run{sweeps = 5}
assert(sim:sweeps() == 5, "5 sweeps")
assert(type(run.run) == "function" and type(hydra.build) == "function")
print(string.format("stock lua5.4: %d sweeps, E = %.3f kT", sim:sweeps(), sim:energy().total))
LUA
    ;;
  pkgconfig)
    export PKG_CONFIG_PATH=$p/lib/pkgconfig
    # shellcheck disable=SC2046
    cc -std=c11 -Wall -Wextra -Werror -o example "$src/tests/install/example.c" \
       $(pkg-config --cflags --libs tentacle)
    ./example
    ;;
  *) echo "run.sh: unknown test '$what'" >&2; exit 2 ;;
esac
