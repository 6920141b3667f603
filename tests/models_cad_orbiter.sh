#!/usr/bin/env bash
# The CAD-like orbiter's meshes are what models/cad_orbiter/make_orbiter.py writes: run it into a
# fresh folder and compare every file byte for byte with the committed ones.
#   models_cad_orbiter.sh MODELS_DIR
set -eu
models=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 "$models/cad_orbiter/make_orbiter.py" "$work" >/dev/null
fail=0
for f in "$work"/*; do
  cmp -s "$f" "$models/cad_orbiter/$(basename "$f")" || { echo "FAIL: $(basename "$f") differs from what make_orbiter.py writes"; fail=1; }
done
for f in "$models"/cad_orbiter/*.obj "$models"/cad_orbiter/*.mtl; do
  [ -e "$work/$(basename "$f")" ] || { echo "FAIL: $(basename "$f") is not written by make_orbiter.py"; fail=1; }
done
[ $fail = 0 ] && echo "models.cad_orbiter: $(ls "$work" | wc -l) files as the script writes them"
exit $fail
