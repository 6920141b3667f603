#!/usr/bin/env bash
# `pixsrp force --json` prints the keys of docs/commands.md and writes the hit cloud; `pixsrp check` runs.
set -eu
pixsrp=$1
models=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$pixsrp" force "$models/gnss_boxwing.yaml" --eps 30 --pitch 2cm --json --hits "$work/hits.ply" --quiet >"$work/out.json"
for key in sun_B force_N accel_mps2 torque_Nm intercepted_area_m2 rays hits_per_bounce seconds pitch_m bounces components; do
  grep -q "\"$key\"" "$work/out.json" || { echo "FAIL: key $key missing"; cat "$work/out.json"; exit 1; }
done
head -c 200 "$work/hits.ply" | grep -q "element vertex" || { echo "FAIL: no PLY header"; exit 1; }
"$pixsrp" force "$models/gnss_boxwing.yaml" --latlon 10,20 --pitch 2cm --bounces 1 | grep -q "^force_N: "
"$pixsrp" force "$models/gnss_boxwing.yaml" --eps 90 --perturb-deg 5 --pitch 2cm | grep -q "^torque_Nm: "
"$pixsrp" check "$models/gnss_boxwing.yaml" | grep -q "^warnings: 0"
"$pixsrp" check "$models/probe_curved.yaml" | grep -q "^warnings: 0"
"$pixsrp" force "$models/probe_curved.yaml" --sun 0.3,0.4,0.8 --pitch 2cm --diffuse-rays 4 --json --quiet >"$work/curved.json"
grep -q '"power_W"' "$work/curved.json" || { echo "FAIL: power_W missing"; cat "$work/curved.json"; exit 1; }
# Adaptive by default, the uniform array on request; a hit cloud is always traced uniformly.
grep -q '"array": "uniform"' "$work/out.json" || { echo "FAIL: a hit cloud run must be uniform"; exit 1; }
"$pixsrp" force "$models/gnss_boxwing.yaml" --eps 30 --pitch 2cm | grep -q "^array: adaptive" || { echo "FAIL: not adaptive"; exit 1; }
"$pixsrp" force "$models/gnss_boxwing.yaml" --eps 30 --pitch 2cm --uniform | grep -q "^array: uniform" || { echo "FAIL: --uniform"; exit 1; }
"$pixsrp" --version | grep -q "^pixsrp "
echo "cli force/check: ok"
