#!/usr/bin/env bash
# Runs each libFuzzer target of ./build-sanitize (built by scripts/test-sanitized.sh) from its seed
# corpus for RUNS executions (default 1000000; CI runs fewer), each input under AddressSanitizer
# and UndefinedBehaviorSanitizer. A crash, hang (-timeout), leak or report stops with the input
# saved in build-sanitize/fuzz-findings/<target>/; copy it into tests/fuzz/regressions/<target>/
# once fixed. Prints the executions of each target.
#   scripts/fuzz.sh [RUNS] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-1000000}"
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(avatar_file simulation_scenario lever_scenario gait_scenario march_scenario
           fitness_test_scenario ergonomics_scenario physiology_scenario sto_file sweep_file
           command_line)
fi
export ASAN_OPTIONS="detect_leaks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizer_suppressions/lsan.supp:print_suppressions=0"
for target in "${targets[@]}"; do
  exe="build-sanitize/bin/fuzz_${target}"
  corpus="build-sanitize/fuzz-corpus/${target}"
  findings="build-sanitize/fuzz-findings/${target}"
  mkdir -p "$corpus" "$findings"
  log="build-sanitize/fuzz-${target}.log"
  # New inputs go to the scratch corpus; the seeds in the repository are read only.
  if ! "$exe" -runs="$runs" -timeout=10 -rss_limit_mb=4096 -max_len=65536 \
      -artifact_prefix="$findings/" -print_final_stats=1 \
      "$corpus" "tests/fuzz/corpus/${target}" > "$log" 2>&1; then
    tail -n 60 "$log"
    echo "fuzz ${target}: FAILED (input in ${findings}/)"
    exit 1
  fi
  executed=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)
  echo "fuzz ${target}: ${executed:-?} executions, no finding"
done
