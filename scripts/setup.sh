#!/usr/bin/env bash
# Installs what is missing on a Debian 12 machine (apt-get), then configures and builds pixsrp in
# build/. Safe to run again: it installs nothing that is present and rebuilds incrementally.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake ninja-build pkg-config
          libeigen3-dev libembree-dev libassimp-dev libyaml-cpp-dev libcli11-dev libfmt-dev
          nlohmann-json3-dev libssl-dev libgtest-dev libgmock-dev libcgal-dev
          zlib1g-dev clang libomp-dev libclang-rt-14-dev libopenmpi-dev openmpi-bin python3-venv python3-dev
          qemu-user)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build --parallel "$(nproc)"

# The Orekit adapter (java/, docs/orekit.md): built with Maven in build/java, its JUnit tests run
# once here (which also fetches what the offline test run needs), when a JDK and Maven are here.
# The Python package then carries its jar, and the extra `orekit` (orekit-jpype) is installed.
extras="test"
if command -v javac >/dev/null && command -v mvn >/dev/null; then
  mvn -q -B -f java/pom.xml "-Dpixsrp.java.build=$PWD/build/java" package
  extras="test,orekit"
else
  echo "setup: no JDK or no Maven: the Orekit adapter (java/, pixsrp.orekit) is not built; its tests will skip"
fi

# The Python package: `pip install .` into a virtual environment of its own,
# build-py/venv, with the test extras (pytest); scikit-build-core keeps its build tree in build-py/,
# so that a second run rebuilds only what changed. The main test run runs its tests (python.pytest).
# PIXSRP_PYTHON=0 skips it.
if [ "${PIXSRP_PYTHON:-1}" != 0 ]; then
  [ -x build-py/venv/bin/python ] || python3 -m venv build-py/venv
  build-py/venv/bin/python -m pip install -q --disable-pip-version-check ".[$extras]"
fi

# The checking build: the library, tests and libFuzzer targets built with clang,
# AddressSanitizer and UndefinedBehaviorSanitizer, in build-check/. The main test run runs its
# suite and a short run of every fuzz target (test `checked.suite`). PIXSRP_CHECK_BUILD=0 skips it.
if [ "${PIXSRP_CHECK_BUILD:-1}" != 0 ]; then
  CXX=clang++ cmake -S . -B build-check -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPIXSRP_SANITIZE=ON -DPIXSRP_FUZZ=ON \
    -DPIXSRP_BUILD_APPS=ON -DPIXSRP_WITH_MPI=OFF  # mpirun's own allocations would trip the leak checker
  cmake --build build-check --parallel "$(nproc)"
fi
