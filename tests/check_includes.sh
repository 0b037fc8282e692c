#!/usr/bin/env bash
# No include cycles among the kernel's and the bindings' files (ctest
# include_cycles, label repo):
#   check_includes.sh SRC
# A module is a file name without its extension in its directory
# (kernel/sim.c and kernel/sim.h are module kernel/sim). Module A depends
# on module B when a file of A includes B's header by a quoted #include
# (found next to the including file, else anywhere under kernel/ or
# bindings/ by the same trailing path; system and generated headers are
# not modules). The check fails when these dependencies have a cycle:
# sim.c including moves.h while moves.h includes sim.h is one, and so is
# any longer loop. tsort names the modules of each loop it finds.
# Exit status 0: no cycle, 1: a cycle (listed), 2: usage.
set -euo pipefail
src=${1:?usage: check_includes.sh SRC}
cd "$src"

mapfile -t files < <(find kernel bindings -type f \( -name '*.c' -o -name '*.h' \) | LC_ALL=C sort)
((${#files[@]})) || { echo "check_includes.sh: no sources under $src/kernel or $src/bindings" >&2; exit 2; }

# the file an include names, or nothing: next to the includer first, then
# any file under kernel/ or bindings/ whose path ends in /NAME
resolve() {  # DIR NAME
  local dir=$1 name=$2 f
  if [[ -f $dir/$name ]]; then
    realpath --relative-to=. "$dir/$name"
    return
  fi
  for f in "${files[@]}"; do
    if [[ $f == */"$name" ]]; then echo "$f"; return; fi
  done
}

edges=0
graph=$(
  for f in "${files[@]}"; do
    from=${f%.*}
    echo "$from $from"  # every module is a node, also without edges
    while IFS= read -r name; do
      to=$(resolve "$(dirname "$f")" "$name")
      [[ -n $to ]] || continue
      to=${to%.*}
      [[ $to == "$from" ]] || echo "$from $to"
    done < <(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$f")
  done
)
edges=$(awk '$1 != $2' <<<"$graph" | sort -u | wc -l)
modules=$(awk '{print $1}' <<<"$graph" | sort -u | wc -l)
if ! out=$(tsort <<<"$graph" 2>&1 >/dev/null); then
  echo "include cycle among the modules of kernel/ and bindings/:"
  echo "$out"
  echo "(a module's files include a header of a module that, directly or"
  echo "through others, includes the first one's header)"
  exit 1
fi
echo "no include cycle: $modules modules, $edges dependencies"
