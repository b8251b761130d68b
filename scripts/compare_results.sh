#!/usr/bin/env bash
# Checks that a refactor leaves results unchanged: runs `hvsa approximate` on the
# bench meshes with several configurations, once with the CLI of a base commit
# and once with the current tree, and compares labels.txt, proxies.json, the
# PLYs and report.json less its timings byte for byte.
#
#   bash scripts/compare_results.sh [BASE]      (BASE defaults to the commit
#                                                 before the house refactor)
# Environment: JOBS=N build parallelism (default 2); KEEP=1 keeps the outputs
# in build/compare/. Exits non-zero when any file differs.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
base=${1:-a6f5732}
jobs=${JOBS:-2}
work=$root/build/compare
mkdir -p "$work"

# The base CLI, built once per base commit in its own worktree.
base_sha=$(git rev-parse --short "$base")
base_src=$work/src-$base_sha
base_bin=$work/build-$base_sha/hvsa
if [ ! -x "$base_bin" ]; then
  rm -rf "$base_src"
  git worktree prune
  git worktree add --detach -q "$base_src" "$base_sha"
  cmake -S "$base_src" -B "$work/build-$base_sha" -DCMAKE_BUILD_TYPE=Release \
    -DHVSA_BUILD_TESTS=OFF >/dev/null
  cmake --build "$work/build-$base_sha" --target hvsa_cli -j "$jobs" >/dev/null
fi
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/release --target hvsa_cli -j "$jobs" >/dev/null
head_bin=$root/build/release/hvsa

cgal=data/cgal/data/meshes
shared=../shared/data/meshes
# name | mesh | arguments (planar and hybrid, both metrics, seedings, remesh variants)
cases=(
  "fandisk-plane-24|$cgal/fandisk.off|-k 24 --primitives plane"
  "fandisk-hybrid-24|$cgal/fandisk.off|-k 24"
  "fandisk-l2-40-farthest|$cgal/fandisk.off|-k 40 --metric l2 --seeding farthest --color-by type"
  "shark-hybrid-30|$cgal/mech-holes-shark.off|-k 30 --remesh-variant paper"
  "bunny-plane-60-random|$cgal/bunny00.off|-k 60 --primitives plane --seeding random --seed 3"
  "cheese-hybrid-20|$cgal/cheese.off|-k 20 --remesh-from projected --teleport-batch 4"
  "rocker-hybrid-30|$shared/rocker-arm.off|-k 30"
  "blade-hybrid-40|$shared/blade.off|-k 40 --remesh-placement proxies"
)

# report.json less everything that is a timing.
strip_timings() {
  /usr/bin/python3 - "$1" <<'PY'
import json, sys
def strip(x):
    if isinstance(x, dict):
        return {k: strip(v) for k, v in x.items()
                if not (k.endswith("seconds") or k in ("timings", "time", "elapsed"))}
    if isinstance(x, list):
        return [strip(v) for v in x]
    return x
print(json.dumps(strip(json.load(open(sys.argv[1]))), indent=1, sort_keys=True))
PY
}

status=0
compared=0
for c in "${cases[@]}"; do
  IFS='|' read -r name mesh args <<<"$c"
  if [ ! -f "$mesh" ]; then
    echo "compare_results: $name skipped: $mesh is not there" >&2
    continue
  fi
  for side in base head; do
    bin=$base_bin; [ $side = head ] && bin=$head_bin
    rm -rf "$work/out/$side/$name"
    # shellcheck disable=SC2086
    "$bin" approximate "$mesh" $args -o "$work/out/$side/$name" -q
  done
  differ=()
  for f in "$work/out/base/$name"/*; do
    fn=$(basename "$f")
    g=$work/out/head/$name/$fn
    if [ ! -f "$g" ]; then differ+=("$fn(missing)"); continue; fi
    if [ "$fn" = report.json ]; then
      # Through files: cmp stops at the first difference, which would break a pipe.
      strip_timings "$f" >"$work/base.json"
      strip_timings "$g" >"$work/head.json"
      cmp -s "$work/base.json" "$work/head.json" || differ+=("$fn")
    elif [ "$fn" = primitives.step ]; then
      # The STEP header holds the time of writing: compare the data section.
      cmp -s <(sed -n '/^DATA;/,$p' "$f") <(sed -n '/^DATA;/,$p' "$g") || differ+=("$fn")
    else
      cmp -s "$f" "$g" || differ+=("$fn")
    fi
  done
  compared=$((compared + 1))
  if [ ${#differ[@]} -eq 0 ]; then
    echo "compare_results: $name identical"
  else
    echo "compare_results: $name DIFFERS: ${differ[*]}"
    # What a commit named for a change of results must show (energy within
    # 1 %, >= 99.9 % of labels unchanged).
    /usr/bin/python3 - "$work/out/base/$name" "$work/out/head/$name" <<'PY'
import json, os, sys
b, h = sys.argv[1], sys.argv[2]
def energy(d):
    # The engine's own energy where report.json has it (partition_energy:
    # before the final polish by distance), else proxies.json's (older builds).
    report = json.load(open(os.path.join(d, "report.json"))) if os.path.exists(os.path.join(d, "report.json")) else {}
    return report.get("partition_energy", json.load(open(os.path.join(d, "proxies.json")))["energy"])
eb, eh = energy(b), energy(h)
lb = open(os.path.join(b, "labels.txt")).read().split()
lh = open(os.path.join(h, "labels.txt")).read().split()
same = sum(x == y for x, y in zip(lb, lh)) / max(1, len(lb)) if len(lb) == len(lh) else 0.0
ok = abs(eh / eb - 1) <= 0.01 if eb > 0 else eh == eb
print("compare_results:   energy %.10g -> %.10g (ratio %.9f), labels unchanged %.4f %%: %s"
      % (eb, eh, eh / eb if eb > 0 else 1.0, 100 * same, "within" if ok and same >= 0.999 else "BEYOND"))
PY
    status=1
  fi
done
[ "${KEEP:-0}" = 1 ] || rm -rf "$work/out"
echo "compare_results: $compared cases against $base_sha: $([ $status = 0 ] && echo all identical || echo differences)"
exit $status
