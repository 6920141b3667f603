#!/usr/bin/env bash
# Installs the built pixsrp into a temporary prefix, then builds and runs tests/consumer against it.
set -eu
build=$1
src=$2
models=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$src" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" >/dev/null
LD_LIBRARY_PATH="$work/prefix/lib:$work/prefix/lib64:${LD_LIBRARY_PATH:-}" "$work/build/consumer" "$models/gnss_boxwing.yaml"
# pixsrp::eval: a grid written by the installed command line, read by a program linked to the
# evaluation library alone, which must not pull in Embree or assimp.
LD_LIBRARY_PATH="$work/prefix/lib:$work/prefix/lib64:${LD_LIBRARY_PATH:-}" \
  "$work/prefix/bin/pixsrp" grid "$models/gnss_boxwing.yaml" --step 30 --pitch 5cm -o "$work/grid.csv" --quiet
LD_LIBRARY_PATH="$work/prefix/lib:$work/prefix/lib64:${LD_LIBRARY_PATH:-}" "$work/build/eval_consumer" "$work/grid.csv"
if LD_LIBRARY_PATH="$work/prefix/lib:$work/prefix/lib64:${LD_LIBRARY_PATH:-}" ldd "$work/build/eval_consumer" | grep -Eq "embree|assimp|yaml-cpp|libssl|libcrypto"; then
  echo "FAIL: eval_consumer depends on a tracing library:"; ldd "$work/build/eval_consumer"; exit 1
fi
echo "consumer: pixsrp::pixsrp and pixsrp::eval usable from an installed tree"
