#!/usr/bin/env bash
# Builds dhsim with clang, AddressSanitizer (and LeakSanitizer) and UndefinedBehaviorSanitizer,
# plus the libFuzzer targets, into ./build-sanitize, and runs the whole test suite there: any
# sanitizer report fails its test. Installs clang and its runtime (libclang-rt-14-dev) first.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-dependencies.sh --sanitizers
CXX=clang++-14 CC=clang-14 cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DDHSIM_FUZZ=ON -DDHSIM_BUILD_BENCHMARKS=OFF
cmake --build build-sanitize -j"$(nproc)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizer_suppressions/lsan.supp:print_suppressions=0"
ctest --test-dir build-sanitize --output-on-failure -j"$(nproc)" "$@"
