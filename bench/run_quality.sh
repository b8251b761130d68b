#!/usr/bin/env bash
# Quality per proxy (paper: hybrid k proxies approximate as well as 5k
# planes): the vertex-projection RMS and Hausdorff errors, in % of the
# bounding-box diagonal, of hybrid k (the default types, and every type
# with cones and tori) against planar 5k, from `hvsa approximate` at
# defaults otherwise, at metric L2,1 and at L2 (both for hybrid and planar). Replaces the section between <!-- quality-begin --> and
# <!-- quality-end --> of bench/RESULTS.md. Meshes from data/cgal and
# ../shared; a mesh that is not there is said to be missing.
set -euo pipefail
cd "$(dirname "$0")/.."
hvsa=${HVSA:-build/release/hvsa}  # HVSA=PATH: another binary (a frozen copy while the tree rebuilds)
[ -x "$hvsa" ] || { echo "run_quality.sh: build first (bash scripts/setup.sh)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# shellcheck source=bench/find_mesh.sh
. bench/find_mesh.sh
# "RMS / Hausdorff (types)" of one run, in % of the diagonal.
run() {
  local mesh=$1 k=$2 prims=$3 out=$tmp/out
  rm -rf "$out"
  "$hvsa" approximate "$mesh" -k "$k" --primitives "$prims" --faces 100 -q -o "$out" "${@:4}"
  /usr/bin/python3 - "$out/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
e = r["projected"]["error"]
types = ", ".join(f"{n} {t}" for t, n in sorted(r["regions_by_type"].items()))
print(f"{100 * e['rms_relative']:.3g} / {100 * e['hausdorff_relative']:.3g} ({types})")
PY
}
body=$tmp/body.md
{
  echo "Vertex-projection error against the input (RMS / Hausdorff, % of the diagonal; \`report.json\` projected.error)."
  echo "Default types: plane, sphere, cylinder, blend; every type: with cone and torus."
  for metric in l21 l2; do
    echo
    if [ "$metric" = l21 ]; then
      echo "Metric L2,1 (the default, the paper's) for all three:"
    else
      echo "Metric L2 (\`--metric l2\`) for all three: the partition then minimises the distance that RMS measures, planar 5k's too."
    fi
    echo
    echo "| mesh | k | hybrid k, default types | hybrid k, every type | planar 5k | hybrid RMS / planar 5k RMS (default; every) |"
    echo "|---|---:|---|---|---|---|"
    for spec in "fandisk.off 24" "rocker-arm.off 30" "mech-holes-shark.off 30" "anchor_dense.off 30" "blade.off 30"; do
      set -- $spec
      mesh=$(find_mesh "$1")
      if [ -z "$mesh" ]; then echo "| $1 | $2 | missing | | | |"; continue; fi
      echo "run_quality.sh: $1, metric $metric" >&2
      d=$(run "$mesh" "$2" plane,sphere,cylinder,blend --metric "$metric")
      a=$(run "$mesh" "$2" plane,sphere,cylinder,cone,torus,blend --metric "$metric")
      p=$(run "$mesh" $((5 * $2)) plane --metric "$metric")
      ratio=$(/usr/bin/python3 -c "import sys; d, a, p = (float(x.split('/')[0]) for x in sys.argv[1:]); print(f'{d / p:.2f}; {a / p:.2f}' if p > 1e-5 else 'planar 5k is exact (below 1e-5 %)')" "$d" "$a" "$p")
      echo "| $1 | $2 | $d | $a | $p | $ratio |"
    done
  done
  echo
  echo 'One partition is one sample of a local search: below, metric L2,1, the same with `--seeding random --seed S` for S = 0 to 4, geometric mean of the RMS (and its range), against planar 5k at the default seeding.'
  echo
  echo "| mesh | k | hybrid k, default types | hybrid k, every type | planar 5k RMS | hybrid RMS / planar 5k RMS (default; every) |"
  echo "|---|---:|---|---|---:|---|"
  for spec in "fandisk.off 24" "rocker-arm.off 30" "mech-holes-shark.off 30"; do
    set -- $spec
    mesh=$(find_mesh "$1")
    if [ -z "$mesh" ]; then echo "| $1 | $2 | missing | | | |"; continue; fi
    echo "run_quality.sh: $1, 5 random seedings" >&2
    d=""; a=""
    for seed in 0 1 2 3 4; do
      d="$d $(run "$mesh" "$2" plane,sphere,cylinder,blend --seeding random --seed $seed | cut -d/ -f1)"
      a="$a $(run "$mesh" "$2" plane,sphere,cylinder,cone,torus,blend --seeding random --seed $seed | cut -d/ -f1)"
    done
    p=$(run "$mesh" $((5 * $2)) plane | cut -d/ -f1)
    /usr/bin/python3 - "$1" "$2" "$p" "$d" "$a" <<'PY'
import math, sys
name, k, p = sys.argv[1], sys.argv[2], float(sys.argv[3])
cols = []
for xs in (sys.argv[4], sys.argv[5]):
    v = [float(x) for x in xs.split()]
    g = math.exp(sum(map(math.log, v)) / len(v))
    cols.append((g, min(v), max(v)))
cell = lambda c: f"{c[0]:.3g} ({c[1]:.3g}-{c[2]:.3g})"
print(f"| {name} | {k} | {cell(cols[0])} | {cell(cols[1])} | {p:.3g} | {cols[0][0] / p:.2f}; {cols[1][0] / p:.2f} |")
PY
  done
} >"$body"
. bench/replace_section.sh
replace_section quality "$body" "Quality per proxy: hybrid k against planar 5k" "bash bench/run_quality.sh"
echo "run_quality.sh: updated bench/RESULTS.md" >&2
