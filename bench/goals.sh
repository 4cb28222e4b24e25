#!/usr/bin/env bash
# Measures issue 13's goals (docs/performance.md, "Issue 13: goals"): each run
# of mrdfs verify with its wall time and peak memory (GNU time's maximum
# resident set size), one Markdown table row per run. Not a test: the numbers
# depend on the machine and its load.
#
#   bench/goals.sh [MRDFS] [--quick]
#
# MRDFS defaults to build/release/cli/mrdfs. --quick leaves out the runs that
# take minutes (graphs:n=7 with k = 3, trees:e=14 with k = 4).
set -euo pipefail
mrdfs=${1:-build/release/cli/mrdfs}
quick=false
[ "${2:-}" = "--quick" ] && quick=true
[ -x "$mrdfs" ] || { echo "goals.sh: $mrdfs is not an executable (build the release preset first)" >&2; exit 2; }

run() {  # label, then the arguments of mrdfs verify
  local label=$1; shift
  local out; out=$(mktemp)
  local rc=0
  /usr/bin/time -f '%e %M' -o "$out.time" "$mrdfs" verify "$@" --json "$out.json" >"$out" 2>&1 || rc=$?
  read -r seconds kb < <(tail -1 "$out.time")  # GNU time prefixes a line on a non-zero exit
  local states; states=$(grep -oE '[0-9]+ states' "$out" | tail -1 | cut -d' ' -f1)
  printf '| `%s` | %s | %s s | %.2f GB | exit %s |\n' "$label" "${states:-?}" "$seconds" \
    "$(echo "$kb / 1048576" | bc -l)" "$rc"
  rm -f "$out" "$out.time" "$out.json"
}

echo '| run | states | time | peak memory | status |'
echo '|---|---|---|---|---|'
run "graphs:n=6 --robots 3" graphs:n=6 --robots 3
run "graphs:n=6 --robots 3 --claims none" graphs:n=6 --robots 3 --claims none
run "nary:N=5,r=2 --robots 4" nary:N=5,r=2 --robots 4
run "nary:N=5,r=2 --robots 4 --claims none" nary:N=5,r=2 --robots 4 --claims none
run "star:n=12 --robots 5" star:n=12 --robots 5
run "star:n=12 --robots 5 --claims none" star:n=12 --robots 5 --claims none
run "trees:e=12 --robots 4" trees:e=12 --robots 4
run "trees:e=12 --robots 4 --claims none" trees:e=12 --robots 4 --claims none
run "graphs:n=7 --robots 2" graphs:n=7 --robots 2
if ! $quick; then
  run "graphs:n=7 --robots 3" graphs:n=7 --robots 3
  run "trees:e=14 --robots 4" trees:e=14 --robots 4
fi
