"""Use an SRP table in an orbit-propagation loop, as an orbit-determination code would: load it once, then evaluate
it at every step for the Sun direction in the body frame.

    python examples/orbit_loop.py [GRID.csv]

Without a table it first computes a coarse grid of the bundled GNSS box-wing. The orbit is a circular GPS-like MEO
(26 560 km, 55 deg inclination) under two-body gravity, propagated for one day with RK4, the spacecraft yaw-steered
(z to the Earth, y normal to the Sun), the Sun fixed in inertial space at 1 AU for the day. It prints how far the SRP
moves the spacecraft against the same orbit without it, and how fast the table is evaluated one vector at a time and
in bulk.

Its functions (`propagate`, `srp_displacement`) are importable: python/tests/orekit checks Orekit against them.
"""

import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import pixsrp

MU_EARTH = 3.986004418e14  # m^3/s^2
quick = os.environ.get("PIXSRP_EXAMPLE_QUICK") == "1"

SUN_I = np.array([1.0, 0.4, 0.2]) / np.linalg.norm([1.0, 0.4, 0.2])  # fixed for the day
A_M, INCLINATION_RAD = 26_560e3, np.radians(55.0)  # the orbit: circular, starting on +X at the node


def body_axes(r_I):
    """Yaw steering: z to the Earth, y = z x sun (normal to the Sun), x = y x z (Sun in the x-z half-plane x > 0)."""
    z = -r_I / np.linalg.norm(r_I)
    y = np.cross(z, SUN_I)
    y /= np.linalg.norm(y)
    return np.array([np.cross(y, z), y, z])  # rows: B axes in I


def acceleration(lookup, r_I, with_srp):
    a = -MU_EARTH * r_I / np.linalg.norm(r_I) ** 3
    if with_srp:
        to_B = body_axes(r_I)
        a_B = lookup.at_sun(to_B @ SUN_I, distance_au=1.0)["accel_mps2"][0]
        a = a + to_B.T @ a_B
    return a


def propagate(lookup, with_srp, hours=24.0, step_s=60.0):
    """The position [m] after `hours` of RK4 steps, with the table's SRP or without."""
    r = np.array([A_M, 0.0, 0.0])
    v = np.sqrt(MU_EARTH / A_M) * np.array([0.0, np.cos(INCLINATION_RAD), np.sin(INCLINATION_RAD)])
    for _ in range(int(round(hours * 3600 / step_s))):
        k1r, k1v = v, acceleration(lookup, r, with_srp)
        k2r, k2v = v + 0.5 * step_s * k1v, acceleration(lookup, r + 0.5 * step_s * k1r, with_srp)
        k3r, k3v = v + 0.5 * step_s * k2v, acceleration(lookup, r + 0.5 * step_s * k2r, with_srp)
        k4r, k4v = v + step_s * k3v, acceleration(lookup, r + step_s * k3r, with_srp)
        r = r + step_s / 6 * (k1r + 2 * k2r + 2 * k3r + k4r)
        v = v + step_s / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
    return r


def srp_displacement(lookup, hours=24.0, step_s=60.0):
    """Where the SRP moves the spacecraft [m, inertial] after `hours`, against the same orbit without it."""
    return propagate(lookup, True, hours, step_s) - propagate(lookup, False, hours, step_s)


def main():
    if len(sys.argv) > 1:
        table_path = sys.argv[1]
    else:
        models = Path(__file__).resolve().parent.parent / "models"
        table_path = os.path.join(tempfile.mkdtemp(), "gnss_grid.csv")
        pixsrp.Model(models / "gnss_boxwing.yaml").grid(step_deg=15 if quick else 5, pitch="5cm" if quick else "2cm").write(table_path)
    lookup = pixsrp.Lookup(table_path)  # loaded once
    shift = np.linalg.norm(srp_displacement(lookup, hours=6 if quick else 24))
    print(f"SRP moves the spacecraft by {shift:.1f} m over {'6 hours' if quick else 'one day'}")

    suns = np.random.default_rng(1).normal(size=(100_000, 3))
    start = time.perf_counter()
    bulk = lookup.at_sun(suns)["accel_mps2"]
    bulk_s = time.perf_counter() - start
    start = time.perf_counter()
    for s in suns[:2000]:
        lookup.at_sun(s)
    single_s = (time.perf_counter() - start) / 2000
    print(f"bulk: {bulk_s / len(suns) * 1e9:.0f} ns per Sun vector; one at a time from Python: {single_s * 1e6:.1f} us per call")
    assert np.allclose(bulk[:5], np.vstack([lookup.at_sun(s)["accel_mps2"] for s in suns[:5]]), rtol=0, atol=0)


if __name__ == "__main__":
    main()
