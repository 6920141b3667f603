"""Earth radiation pressure from Python (docs/earth-radiation.md): Model.erp equals the command line, and ErpLookup
(pixsrp::eval) built from Model.erp_response evaluates within 1e-3 of Model.erp, from B or from an orbit state."""

import numpy as np
import pytest

import pixsrp
from conftest import ROOT

MODEL = ROOT / "models" / "gnss_boxwing.yaml"


def test_erp_equals_the_command_line(cli):
    model = pixsrp.Model(MODEL)
    sun = np.array([0.6, 0.0, -0.8])
    got = model.erp(20200, sun, pitch="5cm")
    want = cli("erp", MODEL, "--altitude-km", 20200, "--sun", "0.6,0,-0.8", "--pitch", "5cm", "--json", "--quiet", json_out=True)
    np.testing.assert_allclose(got["force_N"], want["force_N"], rtol=1e-12, atol=1e-24)
    np.testing.assert_allclose(got["parts"]["ir"]["accel_mps2"], want["parts"]["ir"]["accel_mps2"], rtol=1e-12, atol=1e-27)
    assert got["directions"] == want["quadrature"]["directions"]


def test_lookup_follows_the_trace(tmp_path):
    # A small response table (5 x 12 directions, 30 deg array steps): within 2e-2 of the direct trace, which a
    # wrong frame or a mixed-up part would miss by far. The default grid's 1e-3 is the C++ test's
    # (ErpLookup.MatchesTheDirectTraceAtNodesAndRandomGeometries, label long), which takes a minute to trace it.
    model = pixsrp.Model(MODEL)
    path = tmp_path / "response.csv"
    model.erp_response(path, 20000, rings=5, azimuths=12, array_step_deg=30, edge_on_step_deg=10, pitch="8cm")
    lookup = pixsrp.ErpLookup(path)
    assert lookup.min_altitude_km == pytest.approx(20000)
    rng = np.random.default_rng(3)
    suns = rng.normal(size=(4, 3))
    suns /= np.linalg.norm(suns, axis=1)[:, None]
    values = lookup.at_body(suns, 20200.0)
    for sun, f in zip(suns, values["force_N"]):
        direct = model.erp(20200, sun, pitch="8cm")["force_N"]
        assert np.linalg.norm(f - direct) < 2e-2 * np.linalg.norm(direct)
    # From an orbit state: the same as at_body in the state's frame; yaw turns the Sun about +Z_B.
    r = np.array([[16e6, -19e6, 10e6]])
    sun_pos = pixsrp.AU_m * np.array([0.2, 0.95, 0.24]) / np.linalg.norm([0.2, 0.95, 0.24])
    state = lookup.at_state(r, sun_pos, yaw_deg=0.0)
    s = (sun_pos - r[0]) / np.linalg.norm(sun_pos - r[0])
    z = -r[0] / np.linalg.norm(r[0])
    x = s - s.dot(z) * z
    x /= np.linalg.norm(x)
    sun_B = np.array([s.dot(x), 0.0, s.dot(z)])
    solar = pixsrp.DEFAULT_FLUX_Wpm2 / (np.linalg.norm(sun_pos) / pixsrp.AU_m) ** 2
    body = lookup.at_body(sun_B, (np.linalg.norm(r[0]) - 6378137.0) / 1e3, solar_Wpm2=solar)
    np.testing.assert_allclose(state["force_N"], body["force_N"], rtol=1e-9)
    knocke = lookup.at_state(r, sun_pos, yaw_deg=[20.0], date="2026-06-21T00:00", earth="knocke")
    assert np.linalg.norm(knocke["force_N"] - state["force_N"]) > 1e-3 * np.linalg.norm(state["force_N"])
    with pytest.raises(pixsrp.InputError):
        lookup.at_body([0.0, 0.0, 1.0], 500.0)  # below the table's altitudes
