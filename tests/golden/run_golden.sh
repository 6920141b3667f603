#!/usr/bin/env bash
# Golden outputs of the bundled models: every table, fit, hit cloud and report the command line
# writes for a fixed set of runs, compared byte for byte with the files in tests/golden/expected/,
# less the lines that name the version, the time or the command line. A change that is not meant to
# change results must leave them all identical.
#   run_golden.sh PIXSRP MODELS_DIR            compare (the ctest entry golden.outputs)
#   run_golden.sh PIXSRP MODELS_DIR --write    write them anew (only when results are meant to change)
set -u
pixsrp=$1
models=$2
mode=${3:-compare}
here=$(cd "$(dirname "$0")" && pwd)
expected="$here/expected"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
out="$work/out"
mkdir -p "$out"
fail=0
run() {  # run NAME ARGS...: stdout to NAME.txt
  local name=$1
  shift
  "$pixsrp" "$@" >"$out/$name.txt" 2>"$work/err" || { echo "FAIL: $*"; cat "$work/err"; fail=1; }
}
q="--quiet --threads 2"
# The box-wing of sunlight alone, as it was bundled before it had thermal blocks (the same bytes,
# so the same checksum in the tables); the bundled one, with its thermal models and antenna, below.
bw="$here/models/gnss_boxwing.yaml"
th="$models/gnss_boxwing.yaml"
run force_boxwing force "$bw" --sun 0.3,-0.5,0.8 --pitch 1cm --json $q
run force_boxwing_hits force "$bw" --sun 0.3,-0.5,0.8 --pitch 6cm --json --hits "$out/boxwing_hits.ply" $q
run force_boxwing_eps force "$bw" --eps 37 --perturb-deg 4 --pitch 1cm $q
run force_probe_diffuse force "$models/probe_curved.yaml" --latlon 20,-35 --pitch 1cm --diffuse-rays 4 --json $q
run force_probe_hits force "$models/probe_curved.yaml" --latlon 20,-35 --pitch 5cm --diffuse-rays 2 --json --hits "$out/probe_hits.ply" $q
run force_probe_uniform force "$models/probe_curved.yaml" --sun 1,1,1 --pitch 1cm --uniform --json $q
run grid_boxwing_csv grid "$bw" --step 15 --pitch 2cm -o "$out/grid15.csv" $q
run grid_boxwing_spad grid "$bw" --step 15 --pitch 2cm --format spad -o "$out/grid15.spo" $q
run grid_boxwing_basilisk grid "$bw" --step 30 --pitch 2cm --format basilisk -o "$out/grid30.xml" $q
run grid_boxwing_surfer grid "$bw" --step 30 --pitch 2cm --format surfer -o "$out/grid30.grd" $q
run grid_probe grid "$models/probe_curved.yaml" --step 30 --pitch 2cm --bounces 2 -o "$out/probe_grid30.csv" $q
run eps_boxwing eps "$bw" --step 5 --pitch 2cm -o "$out/eps5.csv" $q
run eps_boxwing_perturbed eps "$bw" --step 10 --perturb-deg 3 --pitch 2cm --fourier-order 4 -o "$out/eps10p.csv" $q
run fit_boxwing fit "$out/eps5.csv" --fourier-order 6 -o "$out/eps5.fit6.json" --quiet
printf 'lat_deg,lon_deg\n10,20\n-45,170\n90,0\n0,-180\n' >"$work/latlon.csv"
printf 'sun_x,sun_y,sun_z\n1,0,0\n0.2,0.3,-0.9\n' >"$work/vectors.csv"
run dirs_latlon dirs "$bw" --input "$work/latlon.csv" --pitch 1cm -o "$out/dirs_latlon.csv" $q
run dirs_vectors dirs "$models/minisat_box.yaml" --input "$work/vectors.csv" --pitch 1cm -o "$out/dirs_vectors.csv" $q
run spin_contour spin "$models/contour_cylinder.yaml" --axis 0,0,1 --phases 4 --gamma-step 10 --pitch 2cm -o "$out/spin_contour.csv" $q
run spin_explorer spin "$models/explorer12.yaml" --axis 0,0,1 --phases 8 --gamma-step 15 --pitch 2cm -o "$out/spin_explorer.csv" $q
run spin_minisat spin "$models/minisat_box.yaml" --axis 0,0,1 --phases 4 --gamma-step 30 --pitch 2cm -o "$out/spin_minisat.csv" $q
run drift_contour drift "$out/spin_contour.csv" --inertia 285 --spin-rpm 15 --ecliptic-pole north --days 100 --json -o "$out/drift_contour.csv"
run spinrate_explorer spinrate "$out/spin_explorer.csv" --inertia 9 --spin-rpm 30 --sun-angle-deg 60 --days 30 --json -o "$out/spinrate_explorer.csv"
run eval_grid eval "$out/grid15.csv" --sun 0.2,0.7,-0.1 --json
run eval_spad eval "$out/grid15.spo" --sun 0.2,0.7,-0.1 --mass 1080 --json
run eval_eps eval "$out/eps5.csv" --eps 47.5 --distance-au 1.3
run eval_fourier eval "$out/eps5.fourier.json" --eps 47.5 --json
for m in "$models"/*.yaml; do run "check_$(basename "$m" .yaml)" check "$m"; done
# The CAD-like orbiter: smooth-shaded meshes read through assimp (docs/geometry.md).
run force_cad force "$models/cad_orbiter.yaml" --latlon 20,-35 --pitch 1cm --json $q
run force_cad_uniform force "$models/cad_orbiter.yaml" --sun 0.6,0.3,-0.7 --pitch 1cm --uniform --json $q
run grid_cad grid "$models/cad_orbiter.yaml" --step 30 --pitch 2cm -o "$out/cad_grid30.csv" $q
# Thermal re-radiation and emitters (docs/thermal.md).
run force_thermal force "$th" --sun 0.3,-0.5,0.8 --pitch 1cm --json $q
run force_thermal_rays force "$th" --eps 37 --pitch 3cm --thermal-rays 4 --json $q
run eps_thermal eps "$th" --step 10 --pitch 2cm -o "$out/eps10_thermal.csv" $q
run grid_thermal_spad grid "$th" --step 30 --pitch 2cm --format spad --exclude emitters -o "$out/grid30_thermal.spo" $q
run spin_thermal spin "$th" --axis 0,1,0 --phases 4 --gamma-step 30 --pitch 3cm -o "$out/spin_thermal.csv" $q
run eval_thermal eval "$out/eps10_thermal.csv" --eps 47.5 --json
# Earth radiation pressure (docs/earth-radiation.md): one geometry of each Earth, the EPS table,
# a small response table.
run erp_gnss erp "$th" --altitude-km 20200 --sun 0.6,0.1,-0.79 --pitch 3cm --json $q
run erp_knocke erp "$th" --altitude-km 500 --earth knocke --date 2026-06-21T06:00 --subpoint-latlon 35,20 --pitch 3cm $q
run erp_eps erp "$th" --altitude-km 500 --eps-step 30 --pitch 4cm -o "$out/erp_eps30.csv" $q
run erp_response erp "$th" --altitude-km 20000 --response --response-rings 3 --response-azimuths 8 --array-step-deg 90 --edge-on-step-deg 45 --pitch 6cm -o "$out/erp_response.csv" $q

# What may differ between runs of the same inputs: the version, the time, the command line and
# the spin table's path (temporary), the folder the models are in, the tracing time.
normalize() {
  sed -E -e 's/^(# )?(pixsrp_version|utc_time|command_line|spin_table|Version|Current time)( *):.*$/\1\2\3: -/' \
         -e 's/"(pixsrp_version|utc_time|command_line|seconds)": ("[^"]*"|[0-9.eE+-]+)/"\1": -/g' \
         -e 's/^(seconds|time_s|trace_s)( *):.*$/\1\2: -/' \
         -e 's|^(# model_file: ).*/([^/]*)$|\1\2|' -e 's|"model_file": "[^"]*/([^/"]*)"|"model_file": "\1"|' \
         -e 's/^(comment ).*(pixsrp [0-9].*)$/\1-/' "$1"
}
if [ "$mode" = "--write" ]; then
  rm -rf "$expected"
  mkdir -p "$expected"
  for f in "$out"/*; do normalize "$f" >"$expected/$(basename "$f")"; done
  echo "golden: wrote $(ls "$expected" | wc -l) files to $expected"
  exit $fail
fi
for f in "$expected"/*; do
  name=$(basename "$f")
  if [ ! -e "$out/$name" ]; then echo "FAIL: $name was not written"; fail=1; continue; fi
  if ! normalize "$out/$name" | cmp -s - "$f"; then
    echo "FAIL: $name differs from the golden file:"
    normalize "$out/$name" | diff "$f" - | head -10
    fail=1
  fi
done
for f in "$out"/*; do [ -e "$expected/$(basename "$f")" ] || { echo "FAIL: $(basename "$f") has no golden file"; fail=1; }; done
[ "$fail" -eq 0 ] && echo "golden: $(ls "$expected" | wc -l) files identical"
exit $fail
