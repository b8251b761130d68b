#!/usr/bin/env bash
# The paper's remeshing comparisons (§4, Fig. 2, 3, 9): builds
# bench/remesh_compare (Release, build/bench), runs it and replaces the
# section between <!-- remesh-begin --> and <!-- remesh-end --> of
# bench/RESULTS.md. VARIANTS=1 adds the table of remesher variants.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build/bench -DCMAKE_BUILD_TYPE=Release -DHVSA_BUILD_BENCH=ON \
  -DHVSA_BUILD_TESTS=OFF -DHVSA_BUILD_CLI=OFF >/dev/null
cmake --build build/bench --target remesh_compare -j "${JOBS:-2}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
args=()
[ "${VARIANTS:-0}" = 1 ] && args+=(--variants)
build/bench/bench/remesh_compare "${args[@]}" --output "$tmp/remesh.md"
. bench/replace_section.sh
replace_section remesh "$tmp/remesh.md" "Remeshing and vertex projection against plain QEM (paper §4)" \
  "bash bench/run_remesh.sh"
echo "run_remesh.sh: updated bench/RESULTS.md" >&2
