"""The scripts in examples/ run (coarse, with PIXSRP_EXAMPLE_QUICK=1) and print what they say they print."""

import os
import subprocess
import sys

import pytest

from conftest import ROOT


def run_example(name, *args, cwd):
    env = {**os.environ, "PIXSRP_EXAMPLE_QUICK": "1", "MPLBACKEND": "Agg"}
    done = subprocess.run([sys.executable, str(ROOT / "examples" / name), *map(str, args)], capture_output=True, text=True, env=env,
                          cwd=cwd)
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_grid_and_plot(tmp_path):
    out = run_example("grid_and_plot.py", tmp_path, cwd=tmp_path)
    assert "nm/s^2" in out
    for name in ("gnss_grid.csv", "gnss_grid.spo", "gnss_grid.png"):
        assert (tmp_path / name).stat().st_size > 1000, name


def test_orbit_loop(tmp_path):
    out = run_example("orbit_loop.py", cwd=tmp_path)
    moved = float(out.split("moves the spacecraft by ")[1].split(" m")[0])
    assert 0.1 < moved < 1000.0  # 6 hours of GNSS-like SRP (~100 nm/s^2): metres, not kilometres
    assert "ns per Sun vector" in out


def test_native_vs_tessellated(tmp_path):
    out = run_example("native_vs_tessellated.py", cwd=tmp_path)
    lines = [l.split() for l in out.splitlines() if l.strip() and l.split()[0].isdigit()]
    assert [int(l[0]) for l in lines] == [8, 32]
    coarse, fine = (max(float(x) for x in l[1:]) for l in lines)
    assert fine < coarse  # more segments, closer to the native surfaces


def test_estimate_optics(tmp_path):
    out = run_example("estimate_optics.py", cwd=tmp_path)
    recovered = {l.split()[0]: (float(l.split()[1]), float(l.split()[3])) for l in out.split("recovered:")[1].splitlines() if l.strip()}
    assert set(recovered) == {"cells.specular", "radiator.specular", "radiator.diffuse", "mli.specular"}
    # Insulated MLI: diffuse reflection and absorbed recoil push alike, so its diffuse reflectance shows in no force.
    # Its partial is zero to rounding (the tallied hits book a triangle's pixels at their summed power, where the two
    # terms cancel to 1e-16 of it rather than exactly).
    norms = {l.split()[0]: float(l.split()[1]) for l in out.split("over the sweep")[1].split("estimating")[0].splitlines()[1:] if l.strip()}
    assert norms["mli.diffuse"] <= 1e-12 * max(norms.values())
    for name, (value, truth) in recovered.items():
        assert abs(value - truth) < 1e-10, name  # the same pixel array as the observations: recovered to rounding


def test_erp_orbit(tmp_path):
    out = run_example("erp_orbit.py", tmp_path / "erp.png", cwd=tmp_path)
    assert "20200 km: mean radial SRP" in out and "500 km:" in out
    assert (tmp_path / "erp.png").stat().st_size > 10000
