#!/usr/bin/env bash
# Measures issue 25's "Reach" (docs/performance.md, "Issue 25"): durations:2
# and durations:3 on the default sweep (every rooted tree up to 8 edges, every
# rooted connected graph up to 5 vertices, k = 1..3, every claim), and Section
# V's linear bound from every tree up to 12 edges for k = 2..4. One Markdown
# table row per run: states, wall time, peak resident memory (GNU time), exit
# status. Not a test: the numbers depend on the machine and its load; run it on
# an otherwise idle build tree, one run at a time.
#
#   bench/durations_goals.sh [MRDFS] [--quick]
#
# MRDFS defaults to build/release/cli/mrdfs. The verify runs stop after LIMIT
# seconds (default 600, the issue's 10 minutes; exit 3 = incomplete). --quick
# leaves out the default sweeps and runs their pieces only.
set -euo pipefail
mrdfs=${1:-build/release/cli/mrdfs}
quick=false
[ "${2:-}" = "--quick" ] && quick=true
limit=${LIMIT:-600}
[ -x "$mrdfs" ] || { echo "durations_goals.sh: $mrdfs is not an executable (build the release preset first)" >&2; exit 2; }

verify() {  # label, then the arguments of mrdfs verify
  local label=$1; shift
  local out; out=$(mktemp)
  local rc=0
  /usr/bin/time -f '%e %M' -o "$out.time" "$mrdfs" verify "$@" --jobs 2 --time-limit "$limit" --json "$out.json" \
    >"$out" 2>&1 || rc=$?
  read -r seconds kb < <(tail -1 "$out.time")
  local states; states=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["states"])' "$out.json" \
    2>/dev/null || echo "?")
  printf '| `verify %s` | %s | %s s | %.2f GB | exit %s |\n' "$label" "$states" "$seconds" \
    "$(echo "$kb / 1048576" | bc -l)" "$rc"
  rm -f "$out" "$out.time" "$out.json"
}

prove() {  # label, then the arguments of mrdfs prove linear-bound
  local label=$1; shift
  local out; out=$(mktemp)
  local rc=0
  /usr/bin/time -f '%e %M' -o "$out.time" "$mrdfs" prove linear-bound "$@" --jobs 2 >"$out" 2>&1 || rc=$?
  read -r seconds kb < <(tail -1 "$out.time")
  printf '| `prove linear-bound %s` | %s trees | %s s | %.2f GB | exit %s |\n' "$label" \
    "$(grep -o '([0-9]* trees' "$out" | head -1 | tr -d '( trees')" "$seconds" "$(echo "$kb / 1048576" | bc -l)" "$rc"
  rm -f "$out" "$out.time"
}

echo '| run | states | time | peak memory | status |'
echo '|---|---|---|---|---|'
for d in 2 3; do
  for piece in "trees:e=1..8" "graphs:n=2..4" "graphs:n=5"; do
    verify "$piece --robots 1..3 --variant durations:$d" $piece --robots 1..3 --variant durations:$d
  done
  $quick || verify "trees:e=1..8 graphs:n=2..5 --robots 1..3 --variant durations:$d" trees:e=1..8 graphs:n=2..5 \
    --robots 1..3 --variant durations:$d
done
for k in 2 3 4; do
  prove "--robots $k --max-edges 12 --check-edges 12" --robots "$k" --max-edges 12 --check-edges 12
done
