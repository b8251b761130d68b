#!/usr/bin/env bash
# Sums up libFuzzer logs per harness: executions, CPU seconds (from the
# "cpu_user U cpu_sys S" line GNU time writes, see docs/fuzzing.md), exec/s
# per CPU second, the last cov: and ft: counts, and the corpus size.
#   bash fuzz/summarize.sh LOGDIR CORPUSDIR
# LOGDIR holds <harness>.<n>.log files; CORPUSDIR holds <harness>/ corpora.
set -euo pipefail
logs=${1:?LOGDIR}
corpora=${2:?CORPUSDIR}
printf "%-16s %12s %9s %9s %7s %7s %7s %9s\n" harness executions cpu_s exec/s cov ft files bytes
for h in $(ls "$logs" | sed -n 's/^\(.*\)\.[0-9]*\.log$/\1/p' | sort -u); do
  files=$(ls "$logs"/"$h".*.log | sort -t. -k2 -n)
  execs=$(cat $files | sed -n 's/^stat::number_of_executed_units: *//p' | awk '{s+=$1} END {print s+0}')
  cpu=$(cat $files | sed -n 's/^cpu_user \([0-9.]*\) cpu_sys \([0-9.]*\).*/\1 \2/p' | awk '{s+=$1+$2} END {printf "%.0f", s}')
  last=$(cat $files | grep -E '^#[0-9]+.*cov: [0-9]+ ft: [0-9]+' | tail -n 1)
  cov=$(sed -n 's/.*cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.*ft: \([0-9]*\).*/\1/p' <<<"$last")
  n=$(ls "$corpora/$h" | wc -l)
  bytes=$(cat "$corpora/$h"/* | wc -c)
  rate=$(awk -v e="$execs" -v c="$cpu" 'BEGIN {if (c > 0) printf "%.0f", e / c; else print "-"}')
  printf "%-16s %12s %9s %9s %7s %7s %7s %9s\n" "$h" "$execs" "$cpu" "$rate" "$cov" "$ft" "$n" "$bytes"
done
