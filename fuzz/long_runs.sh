#!/usr/bin/env bash
# Long runs of the libFuzzer harnesses, one process at a time, each until it
# reaches its target: RUNS executions (readers: 10 million) or CPU seconds of
# its own CPU time (user + system, read from /proc, so a run on a loaded
# machine still gets its full share), whichever comes first. The watchdog
# stops a run with SIGINT, on which libFuzzer prints its final stats.
# libFuzzer's -timeout is wall time: niced on a shared machine, a reader
# unit of 0.1 s once took over 5 s (CI's smoke run keeps 5 and 10 s), so the
# long runs allow 30 s (readers) and 60 s (approximate); a slow unit still
# shows in stat::slowest_unit_time_sec.
# Logs: build/fuzz/long/<harness>.<ROUND, default 1>.log (GNU time's line last); summary:
# bash fuzz/summarize.sh long corpus (from build/fuzz).
#
#   bash fuzz/long_runs.sh [HARNESS...]     (after scripts/fuzz.sh built them)
#   READER_CPU=1800 APPROXIMATE_CPU=3660 RUNS=10000000 (defaults)
set -uo pipefail
cd "$(dirname "$0")/../build/fuzz"
mkdir -p long
harnesses=("$@")
[ ${#harnesses[@]} -eq 0 ] && harnesses=(read_off read_ply_ascii read_ply_binary read_obj read_stl_ascii read_stl_binary)
reader_cpu=${READER_CPU:-1800}
approximate_cpu=${APPROXIMATE_CPU:-3660}
runs=${RUNS:-10000000}
ticks=$(getconf CLK_TCK)

cpu_seconds() {  # user + system CPU seconds of process $1 (0 once it is gone)
  local stat
  stat=$(cat /proc/"$1"/stat 2>/dev/null) || { echo 0; return; }
  stat=${stat##*) }  # fields after the command name
  set -- $stat
  echo $(( (${12} + ${13}) / ticks ))
}

for h in "${harnesses[@]}"; do
  mkdir -p corpus/$h artifacts/$h
  cp -n ../../fuzz/corpus/$h/* corpus/$h/ 2>/dev/null
  if [ "$h" = approximate ]; then
    cap=$approximate_cpu; limit=(-timeout=60); else
    cap=$reader_cpu; limit=(-timeout=30 -runs=$runs); fi
  log=long/$h.${ROUND:-1}.log
  echo "== $h: until ${limit[*]:1}${limit[1]:+ or }$cap CPU s ($(date -u +%H:%M:%S))" >&2
  /usr/bin/time -f "cpu_user %U cpu_sys %S wall %e" -a -o $log nice -n 19 ./fuzz/fuzz_$h \
    "${limit[@]}" -max_len=4096 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix=artifacts/$h/ corpus/$h > $log 2>&1 &
  timer=$!
  sleep 2
  pid=$(pgrep -P $timer -f "fuzz_$h" | head -n 1)
  while kill -0 $timer 2>/dev/null; do
    if [ -n "$pid" ] && [ "$(cpu_seconds $pid)" -ge "$cap" ]; then kill -INT $pid; fi
    sleep 5
  done
  wait $timer
  echo "   $h exit $? : $(grep -E '^#[0-9]+' $log | tail -n 1)" >&2
done
