#!/usr/bin/env bash
# The paper's remeshing comparisons (§4, Fig. 2, 3, 9) against the best plain
# QEM: builds bench/remesh_compare (Release, build/bench), runs it and replaces
# sections of bench/RESULTS.md:
#   (default)   the main table, between <!-- remesh-begin --> and <!-- remesh-end -->
#   VARIANTS=1  the main table with the remesher variants added
#   HELDOUT=1   the held-out meshes, <!-- remesh-heldout-begin/end -->
#   SCALE=1     the scale ladder, <!-- remesh-scale-begin/end --> (long: up to 1.3M triangles)
# HELDOUT=1 and SCALE=1 run only their tables (together: both), unless
# MAIN=1 or VARIANTS=1 asks for the main table as well.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build/bench -DCMAKE_BUILD_TYPE=Release -DHVSA_BUILD_BENCH=ON \
  -DHVSA_BUILD_TESTS=OFF -DHVSA_BUILD_CLI=OFF >/dev/null
cmake --build build/bench --target remesh_compare -j "${JOBS:-2}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. bench/replace_section.sh

main=1
if [ "${HELDOUT:-0}" = 1 ] || [ "${SCALE:-0}" = 1 ]; then main=0; fi
if [ "${MAIN:-0}" = 1 ] || [ "${VARIANTS:-0}" = 1 ]; then main=1; fi

if [ "$main" = 1 ]; then
  args=()
  [ "${VARIANTS:-0}" = 1 ] && args+=(--variants)
  build/bench/bench/remesh_compare "${args[@]}" --output "$tmp/remesh.md"
  replace_section remesh "$tmp/remesh.md" \
    "Remeshing and vertex projection against the best plain QEM (paper §4)" "bash bench/run_remesh.sh"
fi
if [ "${HELDOUT:-0}" = 1 ]; then
  # Sampled Hausdorff only: CGAL's bounded-error distance did not finish in
  # 10 minutes (5 GB) on blade, whose QEM is exact (0 error).
  build/bench/bench/remesh_compare --heldout --no-crosscheck --output "$tmp/heldout.md"
  replace_section remesh-heldout "$tmp/heldout.md" \
    "Remeshing against the best plain QEM: held-out meshes" "HELDOUT=1 bash bench/run_remesh.sh"
fi
if [ "${SCALE:-0}" = 1 ]; then
  build/bench/bench/remesh_compare --scale --output "$tmp/scale.md"
  replace_section remesh-scale "$tmp/scale.md" \
    "Remeshing time on the scale ladder" "SCALE=1 bash bench/run_remesh.sh"
fi
echo "run_remesh.sh: updated bench/RESULTS.md" >&2
