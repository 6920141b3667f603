#!/usr/bin/env bash
# Distributed sweeps under mpirun: tables of 2 and 3 ranks byte-identical to the single
# process's (metadata lines of time and command line aside) for grid, eps, dirs and spin, and
# an EPS sweep's partials; a job
# killed with SIGKILL mid-way, and one stopped by SIGTERM, resumed into the identical table; bad
# input that every rank sees reported once, with every rank exiting non-zero.
set -u
pixsrp=$1
models=$2
mpirun=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
model="$models/gnss_boxwing.yaml"
# As root (CI), OpenMPI wants --allow-run-as-root; 3 ranks on 2 cores want --oversubscribe.
mpi=("$mpirun" --allow-run-as-root --oversubscribe)
run() { "$@" >"$work/out" 2>"$work/err" || { echo "FAIL: $*"; cat "$work/err"; fail=1; }; }
# Everything but the lines that differ between any two runs.
body() { grep -vE '^# (utc_time|command_line):|"(utc_time|command_line)":|^Current time ' "$1"; }
same() { cmp -s <(body "$1") <(body "$2") || { echo "FAIL $3: differs from the single process's table"; diff <(body "$1") <(body "$2") | head -5; fail=1; }; }

grid=(grid "$model" --step 10 --pitch 1cm --quiet)
run "$pixsrp" "${grid[@]}" -o "$work/grid1.csv"
run "${mpi[@]}" -n 2 "$pixsrp" "${grid[@]}" -o "$work/grid2.csv"
same "$work/grid1.csv" "$work/grid2.csv" "grid, 2 ranks"
run "${mpi[@]}" -n 3 "$pixsrp" grid "$model" --step 10 --pitch 1cm --threads 1 -o "$work/grid3.csv"
same "$work/grid1.csv" "$work/grid3.csv" "grid, 3 ranks of 1 thread"
# Every rank took part, and between them they traced each of the 631 directions once.
summary=$(grep -oE 'rank [0-9]+: [0-9]+' "$work/err" | awk '{n++; s += $3; if ($3 == 0) z = 1} END {print n, s, z + 0}')
[ "$summary" = "3 631 0" ] ||
  { echo "FAIL: the directions traced by rank are not reported as 3 non-zero counts adding up to 631:"; cat "$work/err"; fail=1; }
run "${mpi[@]}" -n 2 "$pixsrp" grid "$model" --step 10 --pitch 1cm --quiet -o "$work/grid2.spo" --format spad
run "$pixsrp" grid "$model" --step 10 --pitch 1cm --quiet -o "$work/grid1.spo" --format spad
same "$work/grid1.spo" "$work/grid2.spo" "SPAD grid, 2 ranks"

run "$pixsrp" eps "$model" --step 5 --pitch 1cm --quiet -o "$work/eps1.csv"
run "${mpi[@]}" -n 3 "$pixsrp" eps "$model" --step 5 --pitch 1cm --quiet -o "$work/eps3.csv"
same "$work/eps1.csv" "$work/eps3.csv" "eps, 3 ranks"
same "$work/eps1.fourier.json" "$work/eps3.fourier.json" "eps Fourier fit, 3 ranks"
printf 'lat_deg,lon_deg\n10,20\n-45,170\n0,0\n89,-3\n' >"$work/dirs.csv"
run "$pixsrp" dirs "$model" --input "$work/dirs.csv" --pitch 1cm --quiet -o "$work/dirs1.csv"
run "${mpi[@]}" -n 3 "$pixsrp" dirs "$model" --input "$work/dirs.csv" --pitch 1cm --quiet -o "$work/dirs3.csv"
same "$work/dirs1.csv" "$work/dirs3.csv" "dirs, 3 ranks (fewer directions than threads in all)"
# Partials travel with the values in the ranks' messages: the partials file is the same too.
run "$pixsrp" eps "$model" --step 15 --pitch 2cm --quiet --partials -o "$work/peps1.csv"
run "${mpi[@]}" -n 3 "$pixsrp" eps "$model" --step 15 --pitch 2cm --quiet --partials -o "$work/peps3.csv"
same "$work/peps1.partials.csv" "$work/peps3.partials.csv" "eps partials, 3 ranks"
spin=(spin "$models/minisat_box.yaml" --gamma-step 15 --phases 12 --pitch 1cm --quiet)
run "$pixsrp" "${spin[@]}" -o "$work/spin1.csv"
run "${mpi[@]}" -n 2 "$pixsrp" "${spin[@]}" -o "$work/spin2.csv"
same "$work/spin1.csv" "$work/spin2.csv" "spin, 2 ranks"

# Killed with SIGKILL mid-way, every rank at once (a node lost): resumed on another count of ranks.
ckpt="$work/grid.ckpt"
"${mpi[@]}" -n 2 "$pixsrp" "${grid[@]}" -o "$work/killed.csv" --checkpoint "$ckpt" >/dev/null 2>&1 &
job=$!
for _ in $(seq 1 600); do
  [ -f "$ckpt" ] && [ "$(grep -vc '^#' "$ckpt")" -ge 30 ] && break
  sleep 0.05
done
# The ranks are mpirun's children (read from /proc: no procps needed), then mpirun itself.
for stat in /proc/[0-9]*/stat; do
  read -r pid _ _ ppid _ <"$stat" 2>/dev/null && [ "$ppid" = "$job" ] && kill -KILL "$pid" 2>/dev/null
done
kill -KILL "$job" 2>/dev/null
wait "$job" 2>/dev/null
[ ! -e "$work/killed.csv" ] || { echo "FAIL SIGKILL: a table was written"; fail=1; }
[ "$(grep -vc '^#' "$ckpt")" -lt 631 ] || { echo "FAIL SIGKILL: the run had finished before it was killed"; fail=1; }
run "${mpi[@]}" -n 3 "$pixsrp" "${grid[@]}" --threads 1 -o "$work/killed.csv" --checkpoint "$ckpt" --resume
same "$work/grid1.csv" "$work/killed.csv" "killed on 2 ranks, resumed on 3"

# SIGTERM to mpirun, which passes it to every rank: a clean stop, said once by rank 0. OpenMPI's
# mpirun passes it on about a second later, so this run must still be going then: a finer grid
# than the one above, on one thread a rank (about 3 s), stopped once 30 directions are saved.
fine=(grid "$model" --step 5 --pitch 1cm --quiet)
run "$pixsrp" "${fine[@]}" -o "$work/fine1.csv"
"${mpi[@]}" -n 2 "$pixsrp" "${fine[@]}" --threads 1 -o "$work/stopped.csv" --checkpoint "$ckpt" >/dev/null 2>"$work/err" &
job=$!
for _ in $(seq 1 600); do
  [ -f "$ckpt" ] && [ "$(grep -vc '^#' "$ckpt")" -ge 30 ] && break
  sleep 0.05
done
kill -TERM "$job"
wait "$job"
[ "$(grep -c 'stopped by SIGTERM' "$work/err")" -eq 1 ] || { echo "FAIL SIGTERM: the stop is not reported once:"; cat "$work/err"; fail=1; }
[ ! -e "$work/stopped.csv" ] || { echo "FAIL SIGTERM: a table was written"; fail=1; }
run "$pixsrp" "${fine[@]}" -o "$work/stopped.csv" --checkpoint "$ckpt" --resume
same "$work/fine1.csv" "$work/stopped.csv" "stopped on 2 ranks, resumed on one process"

# Bad input on every rank: one report, every rank exits 2, no output.
bad_everywhere() {
  local what=$1 pattern=$2
  shift 2
  rm -f "$work"/rc.*
  "${mpi[@]}" -n 3 sh -c '"$@"; echo $? >"'"$work"'/rc.$OMPI_COMM_WORLD_RANK"' sh "$pixsrp" "$@" >/dev/null 2>"$work/err"
  for r in 0 1 2; do
    [ "$(cat "$work/rc.$r" 2>/dev/null)" = 2 ] || { echo "FAIL $what: rank $r exited '$(cat "$work/rc.$r" 2>/dev/null)', not 2"; fail=1; }
  done
  [ "$(grep -c 'error:' "$work/err")" -eq 1 ] && grep -qE -- "$pattern" "$work/err" ||
    { echo "FAIL $what: not reported once as '$pattern':"; cat "$work/err"; fail=1; }
  [ ! -e "$work/bad.csv" ] || { echo "FAIL $what: an output file was written"; fail=1; rm -f "$work/bad.csv"; }
}
printf 'name: x\nmass: 10\ncomponents: []\nmaterials: []\nbogus: 1\n' >"$work/bad.yaml"
bad_everywhere "a bad model" "bad.yaml:5: error: unknown key 'bogus'" grid "$work/bad.yaml" --step 30 -o "$work/bad.csv" --quiet
bad_everywhere "a bad step" "--step: error: the grid step 7 deg does not divide 180" grid "$model" --step 7 -o "$work/bad.csv" --quiet
bad_everywhere "a missing input" "none.csv: error: cannot open the file" dirs "$model" --input "$work/none.csv" -o "$work/bad.csv" --quiet
touch "$ckpt"
bad_everywhere "a checkpoint rank 0 cannot use" "grid.ckpt: error: the checkpoint is empty" "${grid[@]}" -o "$work/bad.csv" --checkpoint "$ckpt" --resume

exit $fail
