#!/usr/bin/env bash
# Round-robin long runs of the reader harnesses (one process at a time),
# ROUND seconds each, until the time STOP (epoch seconds).
cd "$(dirname "$0")/../build/fuzz"  # after scripts/fuzz.sh built it
mkdir -p long
ROUND=${ROUND:-480}
STOP=${STOP:?}
n=0
while :; do
  for h in read_off read_obj read_ply_ascii read_ply_binary read_stl_ascii read_stl_binary; do
    now=$(date +%s)
    left=$((STOP - now))
    [ $left -le 30 ] && exit 0
    t=$ROUND; [ $t -gt $left ] && t=$left
    mkdir -p corpus/$h artifacts/$h
    cp -n ../../fuzz/corpus/$h/* corpus/$h/ 2>/dev/null
    /usr/bin/time -f "cpu_user %U cpu_sys %S wall %e" nice -n 19 ./fuzz/fuzz_$h -max_total_time=$t -timeout=5 -max_len=4096 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=artifacts/$h/ corpus/$h > long/$h.$n.log 2>&1
  done
  n=$((n+1))
done
