#!/usr/bin/env bash
# The test suite of the checking build (clang, ASan + UBSan) and a short run of every fuzz target,
# run from the main test suite. Exit 77 (skipped) when the checking build is not there
# (scripts/setup.sh builds it unless PIXSRP_CHECK_BUILD=0).
set -u
dir=$1
if [ ! -f "$dir/CTestTestfile.cmake" ]; then
  echo "no checking build in $dir (scripts/setup.sh makes it; PIXSRP_CHECK_BUILD=0 skipped it): skipped"
  exit 77
fi
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# The consumer project builds against an installed tree without the sanitizers: it is the main
# build's test, not this one's. The long physics runs (label `long`) run once, in the main build.
exec ctest --test-dir "$dir" --output-on-failure -j2 -E '^consumer\.' -LE long
