#!/usr/bin/env bash
# Scaling of a sweep over MPI ranks (docs/distributed.md, "What was measured
# here"): the same sweep as one process with 1 and 2 threads and under
# mpirun with 1, 2 and 3 ranks of one thread, REPEAT times, interleaved so
# that a change in the machine's load touches every configuration alike.
# Prints wall-clock and CPU seconds (of the process and the children it
# waited for, which for mpirun includes the ranks it starts), the sweep's own
# seconds, the load average at the start, and whether the report equals the
# single process's (seconds, jobs and ranks left out).
#
# With MODE=states, one large instance instead, its layers split between
# the ranks (--distribute states; docs/distributed.md, "One instance").
#
#   [MODE=states] bench/mpi_scaling.sh [MRDFS] [REPEAT]     (default build/release/cli/mrdfs, 2)
set -euo pipefail
mrdfs=${1:-build/release/cli/mrdfs}
repeat=${2:-2}
sweep=(verify trees:e=11 --robots 1..3)
distribute=()
if [ "${MODE:-instances}" = states ]; then
  sweep=(verify star:n=12 --robots 4 --reductions robot-symmetry --claims theorem1)
  distribute=(--distribute states)
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
strip() { grep -v -E '"(seconds|jobs|ranks)":' "$1"; }
printf '%-6s %-8s %-6s %8s %8s %8s %6s %9s %s\n' run config jobs wall cpu sweep load max-rss report
for rep in $(seq 1 "$repeat"); do
  for config in "single 1" "single 2" "mpi1 1" "mpi2 1" "mpi3 1"; do
    set -- $config
    json=$out/$1-$2-$rep.json
    load=$(cut -d' ' -f1 /proc/loadavg)
    case $1 in
      single) command=("$mrdfs" "${sweep[@]}" --jobs "$2" --json "$json") ;;
      mpi*) command=(mpirun --oversubscribe --bind-to none -np "${1#mpi}" "$mrdfs" "${sweep[@]}" "${distribute[@]}" --jobs "$2" --json "$json") ;;
    esac
    /usr/bin/time -f "%e %U %S %M" -o "$out/time" "${command[@]}" > /dev/null 2>&1 || true
    read -r wall user system rss < <(tail -1 "$out/time")
    seconds=$(python3 -c "import json, sys; print(round(json.load(open(sys.argv[1]))['seconds'], 1))" "$json")
    [ -f "$out/reference.json" ] || cp "$json" "$out/reference.json"
    same=$(cmp -s <(strip "$json") <(strip "$out/reference.json") && echo same || echo DIFFERENT)
    printf '%-6s %-8s %-6s %8s %8.1f %8s %6s %8sM %s\n' "$rep" "$1" "$2" "$wall" "$(python3 -c "print($user + $system)")" \
      "$seconds" "$load" "$((rss / 1024))" "$same"
  done
done
