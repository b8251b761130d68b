#!/usr/bin/env bash
# Builds bench/hybrid_compare, bench/abc_report and bench/generated_parts
# (Release, build/bench), runs them and replaces the sections between
# <!-- hybrid-begin -->/<!-- hybrid-end -->, <!-- abc-begin -->/<!-- abc-end -->
# and <!-- generated-begin -->/<!-- generated-end --> of bench/RESULTS.md.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build/bench -DCMAKE_BUILD_TYPE=Release -DHVSA_BUILD_BENCH=ON \
  -DHVSA_BUILD_TESTS=OFF -DHVSA_BUILD_CLI=OFF >/dev/null
cmake --build build/bench --target hybrid_compare abc_report generated_parts ransac_report -j "${JOBS:-1}"
repeat=${REPEAT:-1}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
build/bench/bench/hybrid_compare --repeat "$repeat" --output "$tmp/hybrid.md"
build/bench/bench/generated_parts --output "$tmp/generated.md"
abc_status=0
build/bench/bench/abc_report >"$tmp/abc.md" || abc_status=$?
# The reference on the nut: CGAL's Efficient RANSAC at the best of its sweep.
nut=../shared/data/meshes/annotated/00000006_0
if [ "$abc_status" -eq 0 ] && [ -f "$nut.obj" ]; then
  { echo "### CGAL Efficient RANSAC on the same part (best of its sweep, bench/ransac_reference.h)"; echo
    build/bench/bench/ransac_report "$nut.obj" "$nut.facelabels.txt"; } >>"$tmp/abc.md" || abc_status=$?
fi

. bench/replace_section.sh
replace_section hybrid "$tmp/hybrid.md" "Hybrid vs planar at the same k" "bash bench/run_hybrid.sh" \
  "median of $repeat run(s)"
replace_section generated "$tmp/generated.md" "Generated CAD parts with all five types (ground truth)" \
  "bash bench/run_hybrid.sh"
if [ "$abc_status" -eq 0 ]; then
  replace_section abc "$tmp/abc.md" "ABC part 00000006 (ground-truth primitives)" \
    "bash bench/run_hybrid.sh"
else
  echo "run_hybrid.sh: abc_report failed or the ABC part is missing; section left as it was" >&2
fi
echo "run_hybrid.sh: updated bench/RESULTS.md" >&2
