#!/usr/bin/env bash
# The sweep benchmark: 8 cases of the cab's reach zones (cab-reach on a coarse 4 x 4 x 4 grid of
# targets, one thread each) for 8 bodies, run alone one after another, by `dhsim sweep` with 1 and
# 2 workers, and by `mpirun -np 1` and `-np 2`. Prints the wall times, the speed-ups of 2 workers
# over 1 (goal >= 1.8 on 2 cores) and the sweep machinery's overhead per case against the cases
# run alone (goal < 5 %). Run it on an otherwise idle machine, after scripts/build.sh.
#   benchmarks/sweep_bench.sh [REPEATS]   (each configuration's best of REPEATS runs; default 1)
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=${1:-1}
dhsim=$PWD/build/bin/dhsim
work=$(mktemp -d /tmp/dhsim-sweep-bench.XXXXXX)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

sed -e 's/resolution: \[6, 7, 7\]/resolution: [4, 4, 4]/' -e 's/threads: 2/threads: 1/' \
  studies/scenarios/cab-reach.yaml > "$work/base.yaml"
grep -q 'resolution: \[4, 4, 4\]' "$work/base.yaml" && grep -q 'threads: 1' "$work/base.yaml"
cat > "$work/sweep.yaml" <<SWEEP
name: reach-bench
study: reach
scenario: $work/base.yaml
axes:
  - name: avatar
    avatars:
      - {sex: male, percentile: 5}
      - {sex: male, percentile: 50}
      - {sex: male, percentile: 95}
      - {sex: female, percentile: 5}
      - {sex: female, percentile: 50}
      - {sex: female, percentile: 95}
      - {sex: male, stature_m: 1.80, mass_kg: 97.2}
      - {sex: female, stature_m: 1.70, mass_kg: 52.0}
SWEEP

now() { date +%s.%N; }
# best_of NAME COMMAND...: the shortest wall time (s) of `repeats` runs of COMMAND.
best_of() {
  local name=$1 best="" t0 t
  shift
  for _ in $(seq "$repeats"); do
    t0=$(now)
    "$@" > "$work/$name.log" 2>&1 || { cat "$work/$name.log"; exit 1; }
    t=$(awk -v a="$t0" -v b="$(now)" 'BEGIN { printf "%.3f", b - a }')
    if [ -z "$best" ] || awk -v t="$t" -v b="$best" 'BEGIN { exit !(t < b) }'; then best=$t; fi
  done
  echo "$best"
}

run_alone() {
  for scenario in "$work"/jobs1/scenarios/*.yaml; do
    "$dhsim" reach --quiet --scenario "$scenario" --out "$work/alone/$(basename "$scenario" .yaml)"
  done
}

jobs1=$(best_of jobs1 "$dhsim" sweep --quiet --jobs 1 --scenario "$work/sweep.yaml" --out "$work/jobs1")
jobs2=$(best_of jobs2 "$dhsim" sweep --quiet --jobs 2 --scenario "$work/sweep.yaml" --out "$work/jobs2")
mpi1=$(best_of mpi1 mpirun -np 1 "$dhsim" sweep --quiet --scenario "$work/sweep.yaml" --out "$work/mpi1")
mpi2=$(best_of mpi2 mpirun --oversubscribe -np 2 "$dhsim" sweep --quiet --scenario "$work/sweep.yaml" --out "$work/mpi2")
alone=$(best_of alone run_alone)
for d in jobs2 mpi1 mpi2; do
  cmp -s "$work/jobs1/sweep.csv" "$work/$d/sweep.csv" || { echo "the $d table differs from the serial one"; exit 1; }
done

awk -v alone="$alone" -v j1="$jobs1" -v j2="$jobs2" -v m1="$mpi1" -v m2="$mpi2" 'BEGIN {
  printf "8 reach cases (4 x 4 x 4 targets, 1 thread each), best of '"$repeats"':\n"
  printf "  alone, one after another   %8.2f s\n", alone
  printf "  dhsim sweep --jobs 1       %8.2f s   overhead %+.1f %% per case (goal < 5 %%)\n", j1, 100 * (j1 / alone - 1)
  printf "  dhsim sweep --jobs 2       %8.2f s   speed-up %.2f (goal >= 1.8)\n", j2, j1 / j2
  printf "  mpirun -np 1 dhsim sweep   %8.2f s   overhead %+.1f %% per case (goal < 5 %%)\n", m1, 100 * (m1 / alone - 1)
  printf "  mpirun -np 2 dhsim sweep   %8.2f s   speed-up %.2f (goal >= 1.8)\n", m2, m1 / m2
}'
