#!/usr/bin/env bash
# Builds bench/autok_report (Release, BUILD_DIR or build/bench), runs it on
# the CAD parts at T = 0.005 and 0.01 (Hausdorff), hybrid and planar, and
# replaces the section between <!-- autok-begin --> and <!-- autok-end --> of
# bench/RESULTS.md. ROWS=mesh:T:types,... restricts the rows; REPEAT (3) the
# runs whose median is timed.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD_DIR:-build/bench}
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DHVSA_BUILD_BENCH=ON \
    -DHVSA_BUILD_TESTS=OFF >/dev/null
fi
cmake --build "$build" --target autok_report hvsa_cli -j "${JOBS:-1}"
repeat=${REPEAT:-3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$build/bench/autok_report" --repeat "$repeat" --cli "$build/hvsa" --out "$tmp/autok.md" ${ROWS:+--rows "$ROWS"} >/dev/null
{
  echo "Each row: \`approximate_to_tolerance\` (start k = components, default options and seed 0, tolerance"
  echo "measure Hausdorff, --max-proxies 500) against fixed-k \`approximate\` runs with the same options."
  echo "The sweep is coarse first: k = components, then every ceil((K - components) / 8) up to the pick K and K"
  echo "itself, then every k of the step below the first that meets T (a k between coarse points below an"
  echo "earlier hit is not tried; the error is not monotone in k; the sweep runs approximate() and measures"
  echo "the projection in full, as report.json does). Times: median of $repeat wall times of the command line,"
  echo "\`hvsa approximate MESH -k auto --tolerance T\` against \`hvsa approximate MESH -k K\` at the pick K (same"
  echo "options, -q, every output written). Goals: met T, k ratio <= 1.2, time ratio <= 3."
  echo
  cat "$tmp/autok.md"
} >"$tmp/section.md"
. bench/replace_section.sh
replace_section autok "$tmp/section.md" "Automatic k (-k auto --tolerance T)" "bash bench/run_autok.sh" \
  "median of $repeat run(s)"
echo "run_autok.sh: updated bench/RESULTS.md" >&2
