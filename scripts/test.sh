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
phase "Debug build under AddressSanitizer + UBSan (clang 14)"
# clang-14 (the fuzzers' compiler, so both compilers build hvsa): under the
# sanitizers it compiles hvsa in about 35 % less CPU time than gcc 12 (the
# whole build 13.9 against 21.2 CPU minutes; src/io/soup.cpp 29 s against
# 47 s) and runs the tests faster.
# -O1 keeps the sanitizer run's Eigen code from crawling (asserts stay on).
# -g0: the sanitizers' stacks name functions, not lines (rebuild with -g1 to
# get lines); it compiles CGAL's translation units faster and links smaller
# objects, which keeps the CI run under 30 minutes.
if [ -f build/asan/CMakeCache.txt ] && ! grep -q "^CMAKE_CXX_COMPILER:.*clang++-14" build/asan/CMakeCache.txt; then
  rm -rf build/asan  # configured with another compiler
fi
cmake -S . -B build/asan -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_FLAGS_DEBUG="-g0 -O1" -DHVSA_SLOW_TESTS=OFF \
  -DCGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE -DHVSA_SANITIZE=ON >/dev/null
cmake --build build/asan -j "$jobs"
# The real-mesh hybrid runs (label "slow") take minutes under the sanitizers
# and reach no code the other tests do not; the Release run has them.
# OpenCASCADE's STEP translator (hvsa_step) and Mesa's off-screen renderer
# keep objects past exit: suppressed, without the list of what was (the CLI
# tests read stderr).
phase "Debug tests under AddressSanitizer + UBSan"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  LSAN_OPTIONS=suppressions="$PWD/scripts/lsan_occt.supp":print_suppressions=0 \
  ctest --test-dir build/asan --output-on-failure -j "$jobs" -LE slow
# 12 s per harness keeps the CI run under 30 minutes; long runs: docs/fuzzing.md.
phase "Fuzz smoke run (libFuzzer, 12 s per harness, one per core at a time; docs/fuzzing.md)"
bash scripts/fuzz.sh 12
phase "Done"
