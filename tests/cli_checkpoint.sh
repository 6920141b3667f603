#!/usr/bin/env bash
# --checkpoint and --resume on one process: a run stopped by SIGTERM or SIGINT says so
# in one line, exits 128 + the signal, writes no table and keeps what it traced; one killed by
# SIGKILL leaves a checkpoint that resumes; every resumed table equals the uninterrupted one
# (metadata lines aside); checkpoints that cannot be used are refused with exit status 2.
# cli_checkpoint.sh PIXSRP MODELS [PITCH]: PITCH 1cm (default), or 3cm in the checking build, where
# the sanitizers make each of its eight sweeps about 13 times slower.
set -u
pixsrp=$1
models=$2
pitch=${3:-1cm}
pitch_m=$(awk -v p="${pitch%cm}" 'BEGIN { print p / 100 }')
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
model="$models/gnss_boxwing.yaml"
base=(grid "$model" --step 10 --pitch "$pitch")  # 703 rows, 631 directions (the poles once each)
args=("${base[@]}" --quiet)
run() { "$@" >"$work/out" 2>"$work/err" || { echo "FAIL: $*"; cat "$work/err"; fail=1; }; }
# The table without its metadata lines (command line, time: they differ between runs).
rows() { grep -v '^#' "$1"; }
same_rows() { cmp -s <(rows "$1") <(rows "$2") || { echo "FAIL $3: the table differs from the uninterrupted run's"; fail=1; }; }
# Waits until the checkpoint holds at least $1 records (its lines beyond the 12 of the header).
wait_for_records() {
  for _ in $(seq 1 600); do
    [ -f "$work/run.ckpt" ] && [ "$(grep -vc '^#' "$work/run.ckpt")" -ge "$1" ] && return 0
    sleep 0.05
  done
  echo "FAIL: the checkpoint never reached $1 records"
  fail=1
}

run "$pixsrp" "${args[@]}" -o "$work/ref.csv"
run "$pixsrp" "${args[@]}" -o "$work/plain.csv" --checkpoint "$work/run.ckpt"
same_rows "$work/ref.csv" "$work/plain.csv" "a run with a checkpoint"
[ ! -e "$work/run.ckpt" ] || { echo "FAIL: the checkpoint of a finished run was kept"; fail=1; }

for signal in TERM INT; do
  rm -f "$work/run.ckpt" "$work/out.csv"
  "$pixsrp" "${args[@]}" -o "$work/out.csv" --checkpoint "$work/run.ckpt" 2>"$work/err" &
  pid=$!
  wait_for_records 20
  kill -s "$signal" "$pid"
  wait "$pid"
  rc=$?
  want=$((128 + $(kill -l "$signal")))
  [ "$rc" -eq "$want" ] || { echo "FAIL SIG$signal: exit status $rc, expected $want"; fail=1; }
  [ "$(wc -l <"$work/err")" -eq 1 ] && grep -qE "stopped by SIG$signal: [0-9]+ of 631 directions are saved in .*run.ckpt; run again with --resume" "$work/err" ||
    { echo "FAIL SIG$signal: not one line saying what was saved:"; cat "$work/err"; fail=1; }
  [ ! -e "$work/out.csv" ] || { echo "FAIL SIG$signal: a table was written"; fail=1; }
  run "$pixsrp" "${args[@]}" -o "$work/out.csv" --checkpoint "$work/run.ckpt" --resume
  same_rows "$work/ref.csv" "$work/out.csv" "resumed after SIG$signal"
done

# SIGKILL: no chance to tidy up; the checkpoint holds whatever was written, perhaps a torn line.
rm -f "$work/run.ckpt" "$work/out.csv"
"$pixsrp" "${args[@]}" -o "$work/out.csv" --checkpoint "$work/run.ckpt" 2>/dev/null &
pid=$!
wait_for_records 20
kill -KILL "$pid"
wait "$pid" 2>/dev/null
[ ! -e "$work/out.csv" ] || { echo "FAIL SIGKILL: a table was written"; fail=1; }
"$pixsrp" "${base[@]}" -o "$work/out.csv" --checkpoint "$work/run.ckpt" --resume >"$work/out" 2>"$work/err" ||
  { echo "FAIL: resuming after SIGKILL"; cat "$work/err"; fail=1; }
grep -qE "resuming .*run.ckpt: [0-9]+ of 631 directions already traced" "$work/err" || { echo "FAIL: no resume report:"; cat "$work/err"; fail=1; }
same_rows "$work/ref.csv" "$work/out.csv" "resumed after SIGKILL"

# Spin and EPS sweeps take the same options.
run "$pixsrp" spin "$models/minisat_box.yaml" --gamma-step 30 --phases 8 --pitch 2cm -o "$work/spin_ref.csv" --quiet
run "$pixsrp" spin "$models/minisat_box.yaml" --gamma-step 30 --phases 8 --pitch 2cm -o "$work/spin.csv" --quiet --checkpoint "$work/spin.ckpt" --resume
same_rows "$work/spin_ref.csv" "$work/spin.csv" "spin with a checkpoint"

. "$(dirname "$0")/cli_common.sh"
touch "$work/run.ckpt"
expect_bad "a checkpoint that is there, without --resume" "run.ckpt: error: the checkpoint exists: add --resume" "$work/y.csv" \
  "${args[@]}" -o "$work/y.csv" --checkpoint "$work/run.ckpt"
expect_bad "--resume without --checkpoint" "--resume: error: --resume needs --checkpoint" "$work/y.csv" "${args[@]}" -o "$work/y.csv" --resume
rm -f "$work/run.ckpt"
"$pixsrp" "${args[@]}" -o "$work/z.csv" --checkpoint "$work/run.ckpt" 2>/dev/null &
pid=$!
wait_for_records 5
kill -TERM "$pid"
wait "$pid"
expect_bad "a checkpoint of another pitch" "run.ckpt: error: the checkpoint is of another run: its pitch_m is '$pitch_m', this run's is '0.02'" \
  "$work/y.csv" grid "$model" --step 10 --pitch 2cm --quiet -o "$work/y.csv" --checkpoint "$work/run.ckpt" --resume
expect_bad "a checkpoint of another grid" "the checkpoint is of another run: its sweep is 'latlon_grid step_deg=10'" \
  "$work/y.csv" grid "$model" --step 15 --pitch "$pitch" --quiet -o "$work/y.csv" --checkpoint "$work/run.ckpt" --resume
expect_bad "a table in a directory that is not there" "-o: error: cannot write '.*/nowhere/t.csv': the directory '.*/nowhere' does not exist" \
  "" "${args[@]}" -o "$work/nowhere/t.csv"
expect_bad "a checkpoint in a directory that is not there" "--checkpoint: error: cannot write .*the directory .* does not exist" \
  "$work/y.csv" "${args[@]}" -o "$work/y.csv" --checkpoint "$work/nowhere/c.ckpt"
printf 'lat_deg,lon_deg\n1,2\n' >"$work/notckpt"
expect_bad "a file that is not a checkpoint" "notckpt:1: error: not a pixsrp checkpoint" "$work/y.csv" \
  "${args[@]}" -o "$work/y.csv" --checkpoint "$work/notckpt" --resume

exit $fail
