#!/usr/bin/env bash
# run_pytest.sh SOURCE_DIR PIXSRP_CLI [TESTS]: the Python package's tests (python/tests, less the Orekit
# adapter's, which are their own ctest entry: TESTS = python/tests/orekit) with the virtual
# environment scripts/setup.sh installs it in. Exit 77 (skipped) when that is not there
# (PIXSRP_PYTHON=0 skipped it).
set -u
src=$1
python="$src/build-py/venv/bin/python"
if ! "$python" -c "import pixsrp" 2>/dev/null; then
  echo "no Python package in $src/build-py/venv (scripts/setup.sh installs it; PIXSRP_PYTHON=0 skipped it): skipped"
  exit 77
fi
export PIXSRP_CLI=$2 MPLBACKEND=Agg
if [ $# -ge 3 ]; then
  exec "$python" -m pytest -q -p no:cacheprovider "$src/$3"
fi
exec "$python" -m pytest -q -p no:cacheprovider --ignore="$src/python/tests/orekit" "$src/python/tests"
