#!/usr/bin/env bash
# run_fuzz.sh FUZZER CORPUS REGRESSIONS WORK SECONDS: replays every regression input, then fuzzes
# for SECONDS from the seed corpus (new inputs go to WORK, never into the source tree).
set -eu
fuzzer=$1 corpus=$2 regressions=$3 work=$4 seconds=$5
mkdir -p "$work"
if [ -d "$regressions" ] && [ -n "$(ls -A "$regressions" 2>/dev/null)" ]; then
  "$fuzzer" -runs=1 "$regressions"/*
fi
# A finding is written to WORK/crash-* (or leak-, timeout-, oom-): copy it to REGRESSIONS once fixed.
exec "$fuzzer" -max_total_time="$seconds" -max_len=8192 -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
  -artifact_prefix="$work/" "$work" "$corpus"
