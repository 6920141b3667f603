#!/usr/bin/env bash
# The sweep commands end to end: eps (+ its Fourier fit), grid in every format, dirs, fit, eval;
# and their bad input: exit status 2, one line on stderr, no output file.
set -u
pixsrp=$1
models=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
model="$models/gnss_boxwing.yaml"
run() { "$@" >"$work/out" 2>"$work/err" || { echo "FAIL: $*"; cat "$work/err"; fail=1; }; }

run "$pixsrp" eps "$model" --step 15 --pitch 5cm -o "$work/eps.csv" --quiet
[ "$(grep -vc '^#' "$work/eps.csv")" -eq 14 ] || { echo "FAIL: eps rows"; fail=1; }
grep -q '^eps_deg,perturb_deg,sun_x' "$work/eps.csv" || { echo "FAIL: eps header"; fail=1; }
for key in pixsrp_version model_file model_sha256 mass_kg center_of_mass_m flux_Wpm2 pitch_m bounces diffuse_rays command_line utc_time; do
  grep -q "^# $key: " "$work/eps.csv" || { echo "FAIL: metadata $key missing"; fail=1; }
done
grep -q '"rms_mps2"' "$work/eps.fourier.json" || { echo "FAIL: eps fit not written"; fail=1; }
run "$pixsrp" fit "$work/eps.csv" --fourier-order 3 -o "$work/fit.json" --quiet
run "$pixsrp" eval "$work/fit.json" --eps 30 --json
grep -q '"accel_mps2"' "$work/out" || { echo "FAIL: eval of a Fourier model"; fail=1; }
run "$pixsrp" eval "$work/eps.csv" --eps 37.5 --distance-au 1.5

run "$pixsrp" grid "$model" --step 30 --pitch 5cm -o "$work/grid.csv" --quiet
[ "$(grep -vc '^#' "$work/grid.csv")" -eq 92 ] || { echo "FAIL: grid rows (13 x 7 + header)"; fail=1; }
run "$pixsrp" eval "$work/grid.csv" --sun 0.3,-0.2,0.9 --json
grep -q '"torque_Nm"' "$work/out" || { echo "FAIL: eval of a grid"; fail=1; }
run "$pixsrp" grid "$model" --step 30 --pitch 5cm -o "$work/grid.spo" --format spad --quiet
run "$pixsrp" eval "$work/grid.spo" --sun 0.3,-0.2,0.9 --mass 1080
run "$pixsrp" grid "$model" --step 30 --pitch 5cm -o "$work/grid.xml" --format basilisk --quiet
grep -q '<torqueBValues>' "$work/grid.xml" || { echo "FAIL: basilisk"; fail=1; }
run "$pixsrp" grid "$model" --step 30 --pitch 5cm -o "$work/grid.grd" --format surfer --quiet
for a in x y z; do head -1 "$work/grid_$a.grd" | grep -q DSAA || { echo "FAIL: surfer $a"; fail=1; }; done

printf 'lat_deg,lon_deg\n10,20\n-45,170\n' >"$work/dirs.csv"
run "$pixsrp" dirs "$model" --input "$work/dirs.csv" --pitch 5cm -o "$work/dirs_out.csv" --quiet
[ "$(grep -vc '^#' "$work/dirs_out.csv")" -eq 3 ] || { echo "FAIL: dirs rows"; fail=1; }

. "$(dirname "$0")/cli_common.sh"
expect_bad "grid step" "^--step: error: .*does not divide" "$work/bad.csv" grid "$model" --step 7 -o "$work/bad.csv"
expect_bad "spad step" "whole-degree" "$work/bad.spo" grid "$model" --step 2.5 --format spad -o "$work/bad.spo"
expect_bad "format" "unknown table format" "$work/bad.csv" grid "$model" --step 30 --format xlsx -o "$work/bad.csv"
expect_bad "spad of eps" "lat/lon grids" "$work/bad.spo" eps "$model" --format spad -o "$work/bad.spo"
printf 'lat_deg,lon_deg\n10,20\n95,0\n' >"$work/baddirs.csv"
expect_bad "dirs latitude" "^$work/baddirs.csv:3: error: latitude" "$work/bad.csv" dirs "$model" --input "$work/baddirs.csv" -o "$work/bad.csv"
expect_bad "fit order" "needs at least" "$work/bad.json" fit "$work/eps.csv" --fourier-order 9 -o "$work/bad.json"
expect_bad "fit of a grid" "needs an eps table" "$work/bad.json" fit "$work/grid.csv" -o "$work/bad.json"
expect_bad "eval grid by eps" "Sun direction" "" eval "$work/grid.csv" --eps 30
expect_bad "eval spad without mass" "no mass" "" eval "$work/grid.spo" --sun 0,0,1
expect_bad "eval missing table" "cannot open" "" eval "$work/none.csv" --sun 0,0,1

if [ "$fail" -eq 0 ]; then echo "cli sweeps: ok"; fi
exit $fail
