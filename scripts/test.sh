#!/usr/bin/env bash
# Installs, builds and runs the whole test suite twice: Release, then Debug
# under AddressSanitizer + UBSan.
set -euo pipefail
cd "$(dirname "$0")/.."
# Each phase says when it starts (seconds since the script began).
phase() { echo "== $* (at ${SECONDS} s)" >&2; }
bash scripts/setup.sh
jobs=$(nproc 2>/dev/null || echo 2)
phase "Release tests"
ctest --test-dir build/release --output-on-failure -j "$jobs"
phase "Debug build under AddressSanitizer + UBSan"
# -O1 keeps the sanitizer run's Eigen code from crawling (asserts stay on).
# -g0: the sanitizers' stacks name functions, not lines (rebuild with -g1 to
# get lines); it compiles CGAL's translation units a quarter faster than -g1
# and links smaller objects (src/io/soup.cpp: 48 s against 62 s, 11 MB
# against 19 MB), which keeps the CI run near 30 minutes.
cmake -S . -B build/asan -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-g0 -O1" -DHVSA_SLOW_TESTS=OFF \
  -DCGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE -DHVSA_SANITIZE=ON >/dev/null
cmake --build build/asan -j "$jobs"
# The real-mesh hybrid runs (label "slow") take minutes under the sanitizers
# and reach no code the other tests do not; the Release run has them.
# OpenCASCADE's STEP translator (hvsa_step) keeps objects past exit: suppressed.
phase "Debug tests under AddressSanitizer + UBSan"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  LSAN_OPTIONS=suppressions="$PWD/scripts/lsan_occt.supp" \
  ctest --test-dir build/asan --output-on-failure -j "$jobs" -LE slow
# 12 s per harness keeps the CI run under 30 minutes; long runs: docs/fuzzing.md.
phase "Fuzz smoke run (libFuzzer, 12 s per harness; docs/fuzzing.md)"
bash scripts/fuzz.sh 12
phase "Done"
