#!/usr/bin/env bash
# The hybrid engine on the rows of bench/run_hybrid.sh (fandisk k 24 and
# 150, mech-holes-shark, rocker-arm and bunny00 k 30 and 200, metrics L2 and
# L2,1), from `hvsa approximate` as a user runs it: per row the engine's
# seconds (setup + seeding + Lloyd + teleports from report.json), its energy
# (partition_energy), the Lloyd iterations, each phase's iterations and kept
# teleports, and the regions by type. With a second set of options, both
# side by side with their ratios, or the same options from a second build
# (one run each, in turn: a run moves a row's time by up to a quarter on a
# shared machine).
#   bash bench/engine_rows.sh [--a HVSA_A] [--b HVSA_B] "OPTIONS_A" ["OPTIONS_B"]
# (HVSA_A defaults to build/release/hvsa, HVSA_B to HVSA_A). For example,
# the cost of cones and tori:
#   bash bench/engine_rows.sh "" "--primitives plane,sphere,cylinder,cone,torus,blend"
# and a commit against an older build of hvsa:
#   bash bench/engine_rows.sh --a /tmp/old/build/hvsa --b build/release/hvsa ""
set -euo pipefail
cd "$(dirname "$0")/.."
hvsa_a=build/release/hvsa hvsa_b=
while [ "${1:-}" = "--a" ] || [ "${1:-}" = "--b" ]; do
  if [ "$1" = "--a" ]; then hvsa_a=$2; else hvsa_b=$2; fi
  shift 2
done
[ $# -ge 1 ] || { echo "usage: bash bench/engine_rows.sh [--a HVSA_A] [--b HVSA_B] \"OPTIONS_A\" [\"OPTIONS_B\"]" >&2; exit 2; }
two=$([ $# -ge 2 ] || [ -n "$hvsa_b" ] && echo 1 || echo 0)
a=$1 b=${2-$1}
hvsa_b=${hvsa_b:-$hvsa_a}
for h in "$hvsa_a" "$hvsa_b"; do
  [ -x "$h" ] || { echo "engine_rows.sh: $h not found (bash scripts/setup.sh builds build/release/hvsa)" >&2; exit 1; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# shellcheck source=bench/find_mesh.sh
. bench/find_mesh.sh
# One run: "seconds energy iterations phases types" on one line.
run() {  # hvsa mesh k metric out options
  local hvsa=$1 out=$5
  shift
  # shellcheck disable=SC2086
  "$hvsa" approximate "$1" -k "$2" --metric "$3" --error-samples 0 -q -o "$out" $5 >/dev/null
  /usr/bin/python3 - "$out/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
s = r["seconds"]
engine = s["setup"] + s["seeding"] + s["lloyd"] + s["teleport"]
phases = ", ".join(f"{p['iterations']}/{p['teleports']}" for p in r["phases"])
types = " ".join(f"{n} {t}" for t, n in sorted(r["regions_by_type"].items()))
# Builds before partition_energy reported the engine's energy as "energy".
energy = r.get("partition_energy", r["energy"])
print(f"{engine:.3f}\t{energy:.4g}\t{r['iterations']}\t{phases}\t{types}")
PY
}
if [ "$two" = 1 ]; then
  echo "A: \`$hvsa_a ${a:-(defaults)}\`; B: \`$hvsa_b ${b:-(defaults)}\`; engine seconds, energy, iterations (per phase: iterations/kept teleports), types."
  echo
  echo "| mesh | k | metric | A s | B s | B/A time | A energy | B energy | B/A energy | A iterations | B iterations | A types | B types |"
  echo "|---|---:|---|---:|---:|---:|---:|---:|---:|---|---|---|---|"
else
  echo "\`$hvsa_a ${a:-(defaults)}\`; engine seconds, energy, iterations (per phase: iterations/kept teleports), types."
  echo
  echo "| mesh | k | metric | engine s | energy | iterations | types |"
  echo "|---|---:|---|---:|---:|---|---|"
fi
lt=0 le=0 n=0
for spec in "fandisk.off 24 150" "mech-holes-shark.off 30 200" "rocker-arm.off 30 200" "bunny00.off 30 200"; do
  set -- $spec
  mesh=$(find_mesh "$1")
  if [ -z "$mesh" ]; then echo "| $1 | (missing) |"; continue; fi
  for k in "$2" "$3"; do
    for metric in l2 l21; do
      echo "engine_rows.sh: $1 k $k $metric" >&2
      IFS=$'\t' read -r sa ea ia pa ta < <(run "$hvsa_a" "$mesh" "$k" "$metric" "$tmp/a" "$a")
      name=$([ $metric = l2 ] && echo L2 || echo L2,1)
      if [ "$two" = 1 ]; then
        IFS=$'\t' read -r sb eb ib pb tb < <(run "$hvsa_b" "$mesh" "$k" "$metric" "$tmp/b" "$b")
        rt=$(/usr/bin/python3 -c "print(f'{$sb / $sa:.3f}')")
        re=$(/usr/bin/python3 -c "print(f'{$eb / $ea:.3f}')")
        lt=$(/usr/bin/python3 -c "import math; print($lt + math.log($sb / $sa))")
        le=$(/usr/bin/python3 -c "import math; print($le + math.log($eb / $ea))")
        n=$((n + 1))
        echo "| $1 | $k | $name | $sa | $sb | $rt | $ea | $eb | $re | $ia ($pa) | $ib ($pb) | $ta | $tb |"
      else
        echo "| $1 | $k | $name | $sa | $ea | $ia ($pa) | $ta |"
      fi
    done
  done
done
if [ "$two" = 1 ] && [ "$n" -gt 0 ]; then
  /usr/bin/python3 -c "import math; print(f'\nGeometric mean B/A: time {math.exp($lt / $n):.3f}, energy {math.exp($le / $n):.3f}, over $n rows.')"
fi
