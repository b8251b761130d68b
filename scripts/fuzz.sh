#!/usr/bin/env bash
# Builds the libFuzzer harnesses (build/fuzz, clang++-14) and runs each one for
# SECONDS (default 20) on a copy of its seed corpus, after replaying its
# regression inputs. Fails when a harness reports a crash, a sanitizer error,
# a timeout or an invariant violation (the input is then in
# build/fuzz/artifacts/<harness>/). See docs/fuzzing.md.
#
#   bash scripts/fuzz.sh [SECONDS [HARNESS...]]
#   HARNESS: approximate read_off read_obj read_ply_ascii read_ply_binary
#            read_stl_ascii read_stl_binary (default: all)
#   HVSA_FUZZ_JOBS: build jobs (default 2); HVSA_FUZZ_ARGS: more libFuzzer flags;
#   HVSA_FUZZ_PARALLEL: harnesses run at once (default: the number of cores).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
shift || true
harnesses=("$@")
if [ ${#harnesses[@]} -eq 0 ]; then
  harnesses=(approximate read_off read_obj read_ply_ascii read_ply_binary read_stl_ascii read_stl_binary)
fi
build=build/fuzz

cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=Release \
  -DHVSA_BUILD_FUZZ=ON -DHVSA_BUILD_CLI=OFF -DHVSA_BUILD_TESTS=OFF \
  -DCGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE >/dev/null
cmake --build "$build" -j "${HVSA_FUZZ_JOBS:-2}" --target fuzzers

# One harness: replay its regressions, then fuzz; returns non-zero on a finding.
run_harness() {
  local h=$1
  local exe="$build/fuzz/fuzz_$h"
  local corpus="$build/corpus/$h"
  local artifacts="$build/artifacts/$h"
  local log="$build/logs/$h.log"
  local timeout=5
  mkdir -p "$corpus" "$artifacts" "$build/logs"
  cp -n fuzz/corpus/"$h"/* "$corpus"/ 2>/dev/null || true
  [ "$h" = approximate ] && timeout=10
  # Every committed crash input must now pass.
  if [ -d "fuzz/regressions/$h" ] && [ -n "$(ls -A "fuzz/regressions/$h")" ]; then
    if ! "$exe" -timeout=$timeout fuzz/regressions/"$h"/* >"$log.regressions" 2>&1; then
      echo "fuzz: $h fails on a regression input (see $log.regressions)" >&2
      tail -n 30 "$log.regressions" >&2
      return 1
    fi
  fi
  echo "== fuzz $h for ${seconds}s" >&2
  # shellcheck disable=SC2086
  if nice -n 19 "$exe" -max_total_time="$seconds" -timeout=$timeout -max_len=4096 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$artifacts/" \
      ${HVSA_FUZZ_ARGS:-} "$corpus" >"$log" 2>&1; then
    echo "   $h: $(grep -E "^#[0-9]+.*(DONE|pulse|NEW)" "$log" | tail -n 1)" >&2
  else
    echo "fuzz: $h found a problem (log $log, input in $artifacts/):" >&2
    grep -v -E "^#[0-9]+" "$log" | tail -n 40 >&2
    return 1
  fi
}

# HVSA_FUZZ_PARALLEL harnesses at a time (default: one per core), each a
# single process, so the smoke run takes a fraction of the harnesses' sum.
parallel=${HVSA_FUZZ_PARALLEL:-$(nproc 2>/dev/null || echo 2)}
status=0
running=0
for h in "${harnesses[@]}"; do
  if [ $running -ge "$parallel" ]; then
    wait -n || status=1
    running=$((running - 1))
  fi
  run_harness "$h" &
  running=$((running + 1))
done
while [ $running -gt 0 ]; do
  wait -n || status=1
  running=$((running - 1))
done
exit $status
