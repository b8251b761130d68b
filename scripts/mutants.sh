#!/usr/bin/env bash
# Mutation check of the tests that must be able to fail: each mutant is one
# small change of the library that one named test must catch.
#
#   bash scripts/mutants.sh [BUILD_DIR]     (default build/release)
#   JOBS=2 ONLY="3 5" bash scripts/mutants.sh build/release
#
# A mutant is (test binary, gtest filter, a snippet that occurs exactly once in
# all of src/, its replacement): no line numbers, so it survives files moving
# within src/. For each: the file under src/ holding the snippet is found (an
# error when the snippet occurs 0 or more than 1 times), the replacement is
# applied, the test target rebuilt and the test run; it must FAIL. The file is
# always put back (trap), also on Ctrl-C or a failed build.
#
# First every named test is built and run unmutated: it must pass.
# Prints "mutant N (test): killed|SURVIVED" per mutant; exits non-zero when a
# mutant survived, could not be applied, did not build, or a test fails
# unmutated.
set -uo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build/release}
JOBS=${JOBS:-1}
ONLY=${ONLY:-}
[ -f "$BUILD/CMakeCache.txt" ] || { echo "mutants: no configured build in $BUILD" >&2; exit 2; }

TESTS=() FILTERS=() SNIPPETS=() REPLACEMENTS=() WHY=()
mutant() { TESTS+=("$1"); FILTERS+=("$2"); SNIPPETS+=("$3"); REPLACEMENTS+=("$4"); WHY+=("$5"); }

# 1. Lloyd convergence no longer undoes the steps after the lowest energy.
mutant partition_test 'Partition.StepEnergyMatchesItsPartitionAndConvergenceKeepsTheLowest' \
$'    } else if (++misses > convergence().patience) {\n      restore(std::move(best));' \
$'    } else if (++misses > convergence().patience) {' \
  'converge() stops on patience without restoring the best partition'

# 2. Lloyd steps never count as an improvement (only the seeding and the
#    teleports' first floods improve).
mutant partition_test 'Meshes/RealMeshPartition.InvariantsAndImprovementOverSeeding/*' \
  '    if (s.energy < best.energy) {' \
  '    if (false) {' \
  'converge() takes no Lloyd step as a new best'

# 3. Per-region energies: each face's error counted in the next region.
mutant partition_test 'Partition.StepEnergyMatchesItsPartitionAndConvergenceKeepsTheLowest' \
  '    s.region_energy[s.label[f]] += e;' \
  '    s.region_energy[(s.label[f] + 1) % s.num_proxies()] += e;' \
  'evaluate_energy() books face errors to the wrong region'

# 4. Progressive partitioning skipped: spheres allowed from the first phase
#    when the options allow them.
mutant hybrid_test 'Meshes/RealMeshHybrid.L2EnergyBelowPlanarAtSameK/fandisk_off_k24' \
  '  s.options = options;' \
  '  s.options = options; s.allowed.type[1] = options.primitives.allows(ProxyType::Sphere); s.allowed.type[2] = options.primitives.allows(ProxyType::Cylinder);' \
  'the hybrid run allows spheres and cylinders before the planar phase is stable'

# 5. The teleport re-seeds the freed proxy at the best face of the worst
#    region instead of its worst face.
mutant partition_test 'Partition.TeleportReseedsAtTheWorstFace' \
  '  for (std::size_t m = 0; m < moves.size(); ++m) moves[m].worst_face = worst_face(s, worst[m]);' \
  '  for (std::size_t m = 0; m < moves.size(); ++m) { int b = -1; for (int f = 0; f < s.num_faces(); ++f) if (s.label[f] == worst[m] && s.faces.area[f] > 0 && (b < 0 || s.face_error[f] / s.faces.area[f] < s.face_error[b] / s.faces.area[b])) b = f; moves[m].worst_face = b; }' \
  'teleport re-seeds at the best face of the worst region'

# 6. The face quadrics lose their weight: every collapse inside a region
#    costs nothing, so the decimator cuts across fillets (a chamfer) as
#    readily as along them.
mutant remesh_test 'Remesh.RoundedBoxMeetsTargetAndStaysClosedWithEveryAnchor' \
  'const Quadric q = Quadric::plane(u, -u.dot(p0), options_.area_weights ? 0.5 * twice_area : 1.0);' \
  'const Quadric q = Quadric::plane(u, -u.dot(p0), 0.0);' \
  'face quadrics of weight 0'

# 7. The border planes of a zero-area triangle get a 0/0 normal (NaN
#    quadrics at its corners): the attached zero-area triangle then survives
#    the decimation. Before the fix of the test its zero-area triangle was
#    overwritten, and the repeated-vertex one is dropped before the
#    decimation, so no zero-area triangle reached the decimator. (Removing
#    the skip of zero-area face quadrics, or the refusal of collapses to
#    zero area, is not caught by this test: measured, both survive.)
mutant remesh_test 'Remesh.NonManifoldAndDegenerateInputIsHandled' \
  '        if (!(norm > 0)) continue;' \
  '' \
  'border planes of zero-area triangles (0/0 normals) added'

# 8. Plain QEM decimates to half its target: the old upper bound alone let
#    any result at or below the target pass.
mutant remesh_test 'Remesh.NonManifoldAndDegenerateInputIsHandled' \
  '  co.target_faces = target_faces;' \
  '  co.target_faces = target_faces / 2;' \
  'simplify_qem overshoots its target'

# 9. A Lloyd step floods but does not refit: its energy is still that of its
#    labels and proxies (I5), but the planes are not fitted to the labels (I6).
mutant partition_test 'Partition.StepEnergyMatchesItsPartitionAndConvergenceKeepsTheLowest' \
$'  choose_seeds(s, {});\n  flood(s);\n  fit_proxies(s);\n  evaluate_energy(s);' \
$'  choose_seeds(s, {});\n  flood(s);\n  evaluate_energy(s);' \
  'step() does not refit the proxies'

# ---------------------------------------------------------------------------
ORIG_FILE="" ORIG_COPY=""
restore() {
  if [ -n "$ORIG_FILE" ] && [ -n "$ORIG_COPY" ] && [ -f "$ORIG_COPY" ]; then
    cp -p "$ORIG_COPY" "$ORIG_FILE" && touch "$ORIG_FILE"
    rm -f "$ORIG_COPY"
  fi
  ORIG_FILE="" ORIG_COPY=""
}
trap restore EXIT
trap 'restore; exit 130' INT TERM

selected() { [ -z "$ONLY" ] || [[ " $ONLY " == *" $1 "* ]]; }

# Finds the one file under src/ holding $1; prints it, or an error and fails.
find_snippet() {
  SNIPPET="$1" python3 - <<'EOF'
import os, sys
snippet = os.environ["SNIPPET"]
hits = []
for root, _, files in os.walk("src"):
    for name in sorted(files):
        path = os.path.join(root, name)
        try:
            text = open(path, encoding="utf-8").read()
        except (UnicodeDecodeError, OSError):
            continue
        n = text.count(snippet)
        hits += [path] * n
if len(hits) != 1:
    print(f"snippet occurs {len(hits)} times in src/" + (": " + ", ".join(sorted(set(hits))) if hits else ""),
          file=sys.stderr)
    sys.exit(1)
print(hits[0])
EOF
}

apply_replacement() {
  SNIPPET="$2" REPLACEMENT="$3" python3 - "$1" <<'EOF'
import os, sys
path = sys.argv[1]
text = open(path, encoding="utf-8").read()
new = text.replace(os.environ["SNIPPET"], os.environ["REPLACEMENT"], 1)
assert new != text
open(path, "w", encoding="utf-8").write(new)
EOF
}

build() { cmake --build "$BUILD" --target "$1" -j "$JOBS" >"$LOG" 2>&1; }
run() { timeout 900 "$BUILD/tests/$1" --gtest_filter="$2" >"$LOG" 2>&1; }

LOG=$(mktemp)
status=0
n=${#TESTS[@]}

echo "mutants: unmutated tests must pass" >&2
declare -A built=()
for ((i = 0; i < n; ++i)); do
  selected $((i + 1)) || continue
  t=${TESTS[$i]}
  if [ -z "${built[$t]:-}" ]; then
    build "$t" || { echo "unmutated $t: BUILD FAILED"; tail -20 "$LOG"; exit 1; }
    built[$t]=1
  fi
  if ! run "$t" "${FILTERS[$i]}"; then
    echo "unmutated $t --gtest_filter=${FILTERS[$i]}: FAILS"; tail -30 "$LOG"; status=1
  elif grep -q "0 tests, listed below\|Running 0 tests" "$LOG"; then
    echo "unmutated $t --gtest_filter=${FILTERS[$i]}: matches no test"; status=1
  fi
done
[ $status -eq 0 ] || { echo "mutants: fix the unmutated failures first"; exit 1; }

for ((i = 0; i < n; ++i)); do
  id=$((i + 1))
  selected $id || continue
  t=${TESTS[$i]} f=${FILTERS[$i]}
  label="mutant $id ($t --gtest_filter=$f)"
  if ! file=$(find_snippet "${SNIPPETS[$i]}" 2>"$LOG"); then
    echo "$label: NOT APPLIED ($(cat "$LOG"))"; status=1; continue
  fi
  ORIG_FILE=$file ORIG_COPY=$(mktemp)
  cp -p "$file" "$ORIG_COPY"
  apply_replacement "$file" "${SNIPPETS[$i]}" "${REPLACEMENTS[$i]}"
  echo "mutants: $id in $file: ${WHY[$i]}" >&2
  if ! build "$t"; then
    echo "$label: NOT APPLIED (does not build)"; tail -20 "$LOG" >&2; status=1
  elif run "$t" "$f"; then
    echo "$label: SURVIVED"; status=1
  else
    echo "$label: killed"
    # Why: the first failed check (or the crash) of the run.
    why=$(grep -m1 -A1 -E "Failure$|Segmentation|Aborted|terminate called|timeout" "$LOG" | tr '\n' ' ' | cut -c1-220)
    echo "    ${why:-exit status non-zero}"
  fi
  restore
done
rm -f "$LOG"
# The build tree holds the last mutant's objects until the next build; the
# restored sources are newer, so that build recompiles them.
exit $status
