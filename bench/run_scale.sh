#!/usr/bin/env bash
# The scale benchmark (issue 11): `hvsa approximate MESH -k K -o OUT` at
# defaults on the ladder of the remeshing benchmark (fandisk and rocker-arm
# midpoint-subdivided 1 to 3 times, each also with Gaussian vertex noise of
# sigma = 0.01 % of the diagonal; bunny00 subdivided once and twice), at
# k = 200 and k = 30. Reports the median wall time of REPEAT runs, seconds per
# phase (report.json of the median run), peak RSS per face (/usr/bin/time -v),
# the energy and the types against the original mesh's, and the growth
# exponent of the wall time between sizes. Replaces the section between
# <!-- scale-begin --> and <!-- scale-end --> of bench/RESULTS.md.
#
#   REPEAT=3        runs per row (median)
#   KS="200 30"     the k of each row
#   MESHES="fandisk rocker-arm bunny00"
#   LADDER=DIR      where the ladder meshes are made (default: a temporary directory)
#   THREADS=0       --threads (0: every core)
#   MULTIRES=auto   --multiresolution (auto, the default of hvsa: coarse to fine from 200K triangles; off)
# rocker-arm comes from ../shared/data/meshes; rows whose mesh is missing say so.
set -euo pipefail
cd "$(dirname "$0")/.."
REPEAT=${REPEAT:-3}
KS=${KS:-"200 30"}
MESHES=${MESHES:-"fandisk rocker-arm bunny00"}
THREADS=${THREADS:-0}
MULTIRES=${MULTIRES:-auto}
[ -x /usr/bin/time ] || { echo "run_scale.sh: /usr/bin/time is missing (apt-get install time)" >&2; exit 1; }
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/release --target hvsa_cli -j "${JOBS:-2}" >/dev/null
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# shellcheck source=bench/ladder.sh
. bench/ladder.sh
. bench/replace_section.sh

source_of() {
  for d in data/cgal/data/meshes ../shared/data/meshes; do
    [ -f "$d/$1.off" ] && { echo "$d/$1.off"; return; }
  done
}

rows=$tmp/rows.tsv
: >"$rows"
for name in $MESHES; do
  src=$(source_of "$name")
  if [ -z "$src" ]; then
    echo -e "$name\tmissing\t-\t-" >>"$rows"
    echo "run_scale.sh: $name.off not found in data/cgal or ../shared: its rows are left out" >&2
    continue
  fi
  levels=3
  variants=(plain noise)
  if [ "$name" = bunny00 ]; then levels=2; variants=(plain); fi
  build/bench/bench/make_ladder "$src" --out "$ladder" --levels "$levels" 2>/dev/null
  for k in $KS; do
    for variant in "${variants[@]}"; do
      meshes=("$src")
      for l in $(seq 1 "$levels"); do
        if [ "$variant" = plain ]; then meshes+=("$ladder/${name}_s$l.off"); else meshes+=("$ladder/${name}_s${l}_noise.off"); fi
      done
      for level in "${!meshes[@]}"; do
        mesh=${meshes[$level]}
        # The original mesh once per k (the reference of energy and types).
        [ "$variant" = noise ] && [ "$level" = 0 ] && continue
        for r in $(seq 1 "$REPEAT"); do
          out=$tmp/out_${name}_${variant}_${level}_${k}_$r
          echo "run_scale.sh: $(basename "$mesh") k=$k run $r/$REPEAT" >&2
          /usr/bin/time -v -o "$out.time" build/release/hvsa approximate "$mesh" -k "$k" -o "$out" \
            --threads "$THREADS" --multiresolution "$MULTIRES" -q
          echo -e "$name\t$variant\t$level\t$k\t$r\t$out" >>"$rows"
        done
      done
    done
  done
done

/usr/bin/python3 - "$rows" "$tmp/scale.md" <<'PY'
import json, math, re, statistics, sys
rows_path, out_path = sys.argv[1], sys.argv[2]
runs = {}
missing = []
for line in open(rows_path):
    f = line.rstrip("\n").split("\t")
    if f[1] == "missing":
        missing.append(f[0]); continue
    name, variant, level, k, r, out = f
    rep = json.load(open(out + "/report.json"))
    t = open(out + ".time").read()
    wall = t.split("Elapsed (wall clock) time (h:mm:ss or m:ss): ")[1].split("\n")[0]
    parts = [float(x) for x in wall.split(":")]
    wall_s = parts[-1] + 60 * parts[-2] + (3600 * parts[-3] if len(parts) > 2 else 0)
    rss_kb = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", t).group(1))
    types = rep["regions_by_type"]
    runs.setdefault((name, variant, int(level), int(k)), []).append((wall_s, rss_kb, rep, types))

def energy_of(rep):
    return rep["energy"]

out = []
out.append("Wall time: median of the runs of `hvsa approximate MESH -k K -o OUT --threads T --multiresolution M -q`, other options at defaults (read, approximate, project, remesh, errors, write), by `/usr/bin/time -v`; the phases are `report.json`'s seconds of the median run (engine = setup + seeding + lloyd + teleport). KB/face: peak RSS / triangles. Exponent: log(t / t_prev) / log(n / n_prev) against the previous size of the same ladder. Energy and types (p/s/c/b = planes/spheres/cylinders/blends) against the original mesh's (level 0) at the same k; flat midpoint subdivision keeps the surface, so the plain ladder should keep them. Goal met (1.3M-face rocker arm): wall < 40 s and KB/face <= 1; every row: exponent <= 1.15; plain rows: energy within 2 % of the original's and the same types.")
out.append("")
out.append("| mesh | level | faces | k | runs | wall s | read | engine | of which fine | remesh | errors | KB/face | exponent | energy | /original | types p/s/c/b | coarse faces | goal met |")
out.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|---|")
order = sorted(runs, key=lambda x: (x[0], x[3], x[1] != "plain", x[2]))
for key in order:
    name, variant, level, k = key
    rs = sorted(runs[key], key=lambda x: x[0])
    wall, rss, rep, types = rs[len(rs) // 2]
    faces = rep["mesh"]["triangles"]
    s = rep["seconds"]
    engine = s["setup"] + s["seeding"] + s["lloyd"] + s["teleport"]
    fine = sum(p["seconds"] for p in rep.get("phases", []) if p["name"] == "fine")
    prev = runs.get((name, variant, level - 1, k)) or (runs.get((name, "plain", 0, k)) if level == 1 else None)
    expo = "-"
    ok = []
    if prev:
        pw = sorted(prev, key=lambda x: x[0])[len(prev) // 2]
        pf = pw[2]["mesh"]["triangles"]
        e = math.log(wall / pw[0]) / math.log(faces / pf)
        expo = f"{e:.2f}"
        ok.append(("exponent", e <= 1.15))
    base = runs.get((name, "plain", 0, k))
    ratio = "-"
    tstr = "/".join(str(types.get(t, 0)) for t in ("plane", "sphere", "cylinder", "blend"))
    if base and level > 0:
        b = sorted(base, key=lambda x: x[0])[len(base) // 2]
        er = energy_of(rep) / energy_of(b[2])
        ratio = f"{er:.3f}"
        if variant == "plain":
            ok.append(("energy", abs(er - 1) <= 0.02))
            ok.append(("types", types == b[3]))
    kb = rss / faces
    if name == "rocker-arm" and level == 3:
        ok.append(("40 s", wall < 40))
        ok.append(("1 KB/face", kb <= 1.0))
    goal = "-" if not ok else ("yes" if all(v for _, v in ok) else "no: " + ", ".join(n for n, v in ok if not v))
    label = name + ("" if variant == "plain" else " +noise")
    out.append(f"| {label} | {level} | {faces} | {k} | {len(rs)} | {wall:.1f} | {s['read']:.1f} | {engine:.1f} | {fine:.1f} | {s['remesh']:.1f} | {s['errors']:.1f} | {kb:.2f} | {expo} | {energy_of(rep):.6g} | {ratio} | {tstr} | {rep.get('coarse_faces', '-')} | {goal} |")
if missing:
    out.append("")
    out.append("Not run (mesh not found): " + ", ".join(missing))
open(out_path, "w").write("\n".join(out) + "\n")
PY
note="REPEAT=$REPEAT KS=\"$KS\" MESHES=\"$MESHES\" THREADS=$THREADS MULTIRES=$MULTIRES"
replace_section scale "$tmp/scale.md" "Scale: the full run on the ladder (issue 11)" "bash bench/run_scale.sh" "$note"
echo "run_scale.sh: updated bench/RESULTS.md" >&2
