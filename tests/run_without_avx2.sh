#!/usr/bin/env bash
# The lane functions (smooth_strikes.cpp, curved_strikes.cpp, quadric_lanes.cpp, primary_lanes.cpp,
# part_hit_lanes.cpp) are built twice, for AVX2 and for the x86-64 baseline (SSE2), and the loader
# picks one (support/lane_clones.h). This runs the baseline build where it would be picked: under
# qemu-x86_64 emulating a CPU without AVX2 (Nehalem). Their bit-for-bit tests and the tally's
# equality with pixel-by-pixel booking must pass there, and a CAD-model and a probe force must be
# the same bits as on this machine.
#   run_without_avx2.sh PIXSRP_TESTS PIXSRP MODELS_DIR      (exit 77: no qemu-x86_64 here)
set -eu
tests=$1
pixsrp=$2
models=$3
qemu=$(command -v qemu-x86_64 || true)
[ -n "$qemu" ] || { echo "without AVX2: skipped (no qemu-x86_64; Debian package qemu-user)"; exit 77; }
emulated=("$qemu" -cpu Nehalem)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

PIXSRP_EXPECT_NO_AVX2=1 "${emulated[@]}" "$tests" --gtest_brief=1 \
  --gtest_filter='LaneClones.*:PartHitLanes.*:SmoothStrikes.*:CurvedStrikes.*:QuadricLanes.*:PrimaryLanes.*:FacetTally.UniformArrayEqualsPixelByPixelBooking:SmoothMesh.CadOrbiterRayCountIsPinned:Sphere.RecordedHitsLieOnTheSurfaceWithRadialNormals'

# The same forces, bit for bit (the lines of time and version aside).
same() {  # same NAME ARGS...
  local name=$1
  shift
  "$pixsrp" "$@" >"$work/$name.native"
  "${emulated[@]}" "$pixsrp" "$@" >"$work/$name.emulated"
  if ! diff <(grep -v '"seconds"\|"version"' "$work/$name.native") <(grep -v '"seconds"\|"version"' "$work/$name.emulated"); then
    echo "FAIL: $name differs without AVX2"
    exit 1
  fi
}
same cad force "$models/cad_orbiter.yaml" --sun 0.3,0.5,0.8 --pitch 5mm --uniform --bounces 2 --json --quiet --threads 2
same probe force "$models/probe_curved.yaml" --sun -0.4,0.2,0.9 --pitch 5mm --uniform --bounces 2 --json --quiet --threads 2
echo "without AVX2: ok"
