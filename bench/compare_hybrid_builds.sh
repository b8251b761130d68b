#!/usr/bin/env bash
# Hybrid engine time and energy of two builds side by side (the speed goal of
# the cones-and-tori issue: the time ratio against the commit before it):
#   bash bench/compare_hybrid_builds.sh BASE_HYBRID_COMPARE NEW_HYBRID_COMPARE [ROUNDS]
# runs the two bench/hybrid_compare binaries in turn, ROUNDS (default 2)
# times each, and prints per row the median hybrid seconds of each, their
# ratio, both energies, and the geometric means. A base build of an older
# commit: git worktree add /tmp/base REV, then configure it as build/bench is
# (bench/run_hybrid.sh) with -DHVSA_BENCH_CGAL_MESHES and
# -DHVSA_BENCH_SHARED_MESHES pointing at this tree's meshes.
set -euo pipefail
base=$1 new=$2 rounds=${3:-2}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for i in $(seq "$rounds"); do
  echo "compare_hybrid_builds: round $i of $rounds" >&2
  "$base" --output "$tmp/base$i.md" 2>/dev/null
  "$new" --output "$tmp/new$i.md" 2>/dev/null
done
/usr/bin/python3 - "$tmp" <<'PY'
import glob, math, statistics, sys
def rows(path):
    out = {}
    for line in open(path):
        c = [x.strip() for x in line.split('|')]
        if len(c) > 10 and c[1].endswith('.off') and c[9]:
            key = (c[1], c[3], c[4])
            if key in out:
                break  # the batched table follows
            out[key] = (float(c[9]), float(c[6]))
    return out
d = sys.argv[1]
base = [rows(f) for f in sorted(glob.glob(d + '/base*.md'))]
new = [rows(f) for f in sorted(glob.glob(d + '/new*.md'))]
print('| mesh | k | metric | base hybrid s | new hybrid s | time ratio | base energy | new energy | energy ratio |')
print('|---|---:|---|---:|---:|---:|---:|---:|---:|')
lt, le = [], []
for key in base[0]:
    if not all(key in r for r in base + new):
        continue
    b = statistics.median(r[key][0] for r in base)
    n = statistics.median(r[key][0] for r in new)
    eb, en = base[0][key][1], new[0][key][1]
    lt.append(math.log(n / b)); le.append(math.log(en / eb))
    print(f'| {key[0]} | {key[1]} | {key[2]} | {b:.3f} | {n:.3f} | {n / b:.3f} | {eb:.4g} | {en:.4g} | {en / eb:.3f} |')
print(f'\nGeometric mean time ratio {math.exp(sum(lt) / len(lt)):.3f} (largest {math.exp(max(lt)):.3f}), '
      f'energy ratio {math.exp(sum(le) / len(le)):.3f}, over {len(lt)} rows, {len(base)} round(s).')
PY
