#!/usr/bin/env bash
# Measures issue 12's "Reach and speed" (docs/performance.md, "Issue 12"): each
# run of mrdfs verify with its states, wall time and peak memory (GNU time's
# maximum resident set size), one Markdown table row per run. Not a test: the
# numbers depend on the machine and its load. Run it on an otherwise idle
# build tree (never while compiling), one run at a time.
#
#   bench/async_goals.sh [MRDFS] [--quick]
#
# MRDFS defaults to build/release/cli/mrdfs. Every run stops after
# LIMIT seconds (default 600, the issue's 10 minutes; exit 3 = incomplete),
# the reduction runs after REDUCTION_LIMIT seconds (default 60).
# --quick leaves out the runs that take minutes (the whole default sweep under
# async and async+crash).
set -euo pipefail
mrdfs=${1:-build/release/cli/mrdfs}
quick=false
[ "${2:-}" = "--quick" ] && quick=true
limit=${LIMIT:-600}
reduction_limit=${REDUCTION_LIMIT:-60}
[ -x "$mrdfs" ] || { echo "async_goals.sh: $mrdfs is not an executable (build the release preset first)" >&2; exit 2; }

run() {  # label, then the arguments of mrdfs verify (the time limit: $run_limit, else $limit)
  local label=$1; shift
  local out; out=$(mktemp)
  local rc=0
  /usr/bin/time -f '%e %M' -o "$out.time" "$mrdfs" verify "$@" --jobs 2 --time-limit "${run_limit:-$limit}" --json "$out.json" \
    >"$out" 2>&1 || rc=$?
  read -r seconds kb < <(tail -1 "$out.time")  # GNU time prefixes a line on a non-zero exit
  local states; states=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["states"])' "$out.json" \
    2>/dev/null || echo "?")
  printf '| `%s` | %s | %s s | %.2f GB | exit %s |\n' "$label" "$states" "$seconds" \
    "$(echo "$kb / 1048576" | bc -l)" "$rc"
  rm -f "$out" "$out.time" "$out.json"
}

echo '| run | states | time | peak memory | status |'
echo '|---|---|---|---|---|'
# async on every rooted tree up to 8 edges and every rooted connected graph
# up to 5 vertices, k = 1..3 (the issue's goal: under 10 minutes), and the
# pieces of it, to find the largest async sweep that fits.
for piece in "trees:e=1..6" "trees:e=7" "trees:e=8" "graphs:n=2..4" "graphs:n=5"; do
  for k in 1 2 3; do
    run "$piece --robots $k --variant async" $piece --robots $k --variant async
  done
done
$quick || run "trees:e=1..8 graphs:n=2..5 --robots 1..3 --variant async" trees:e=1..8 graphs:n=2..5 --robots 1..3 \
  --variant async
# crash:f, f = 1..k-1, synchronous and asynchronous, on the default sweep.
run "trees:e=1..8 graphs:n=2..5 --robots 1..3 --variant crash:1,crash:2" trees:e=1..8 graphs:n=2..5 --robots 1..3 \
  --variant crash:1,crash:2
$quick || run "trees:e=1..8 graphs:n=2..5 --robots 1..3 --variant async+crash:1,async+crash:2" trees:e=1..8 \
  graphs:n=2..5 --robots 1..3 --variant async+crash:1,async+crash:2
run_limit=180 run "trees:e=1..5 graphs:n=2..4 --robots 1..3 --variant async+crash:1,async+crash:2" trees:e=1..5 \
  graphs:n=2..4 --robots 1..3 --variant async+crash:1,async+crash:2
# erase-finished:1 on trees up to 6 edges and graphs up to 4 vertices, k <= 2.
run "trees:e=1..6 graphs:n=2..4 --robots 1..2 --variant erase-finished:1" trees:e=1..6 graphs:n=2..4 --robots 1..2 \
  --variant erase-finished:1
run "trees:e=1..6 graphs:n=2..4 --robots 1..2 --variant async+erase-finished:1" trees:e=1..6 graphs:n=2..4 \
  --robots 1..2 --variant async+erase-finished:1
# States, time and memory with and without each reduction, on async
# instances: all three on (the default), each one off, none.
for instance in "star:n=6 --robots 3" "complete:n=4 --robots 3" "trees:e=1..4 graphs:n=2..4 --robots 1..3" \
    "nary:N=2,r=3 --robots 3"; do
  for reductions in robot-symmetry,automorphisms,partial-order automorphisms,partial-order \
      robot-symmetry,partial-order robot-symmetry,automorphisms none; do
    # shellcheck disable=SC2086
    run_limit=$reduction_limit run "$instance --variant async --reductions $reductions" $instance --variant async \
      --reductions "$reductions"
  done
done
