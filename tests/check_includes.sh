#!/usr/bin/env bash
# No include cycles among the kernel's and the bindings' files, and no
# two compiled files that call each other (ctest include_cycles, label
# repo):
#   check_includes.sh SRC [OBJECT...]
# A module is a file name without its extension in its directory
# (kernel/sim.c and kernel/sim.h are module kernel/sim). Module A depends
# on module B when a file of A includes B's header by a quoted #include
# (found next to the including file, else anywhere under kernel/ or
# bindings/ by the same trailing path; system and generated headers are
# not modules). The check fails when these dependencies have a cycle:
# sim.c including moves.h while moves.h includes sim.h is one, and so is
# any longer loop. tsort names the modules of each loop it finds.
# With OBJECT files (the kernel's, the module's and the host's, as the
# build made them) the same is checked of calls: object A depends on
# object B when A uses a global symbol (a function or a variable) that B
# defines (nm), and these dependencies must have no cycle either, so two
# files that call each other's functions, which share no header loop,
# fail too. An object is named by its target and file (tt_kernel/sim.c).
# Exit status 0: no cycle, 1: a cycle (listed), 2: usage.
set -euo pipefail
src=${1:?usage: check_includes.sh SRC [OBJECT...]}
shift
objects=("$@")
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
((${#objects[@]})) || exit 0

# the call graph: for each object, the global symbols it defines and the
# ones it needs; an edge from the user of a symbol to its definer
name_of() {  # .../<target>.dir/<file>.o -> <target>/<file>
  local o=$1 t=${1%/*}
  t=${t##*/}
  echo "${t%.dir}/${o##*/}" | sed 's/\.o$//'
}
calls=$(
  for o in "${objects[@]}"; do
    [[ -f $o ]] || { echo "check_includes.sh: no object file $o" >&2; exit 2; }
    n=$(name_of "$o")
    echo "$n $n"
    nm --defined-only -g "$o" | awk -v n="$n" 'NF == 3 { print "D", $3, n }'
    nm -u "$o" | awk -v n="$n" '{ print "U", $NF, n }'
  done | awk '$1 == "D" { def[$2] = $3; next }
              $1 == "U" { use[NR] = $3 " " $2; next }
              { print }
              END { for (k in use) { split(use[k], a, " ")
                      if ((a[2] in def) && def[a[2]] != a[1]) print a[1], def[a[2]] } }'
)
nodes=$(awk '{print $1}' <<<"$calls" | sort -u | wc -l)
links=$(awk '$1 != $2' <<<"$calls" | sort -u | wc -l)
if ! out=$(tsort <<<"$calls" 2>&1 >/dev/null); then
  echo "call cycle among the compiled files (each uses a function or variable"
  echo "that another defines, and back, directly or through others):"
  echo "$out"
  exit 1
fi
echo "no call cycle: $nodes objects, $links dependencies"
