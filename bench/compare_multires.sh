#!/usr/bin/env bash
# Multi-resolution against the direct run (issue 11): `hvsa approximate MESH
# -k K --multiresolution auto` and `off`, one run each in turn, on the scale
# ladder's large meshes (bench/make_ladder: fandisk and rocker-arm subdivided
# 2-3 times, with and without vertex noise of sigma = 0.01 % of the diagonal,
# bunny00 once and twice). Prints a markdown table: wall time, engine
# seconds, energy, projection RMS, types and peak memory of both, with the
# ratios. The direct runs take minutes each at 10⁶ triangles.
#   KS="200 30"  MESHES="fandisk_s3 ..."  LADDER=DIR (default: a temporary directory)
#   SAMPLES=20000 (--error-samples)
set -euo pipefail
cd "$(dirname "$0")/.."
KS=${KS:-"200 30"}
MESHES=${MESHES:-"fandisk_s3 fandisk_s3_noise rocker-arm_s3 rocker-arm_s3_noise bunny00_s2 fandisk_s2 rocker-arm_s2_noise bunny00_s1"}
SAMPLES=${SAMPLES:-20000}
hvsa=build/release/hvsa
[ -x "$hvsa" ] || { echo "compare_multires.sh: build first (bash scripts/setup.sh)" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "compare_multires.sh: /usr/bin/time is missing (apt-get install time)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# shellcheck source=bench/ladder.sh
. bench/ladder.sh
# shellcheck source=bench/find_mesh.sh
. bench/find_mesh.sh
log=$tmp/rows.txt
: >"$log"
for k in $KS; do
  for m in $MESHES; do
    base=${m%%_s*}
    if [ ! -f "$ladder/$m.off" ]; then
      src=$(find_mesh "$base.off")
      if [ -z "$src" ]; then echo "compare_multires.sh: $base.off not found: $m left out" >&2; continue; fi
      levels=3; [ "$base" = bunny00 ] && levels=2
      build/bench/bench/make_ladder "$src" --out "$ladder" --levels "$levels" >/dev/null 2>&1
    fi
    for mode in auto off; do
      out=$tmp/out
      rm -rf "$out"
      echo "compare_multires.sh: $m k $k --multiresolution $mode" >&2
      /usr/bin/time -f "%e %M" -o "$tmp/time" "$hvsa" approximate "$ladder/$m.off" -k "$k" \
        --multiresolution "$mode" --error-samples "$SAMPLES" -q -o "$out"
      /usr/bin/python3 - "$m" "$k" "$mode" "$out/report.json" "$tmp/time" >>"$log" <<'PY'
import json, sys
m, k, mode, report, timing = sys.argv[1:]
r = json.load(open(report))
wall, kb = open(timing).read().split()[:2]
s = r["seconds"]
t = r["regions_by_type"]
print(json.dumps({"mesh": m, "k": int(k), "mode": mode, "faces": r["mesh"]["triangles"],
                  "wall": float(wall), "kb": int(kb), "energy": r["partition_energy"],
                  "rms": 100 * r["projected"]["error"]["rms_relative"] if r.get("projected", {}).get("error") else None,
                  "engine": s["setup"] + s["seeding"] + s["lloyd"] + s["teleport"],
                  "types": "/".join(str(t.get(x, 0)) for x in ("plane", "sphere", "cylinder", "blend")),
                  "trimmed": r["step"]["trimmed"]}))
PY
    done
  done
done
/usr/bin/python3 - "$log" <<'PY'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
pairs = {}
for r in rows: pairs.setdefault((r["mesh"], r["k"]), {})[r["mode"]] = r
print("| mesh | faces | k | wall s auto | wall s off | auto/off wall | engine s auto | engine s off | energy auto | energy off | auto/off energy | projection RMS auto | off | types p/s/c/b auto | off | peak MiB auto | off | trimmed auto, off |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---|---:|---:|---|")
ew, ee = [], []
for (m, k), p in pairs.items():
    if "auto" not in p or "off" not in p: continue
    a, o = p["auto"], p["off"]
    ew.append(a["wall"] / o["wall"]); ee.append(a["energy"] / o["energy"])
    rms = lambda x: "-" if x["rms"] is None else f"{x['rms']:.4g}"
    print(f"| {m} | {a['faces']} | {k} | {a['wall']:.1f} | {o['wall']:.1f} | {a['wall'] / o['wall']:.2f} | {a['engine']:.1f} | {o['engine']:.1f} | "
          f"{a['energy']:.6g} | {o['energy']:.6g} | {a['energy'] / o['energy']:.3f} | {rms(a)} | {rms(o)} | {a['types']} | {o['types']} | "
          f"{a['kb'] / 1024:.0f} | {o['kb'] / 1024:.0f} | {a['trimmed']}, {o['trimmed']} |")
if ew:
    print()
    print(f"auto/off over {len(ew)} rows: wall {min(ew):.2f}-{max(ew):.2f}, energy {min(ee):.3f}-{max(ee):.3f}.")
PY
