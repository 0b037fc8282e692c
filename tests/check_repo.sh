#!/usr/bin/env bash
# Checks on the repository itself (ctest, label repo):
#   check_repo.sh SRC paths    no tracked text file names a path outside the
#                              repository: the sibling directory of sources
#                              the project was written from, a machine's
#                              home or work area (an absolute path under one
#                              of the directories listed in abs below, or a
#                              path from the user's home), or a relative path
#                              whose leading ../ components climb above the
#                              root from the file's own directory (also
#                              after $(dirname "$0")/, ${CMAKE_CURRENT_*_DIR}/
#                              and, from the root, ${PROJECT_SOURCE_DIR}/).
#                              System paths (/usr, /tmp, /dev, ...) are fine.
#   check_repo.sh SRC readme   README.md has at most 160 lines.
#   check_repo.sh SRC links    every relative link of a tracked Markdown file,
#                              [text](target) or ![alt](target), names a file
#                              or directory that exists (its #anchor aside).
#   check_repo.sh SRC includes the API boundary: outside kernel/ and tests/
#                              no file includes a private kernel header
#                              (only "tentacle/tentacle.h"), every quoted
#                              include under bindings/ names the public
#                              header or a bindings/ header, and the
#                              bindings' parts do not depend on each other
#                              in a cycle (part x is x.c with x.h; x
#                              depends on y when x.c or x.h includes y.h).
# Binary files (git's own test: a NUL byte) are the only ones skipped.
# Exit status 0: pass, 1: fail, 77: no git or not a git checkout (skipped).
set -euo pipefail
src=${1:?usage: check_repo.sh SRC paths|readme|links|includes}
what=${2:?usage: check_repo.sh SRC paths|readme|links|includes}
cd "$src"

if [[ $what == links ]]; then
  command -v git > /dev/null && git rev-parse --is-inside-work-tree > /dev/null 2>&1 || exit 77
  bad=0 n=0
  while IFS= read -r md; do
    dir=$(dirname "$md")
    while IFS= read -r target; do
      n=$((n + 1))
      path=${target%%#*}
      [[ -z $path ]] && continue
      if [[ ! -e $dir/$path ]]; then
        echo "$md: link to $target: no such file"
        bad=1
      fi
    done < <(grep -oE '\]\([^)[:space:]]+\)' "$md" | sed -E 's/^\]\(//; s/\)$//' |
             grep -vE '^(https?:|mailto:|#)' || true)
  done < <(git ls-files -- '*.md')
  ((bad == 0)) && echo "$n links, every relative one resolves"
  exit $bad
fi

if [[ $what == readme ]]; then
  max=160
  n=$(wc -l < README.md)
  if ((n > max)); then
    echo "README.md has $n lines, more than $max: move the detail into docs/"
    exit 1
  fi
  echo "README.md: $n lines (at most $max)"
  exit 0
fi
if [[ $what == includes ]]; then
  bad=0
  # quoted includes of every C file outside kernel/ and tests/, checked
  # against the private kernel headers (by name) and the bindings' own
  private=$(cd kernel && ls -- *.h | tr '\n' ' ')
  own=$(find bindings -name '*.h' -printf '%f ')
  while IFS= read -r msg; do
    echo "$msg"; bad=1
  done < <(find . -path ./kernel -prune -o -path ./tests -prune -o -path './build*' -prune \
                -o -path ./.git -prune -o -type f \( -name '*.c' -o -name '*.h' \) -print |
           sed 's|^\./||' | sort | xargs -r grep -HE '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' |
           awk -v private="$private" -v own="$own" '
             BEGIN { n = split(private, p, " "); for (i = 1; i <= n; i++) priv[p[i]] = 1
                     n = split(own, o, " "); for (i = 1; i <= n; i++) mine[o[i]] = 1 }
             { file = $0; sub(/:.*/, "", file); hit = substr($0, length(file) + 2)
               name = hit; sub(/^[^"]*"/, "", name); sub(/".*/, "", name)
               base = name; sub(/.*\//, "", base)
               if (name == "tentacle/tentacle.h") next
               if (base in priv) print "includes the private kernel header " base ": " file ": " hit
               else if (file ~ /^bindings\// && !(name in mine))
                 print "includes a header that is neither the public one nor a bindings/ one: " file ": " hit }')
  # the dependency graph of the bindings' parts, checked for a cycle by tsort
  edges=$(find bindings -name '*.[ch]' | sort | while read -r f; do
    part=$(basename "${f%.*}")
    grep -E '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "$f" |
      sed -E 's/.*"([^"]*)".*/\1/' | while read -r h; do
        [[ -n $(find bindings -name "$h") ]] && echo "$part ${h%.h}"
      done
  done)
  if ! out=$(printf '%s\n' "$edges" | tsort 2>&1 >/dev/null) || [[ -n $out ]]; then
    echo "the parts of bindings/ include each other in a cycle:"; echo "$out"; bad=1
  fi
  if ((bad)); then exit 1; fi
  echo "bindings/ includes only the public kernel header; no include cycle among its" \
       "$(find bindings -name '*.c' | wc -l) sources"
  exit 0
fi
[[ $what == paths ]] || { echo "check_repo.sh: unknown check '$what'" >&2; exit 2; }

if ! command -v git >/dev/null; then
  echo "git is not installed: cannot list the tracked files"
  exit 77
fi
if ! git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  echo "not a git checkout: nothing to check"
  exit 77
fi

# the patterns are spelt so that this file does not match them itself
up='\.\.'
sibling="$up/shared"
abs='(^|[^A-Za-z0-9_.~$}-])([/](work|home|root|Users|mnt|media|srv|scratch|nfs)(/|$|[^A-Za-z0-9_.-])|~[/])'
# leading ../ runs: at the start of a path token, or after the file's
# own directory spelt as a shell or cmake expression
lead='(^|[][ '$'\t''"'"'"'`(=:,<>{}|;])'
here='(\$\(dirname "?\$(0|\{BASH_SOURCE\[0\]\})"?\)|\$\{CMAKE_CURRENT_(SOURCE|LIST)_DIR\})'
root='\$\{(PROJECT|CMAKE)_SOURCE_DIR\}'

files() { git ls-files -z | xargs -0 -r sh -c 'for f; do [ -f "$f" ] && printf "%s\0" "$f"; done' sh; }
# grep -I skips binary files; -H names the file, -n the line
hits() { files | xargs -0 -r grep -IHn "$@" || true; }

bad=0
while IFS= read -r hit; do
  echo "names a sibling directory of the repository: $hit"; bad=1
done < <(hits -E "$sibling")
while IFS= read -r hit; do
  echo "names an absolute path outside the repository: $hit"; bad=1
done < <(hits -E "$abs")
while IFS= read -r hit; do
  echo "climbs above the root: $hit"; bad=1
done < <(hits -oE "$root/$up(/|$|[^.])")
# a leading run of ../ (or a run after the file's directory) may climb
# as many directories as the file lies below the root
while IFS= read -r hit; do
  echo "climbs above the root from its own directory: $hit"; bad=1
done < <({ hits -oE "$lead($up/)+"; hits -oE "$here(/$up)+"; } | awk -F: '{
    file = $1; depth = gsub("/", "", file)
    run = $0; sub("^[^:]*:[^:]*:", "", run)
    if (gsub("[.][.]", "", run) > depth) print
  }')

if ((bad)); then
  echo "tracked files refer to paths outside the repository (see above)"
  exit 1
fi
echo "no tracked file refers to a path outside the repository ($(git ls-files | wc -l) files)"
