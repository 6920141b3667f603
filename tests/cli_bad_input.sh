#!/usr/bin/env bash
# The command line on bad input: one line `FILE:LINE: error: ...` on stderr, exit status 2, no output file.
set -u
pixsrp=$1
data=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0

expect_bad() {  # expect_bad DESCRIPTION PATTERN ARGS...
  local what=$1 pattern=$2
  shift 2
  "$pixsrp" "$@" >"$work/out" 2>"$work/err"
  local rc=$?
  if [ "$rc" -ne 2 ]; then echo "FAIL $what: exit status $rc, expected 2"; fail=1; fi
  if [ "$(wc -l <"$work/err")" -ne 1 ]; then echo "FAIL $what: stderr is not one line:"; cat "$work/err"; fail=1; fi
  if ! grep -qE "$pattern" "$work/err"; then echo "FAIL $what: stderr does not match '$pattern':"; cat "$work/err"; fail=1; fi
  if [ -e "$work/hits.ply" ]; then echo "FAIL $what: an output file was written"; fail=1; rm -f "$work/hits.ply"; fi
  if ls "$work" | grep -q tmp; then echo "FAIL $what: a temporary file was left"; fail=1; fi
}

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

expect_bad "missing file" "^$work/none.yaml: error: cannot open" force "$work/none.yaml" --sun 1,0,0 --hits "$work/hits.ply"
expect_bad "undefined material" "^$work/badmat.yaml:6: error: .*'gold' is not defined" force "$work/badmat.yaml" --sun 1,0,0 --hits "$work/hits.ply"
expect_bad "YAML syntax" "^$work/syntax.yaml:[0-9]+: error: YAML syntax" force "$work/syntax.yaml" --eps 30 --hits "$work/hits.ply"
expect_bad "unreadable mesh" "^$work/badmesh.yaml:5: error: .*assimp cannot read it" check "$work/badmesh.yaml"
expect_bad "bad pitch" "^--pitch: error:" force "$work/badmat.yaml" --sun 1,0,0 --pitch 2parsecs
expect_bad "bad sun" "^--sun: error:" force "$work/badmat.yaml" --sun 1,zero,0
expect_bad "two directions" "error: give exactly one of" force "$work/badmat.yaml" --sun 1,0,0 --eps 3
cat >"$work/badcurve.yaml" <<'YAML'
mass: 10
materials:
  m: {specular: 0.1}
components:
  - paraboloid: {rim_center: [0, 0, 1], vertex: [0, 0, 0], radius: 1, facing: sideways}
    material: m
YAML
expect_bad "bad facing" "^$work/badcurve.yaml:5: error: .*facing must be" force "$work/badcurve.yaml" --sun 0,0,1 --hits "$work/hits.ply"
expect_bad "negative diffuse rays" "diffuse-rays" force "$work/badmat.yaml" --sun 1,0,0 --diffuse-rays -1
expect_bad "unknown option" "" force "$work/badmat.yaml" --sun 1,0,0 --frobnicate

if [ "$fail" -eq 0 ]; then echo "cli bad input: all cases exit 2 with one line and no output file"; fi
exit $fail
