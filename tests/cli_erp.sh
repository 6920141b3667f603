#!/usr/bin/env bash
# `pixsrp erp` (docs/earth-radiation.md): one geometry's JSON keys; the EPS table's rows equal the
# one-geometry command at the same angles; the Knocke Earth from a date and a sub-point.
set -eu
pixsrp=$1
models=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
model="$models/gnss_boxwing.yaml"
"$pixsrp" erp "$model" --altitude-km 20200 --sun 0.6,0,-0.8 --pitch 4cm --json --quiet >"$work/one.json"
for key in force_N accel_mps2 torque_Nm parts albedo ir quadrature estimated_error_N directions earth irradiance_Wpm2; do
  grep -q "\"$key\"" "$work/one.json" || { echo "FAIL: key $key missing"; cat "$work/one.json"; exit 1; }
done
"$pixsrp" erp "$model" --altitude-km 20200 --eps-step 45 -o "$work/erp.csv" --pitch 4cm --quiet
grep -q "^# table: erp_eps" "$work/erp.csv" || { echo "FAIL: no erp_eps table"; head -20 "$work/erp.csv"; exit 1; }
[ "$(grep -vc '^#' "$work/erp.csv")" = 6 ] || { echo "FAIL: expected a header and 5 rows"; cat "$work/erp.csv"; exit 1; }
for eps in 45 135; do
  sun=$(python3 -c "import math; e = math.radians($eps); print(f'{math.sin(e)!r},0,{math.cos(e)!r}')")
  "$pixsrp" erp "$model" --altitude-km 20200 --sun "$sun" --pitch 4cm --json --quiet >"$work/at.json"
  python3 - "$work/erp.csv" "$work/at.json" "$eps" <<'PY'
import csv, json, sys
rows = [r for r in csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith('#'))]
row = next(r for r in rows if float(r['eps_deg']) == float(sys.argv[3]))
one = json.load(open(sys.argv[2]))
for k, axis in enumerate('xyz'):
    for col, want in ((f'f{axis}_N', one['force_N'][k]), (f'f{axis}_albedo_N', one['parts']['albedo']['force_N'][k]),
                      (f'f{axis}_ir_N', one['parts']['ir']['force_N'][k]), (f't{axis}_Nm', one['torque_Nm'][k])):
        got = float(row[col])
        scale = max(abs(float(row['fz_N'])), 1e-30) if col.startswith('f') else max(abs(want), abs(got), 1e-30)
        if abs(got - want) > 1e-9 * scale + 1e-24:
            sys.exit(f'FAIL: eps {sys.argv[3]} {col}: table {got!r}, one geometry {want!r}')
PY
done
"$pixsrp" erp "$model" --altitude-km 20200 --earth knocke --date 2026-06-21T12:00 --subpoint-latlon 30,10 --pitch 4cm --quiet | grep -q "^earth: knocke" ||
  { echo "FAIL: knocke"; exit 1; }
echo "cli erp: ok"
