#!/usr/bin/env bash
# The command line on bad input: one line `FILE:LINE: error: ...` on stderr, exit status 2, no output file.
set -u
pixsrp=$1
data=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0

. "$(dirname "$0")/cli_common.sh"

cat >"$work/badmat.yaml" <<'YAML'
mass: 10
materials:
  m: {specular: 0.1}
components:
  - box: {center: [0, 0, 0], size: [1, 1, 1]}
    material: gold
YAML
printf 'mass: 10\nmaterials: {m: [1, 2\n' >"$work/syntax.yaml"
cat >"$work/badmesh.yaml" <<YAML
mass: 10
materials:
  m: {specular: 0.1}
components:
  - mesh: {file: $data/meshes/garbage.stl}
    material: m
YAML

expect_bad "missing file" "^$work/none.yaml: error: cannot open" "$work/hits.ply" force "$work/none.yaml" --sun 1,0,0 --hits "$work/hits.ply"
expect_bad "undefined material" "^$work/badmat.yaml:6: error: .*'gold' is not defined" "$work/hits.ply" force "$work/badmat.yaml" --sun 1,0,0 --hits "$work/hits.ply"
expect_bad "YAML syntax" "^$work/syntax.yaml:[0-9]+: error: YAML syntax" "$work/hits.ply" force "$work/syntax.yaml" --eps 30 --hits "$work/hits.ply"
expect_bad "unreadable mesh" "^$work/badmesh.yaml:5: error: .*assimp cannot read it" "$work/hits.ply" check "$work/badmesh.yaml"
expect_bad "bad pitch" "^--pitch: error:" "$work/hits.ply" force "$work/badmat.yaml" --sun 1,0,0 --pitch 2parsecs
expect_bad "bad sun" "^--sun: error:" "$work/hits.ply" force "$work/badmat.yaml" --sun 1,zero,0
expect_bad "two directions" "error: give exactly one of" "$work/hits.ply" force "$work/badmat.yaml" --sun 1,0,0 --eps 3
cat >"$work/badcurve.yaml" <<'YAML'
mass: 10
materials:
  m: {specular: 0.1}
components:
  - paraboloid: {rim_center: [0, 0, 1], vertex: [0, 0, 0], radius: 1, facing: sideways}
    material: m
YAML
expect_bad "bad facing" "^$work/badcurve.yaml:5: error: .*facing must be" "$work/hits.ply" force "$work/badcurve.yaml" --sun 0,0,1 --hits "$work/hits.ply"
expect_bad "negative diffuse rays" "diffuse-rays" "$work/hits.ply" force "$work/badmat.yaml" --sun 1,0,0 --diffuse-rays -1
expect_bad "unknown option" "" "$work/hits.ply" force "$work/badmat.yaml" --sun 1,0,0 --frobnicate

# Model checks: an error refuses the model before any tracing; --strict refuses warnings too.
cat >"$work/inward.yaml" <<YAML
mass: 10
materials:
  m: {specular: 0.1}
components:
  - name: shell
    mesh: {file: $data/meshes/cube_inward.obj}
    material: m
YAML
cat >"$work/open.yaml" <<YAML
mass: 10
materials:
  m: {specular: 0.1}
components:
  - name: sheet
    mesh: {file: $data/meshes/bad_winding.obj}
    material: m
YAML
expect_bad "inward mesh, force" "^$work/inward.yaml:5: error: component 'shell': closed mesh oriented inward" "$work/hits.ply" force "$work/inward.yaml" --sun 1,0,0 --hits "$work/hits.ply"
expect_bad "inward mesh, grid" "oriented inward" "$work/grid.csv" grid "$work/inward.yaml" --step 90 -o "$work/grid.csv"
expect_bad "inward mesh, spin" "oriented inward" "$work/spin.csv" spin "$work/inward.yaml" --gamma-step 90 -o "$work/spin.csv"
expect_bad "inward mesh, check" "^$work/inward.yaml: error: 1 error in the model" "" check "$work/inward.yaml"
expect_bad "open mesh, force --strict" "component 'sheet': .*errors in all" "$work/hits.ply" force "$work/open.yaml" --sun 1,0,0 --strict --hits "$work/hits.ply"
expect_bad "open mesh, check --strict" "errors? in the model" "" check "$work/open.yaml" --strict
expect_bad "silhouette without --sun" "go together" "" check "$work/open.yaml" --silhouette
"$pixsrp" force "$work/open.yaml" --sun 1,0,0 --quiet >/dev/null 2>&1 || { echo "FAIL: an open sheet (a warning) was refused without --strict"; fail=1; }
"$pixsrp" check "$work/open.yaml" --silhouette --sun 0,0,1 >"$work/out" 2>&1 || { echo "FAIL: check --silhouette"; cat "$work/out"; fail=1; }
grep -q '^silhouette_area_m2: 1.000000000$' "$work/out" || { echo "FAIL: silhouette area of the sheet"; cat "$work/out"; fail=1; }

# Thermal: infrared rays need every emissivity; --exclude needs the part.
cat >"$work/warm.yaml" <<'YAML'
mass: 10
materials:
  m: {specular: 0.1, diffuse: 0.2}
components:
  - polygon: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]
    material: m
    thermal: insulated
YAML
expect_bad "thermal rays without emissivity" "^$work/warm.yaml:3: error: material 'm' needs 'emissivity'" "$work/hits.ply" force "$work/warm.yaml" --sun 0,0,1 --thermal-rays 4 --hits "$work/hits.ply"
expect_bad "exclude emitters of none" "^--exclude: error: .*has no emitters" "$work/grid.csv" grid "$work/warm.yaml" --step 90 --exclude emitters -o "$work/grid.csv"
expect_bad "exclude what" "exclude" "$work/grid.csv" grid "$work/warm.yaml" --step 90 --exclude antenna -o "$work/grid.csv"
"$pixsrp" check "$work/warm.yaml" >"$work/out" 2>&1
grep -q "warning: component 'polygon#1': thermal insulated: material 'm' has no emissivity" "$work/out" || { echo "FAIL: check warns of the missing emissivity"; cat "$work/out"; fail=1; }

# Partials: refused with diffuse or thermal rays; eval --partials needs the partials file; a
# partials file of another table is refused naming it.
expect_bad "partials with diffuse rays" "^--partials: error: partials are not carried along diffuse or thermal rays" "$work/eps.csv" eps "$work/warm.yaml" --step 90 --diffuse-rays 2 --partials -o "$work/eps.csv"
expect_bad "partials with thermal rays" "^--partials: error:" "$work/hits.ply" force "$work/warm.yaml" --sun 0,0,1 --thermal-rays 2 --partials --hits "$work/hits.ply"
"$pixsrp" eps "$work/warm.yaml" --step 90 --pitch 5cm --quiet -o "$work/plain.csv" >/dev/null 2>&1
expect_bad "eval partials without the file" "no partials beside the table" "" eval "$work/plain.csv" --eps 45 --partials
"$pixsrp" eps "$work/warm.yaml" --step 45 --pitch 5cm --quiet --partials -o "$work/other.csv" >/dev/null 2>&1
cp "$work/other.partials.csv" "$work/plain.partials.csv"
expect_bad "partials of another table" "^$work/plain.partials.csv:[0-9]+: error: " "" eval "$work/plain.csv" --eps 45 --partials
"$pixsrp" eps "$work/warm.yaml" --step 90 --pitch 5cm --quiet --partials -o "$work/again.csv" >/dev/null 2>&1
cp "$work/again.partials.csv" "$work/kept.partials.csv"
"$pixsrp" eps "$work/warm.yaml" --step 90 --pitch 4cm --quiet -o "$work/again.csv" >/dev/null 2>&1  # traced again, without
cp "$work/kept.partials.csv" "$work/again.partials.csv"
expect_bad "partials of another run" "partials are of another run: their pitch_m is '0.05', the table's '0.04'" "" eval "$work/again.csv" --eps 45 --partials
grep -v '^90,' "$work/plain.csv" | grep -v '^180,' >"$work/onerow.csv"  # the EPS 0 row alone
expect_bad "an eps table of one row" "^$work/onerow.csv: error: an eps table needs at least two rows, not 1" "" eval "$work/onerow.csv" --eps 0

# Earth radiation: every material needs an emissivity; the rule, the table and the Earth model's
# options are checked before anything is traced.
sed 's/gold/m/' "$work/badmat.yaml" >"$work/noir.yaml"
expect_bad "erp without emissivity" "^$work/noir.yaml:3: error: material 'm' needs 'emissivity': the Earth's infrared" "" erp "$work/noir.yaml" --altitude-km 500 --sun 1,0,0
sed 's/specular: 0.1}/specular: 0.1, emissivity: 0.8}/' "$work/noir.yaml" >"$work/ir.yaml"
expect_bad "erp rings" "^erp: error: the cap's rings must be a multiple of 7" "" erp "$work/ir.yaml" --altitude-km 500 --sun 1,0,0 --cap-rings 8
expect_bad "erp altitude" "^--altitude-km: error:" "" erp "$work/ir.yaml" --altitude-km -3 --sun 1,0,0
expect_bad "erp table without -o" "^--eps-step: error: the EPS table needs -o" "" erp "$work/ir.yaml" --altitude-km 500 --eps-step 10
expect_bad "erp table step" "^--eps-step: error: the EPS step must divide 180" "$work/erp.csv" erp "$work/ir.yaml" --altitude-km 500 --eps-step 7 -o "$work/erp.csv"
expect_bad "erp knocke without a date" "^--earth: error: the Knocke Earth needs --date" "" erp "$work/ir.yaml" --altitude-km 500 --sun 1,0,0 --earth knocke
expect_bad "erp knocke bad date" "^--date: error: date '2026-02-30': no such day" "" erp "$work/ir.yaml" --altitude-km 500 --earth knocke --date 2026-02-30 --subpoint-latlon 0,0
expect_bad "erp knocke other sun" "^erp: error: the Sun of --sun is .* deg from the Earth's direction" "" erp "$work/ir.yaml" --altitude-km 500 --earth knocke --date 2026-03-20T12:00 --subpoint-latlon 0,0 --sun 0,0,1
expect_bad "erp knocke sub-point" "^--subpoint-latlon: error: the sub-point must have a latitude in \[-90, 90\]" "" erp "$work/ir.yaml" --altitude-km 500 --earth knocke --date 2026-03-20 --subpoint-latlon 95,0
expect_bad "erp diffuse rays" "^erp: error: .*no --diffuse-rays" "" erp "$work/ir.yaml" --altitude-km 500 --sun 1,0,0 --diffuse-rays 2

if [ "$fail" -eq 0 ]; then echo "cli bad input: all cases exit 2 with one line and no output file"; fi
exit $fail
