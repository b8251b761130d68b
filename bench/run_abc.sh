#!/usr/bin/env bash
# Builds bench/abc_report (Release, build/bench), runs it on the annotated ABC
# part in ../shared (every proxy type allowed) and replaces the section between
# <!-- abc-begin --> and <!-- abc-end --> of bench/RESULTS.md. Without the part
# it says so and leaves the section as it was.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build/bench -DCMAKE_BUILD_TYPE=Release -DHVSA_BUILD_BENCH=ON \
  -DHVSA_BUILD_TESTS=OFF -DHVSA_BUILD_CLI=OFF >/dev/null
cmake --build build/bench --target abc_report -j "${JOBS:-1}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if ! build/bench/bench/abc_report >"$tmp/abc.md"; then
  echo "run_abc.sh: abc_report failed or the ABC part is missing; section left as it was" >&2
  exit 1
fi
. bench/replace_section.sh
replace_section abc "$tmp/abc.md" "ABC part 00000006 (ground-truth primitives)" "bash bench/run_abc.sh"
echo "run_abc.sh: updated bench/RESULTS.md" >&2
