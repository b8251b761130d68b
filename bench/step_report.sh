#!/usr/bin/env bash
# STEP export figures (bench/RESULTS.md, "STEP export"): runs `hvsa
# approximate` on the CAD meshes and prints, per mesh, the faces trimmed by
# their region's boundary, the relative area errors of the trimmed faces
# (B-rep face against region), the free edges after sewing and BRepCheck's
# verdict, from report.json's "step" section; and what OpenCASCADE's STEP
# reader gets back of the file (bench/step_readback: the faces whose area
# read back differs from the written one by more than 1e-5, relative).
# Usage: bench/step_report.sh [BUILD_DIR] [BENCH_BUILD_DIR]
#   (default build/release and build/bench, where step_readback is built:
#   cmake --build build/bench --target step_readback)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
readback=${2:-build/bench}/bench/step_readback
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() {  # name mesh k [options...]
  local name=$1 mesh=$2 k=$3
  shift 3
  if [ ! -f "$mesh" ]; then echo "| $name | (missing: $mesh) |"; return; fi
  "$build/hvsa" approximate "$mesh" -k "$k" -o "$out/$name" --error-samples 0 --quiet "$@"
  local back="(step_readback not built)"
  if [ -x "$readback" ]; then back=$("$readback" "$out/$name" | sed 's/.*more than 1e-5: \([0-9]*\), largest relative change \(.*\)/\1 (largest \2)/' || echo "read back failed"); fi
  python3 - "$out/$name/report.json" "$name" "$k" "$*" "$back" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))["step"]
faces = s["face_list"]
errs = sorted(abs(f["area"] - f["region_area"]) / f["region_area"] for f in faces if f["trimmed"] and f["region_area"] > 0)
within = sum(e <= 0.02 for e in errs)
# Against the region projected on its proxy: the trim alone, less the fit's gap.
perrs = sorted(abs(f["area"] - f["projected_area"]) / f["projected_area"] for f in faces if f["trimmed"] and f.get("projected_area", 0) > 0)
pwithin = sum(e <= 0.02 for e in perrs)
types = {}
for f in faces: types[f["type"]] = types.get(f["type"], 0) + 1
blend_err = max([f["approximation_error"] / s["diagonal"] for f in faces if f["type"] == "blend"] or [0])
print(f"| {sys.argv[2]} -k {sys.argv[3]} {sys.argv[4]} | {s['faces']} | {s['trimmed']} ({100*s['trimmed']/s['faces']:.0f} %) "
      f"| {s.get('outlined', 0)} | {s['faces'] - s['trimmed'] - s.get('outlined', 0)} "
      f"| {within}/{len(errs)} | {100*(errs[len(errs)//2] if errs else 0):.2f} % | {100*(errs[-1] if errs else 0):.2f} % "
      f"| {pwithin}/{len(perrs)} | {100*(perrs[-1] if perrs else 0):.2f} % "
      f"| {s['free_edges']} | {s['shells']} | {s['valid']} | {s['max_edge_tolerance']/s['diagonal']:.1e} | {blend_err:.1e} "
      f"| {', '.join(f'{v} {k}' for k, v in sorted(types.items()))} | {sys.argv[5]} |")
for f in s["untrimmed"]: print(f"|   untrimmed: region {f['region']} {f['type']} ({f.get('bounded_by', 'parameter box')}): {f['problem']} |", file=sys.stderr)
PY
}
echo "| mesh | faces | trimmed | bounded by their outline | by their parameter box | area within 2 % | median area error | max area error | within 2 % of the projected region | max error against it | free edges | shells | BRepCheck | max edge tol / diag | blend pipe error / diag | types | read back off by > 1e-5 |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
run fandisk data/cgal/data/meshes/fandisk.off 24
run fandisk-all data/cgal/data/meshes/fandisk.off 24 --primitives plane,sphere,cylinder,cone,torus,blend
run shark data/cgal/data/meshes/mech-holes-shark.off 30
run shark-all data/cgal/data/meshes/mech-holes-shark.off 30 --primitives plane,sphere,cylinder,cone,torus,blend
run rocker-arm ../shared/data/meshes/rocker-arm.off 30
run fandisk-200 data/cgal/data/meshes/fandisk.off 200 --primitives plane,sphere,cylinder,cone,torus,blend
run cheese data/cgal/data/meshes/cheese.off 20
run cheese data/cgal/data/meshes/cheese.off 60
run cheese data/cgal/data/meshes/cheese.off 300
run rocker-arm ../shared/data/meshes/rocker-arm.off 200
