#!/usr/bin/env bash
# spin, drift and spinrate end to end, and their bad input: exit status 2, one line on stderr, no
# output file.
set -u
pixsrp=$1
models=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
. "$(dirname "$0")/cli_common.sh"
run() { "$@" >"$work/out" 2>"$work/err" || { echo "FAIL: $*"; cat "$work/err"; fail=1; }; }

run "$pixsrp" spin "$models/contour_cylinder.yaml" --axis 0,0,1 --phases 2 --gamma-step 10 --pitch 2cm -o "$work/spin.csv" --quiet
[ "$(grep -vc '^#' "$work/spin.csv")" -eq 20 ] || { echo "FAIL: spin rows (19 + header)"; fail=1; }
grep -q '^gamma_deg,fx_N,fy_N,fz_N,ax_mps2,ay_mps2,az_mps2,tx_Nm,ty_Nm,tz_Nm$' "$work/spin.csv" || { echo "FAIL: spin header"; fail=1; }
for key in pixsrp_version model_sha256 spin_axis_B phase_reference_B phases step_deg frame; do
  grep -q "^# $key: " "$work/spin.csv" || { echo "FAIL: spin metadata $key missing"; fail=1; }
done
grep -q '^# table: spin$' "$work/spin.csv" || { echo "FAIL: spin table kind"; fail=1; }

run "$pixsrp" drift "$work/spin.csv" --inertia 285 --spin-rpm 15 --ecliptic-pole north --start-day 0 --days 365.25 --json -o "$work/track.csv"
for key in max_excursion_deg analytic_max_excursion_deg day_of_max eq60_max_excursion_deg; do
  grep -q "\"$key\": " "$work/out" || { echo "FAIL: drift --json lacks $key"; cat "$work/out"; fail=1; }
done
python3 -c "import json,sys; d=json.load(open('$work/out')); sys.exit(0 if abs(d['max_excursion_deg']-1.23)<0.03 else 1)" ||
  { echo "FAIL: CONTOUR excursion"; cat "$work/out"; fail=1; }
grep -q '^day,ra_deg,dec_deg,xi,eta,zeta,gamma_deg,excursion_deg,analytic_excursion_deg$' "$work/track.csv" || { echo "FAIL: track header"; fail=1; }
run "$pixsrp" drift "$work/spin.csv" --inertia 285 --spin-rpm 15 --axis-radec 0,90 --start-day 91.3 --days 30
grep -q '^max_excursion_deg: ' "$work/out" || { echo "FAIL: drift key: value output"; fail=1; }

printf 'day,phi_deg\n0,100\n50,120\n' >"$work/angles.csv"
run "$pixsrp" spinrate "$work/spin.csv" --inertia 285 --spin-rpm 15 --sun-angle-file "$work/angles.csv" --days 50 --json -o "$work/rate.csv"
grep -q '"spin_rpm_start": 15' "$work/out" && grep -q '"spin_rpm_end": ' "$work/out" || { echo "FAIL: spinrate --json"; cat "$work/out"; fail=1; }
grep -q '^day,phi_deg,torque_z_Nm,spin_rpm$' "$work/rate.csv" || { echo "FAIL: spinrate header"; fail=1; }

expect_bad "spin: zero axis" 'axis.*zero' "$work/bad.csv" spin "$models/contour_cylinder.yaml" --axis 0,0,0 -o "$work/bad.csv"
expect_bad "spin: axis not three numbers" 'axis: error: expected 3' "$work/bad.csv" spin "$models/contour_cylinder.yaml" --axis 0,1 -o "$work/bad.csv"
expect_bad "spin: step not dividing 180" 'divide 180' "$work/bad.csv" spin "$models/contour_cylinder.yaml" --gamma-step 7 -o "$work/bad.csv"
expect_bad "drift: no starting axis" 'starting spin axis' "$work/bad.csv" drift "$work/spin.csv" --inertia 1 --spin-rpm 1 -o "$work/bad.csv"
expect_bad "drift: pole not north or south" 'north or south' "$work/bad.csv" drift "$work/spin.csv" --inertia 1 --spin-rpm 1 --ecliptic-pole up -o "$work/bad.csv"
expect_bad "drift: negative inertia" 'inertia' "$work/bad.csv" drift "$work/spin.csv" --inertia -1 --spin-rpm 1 --ecliptic-pole north -o "$work/bad.csv"
expect_bad "drift: not a spin table" 'not a pixsrp table.*spin table' "$work/bad.csv" drift "$work/angles.csv" --inertia 1 --spin-rpm 1 --ecliptic-pole north -o "$work/bad.csv"
printf 'day,phi_deg\n0,100\n0,120\n' >"$work/angles_bad.csv"
expect_bad "spinrate: days not ascending" 'angles_bad.csv:3: .*ascend' "$work/bad.csv" spinrate "$work/spin.csv" --inertia 1 --spin-rpm 1 --sun-angle-file "$work/angles_bad.csv" --days 1 -o "$work/bad.csv"
expect_bad "spinrate: no sun angle" 'sun angle' "$work/bad.csv" spinrate "$work/spin.csv" --inertia 1 --spin-rpm 1 --days 1 -o "$work/bad.csv"
expect_bad "spinrate: angle out of range" '0, 180' "$work/bad.csv" spinrate "$work/spin.csv" --inertia 1 --spin-rpm 1 --sun-angle-deg 200 --days 1 -o "$work/bad.csv"
exit $fail
