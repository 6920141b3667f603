"""Thermal re-radiation and emitters through the bindings: the command line's parts, tables and lookups."""

import numpy as np
import pytest

import pixsrp

PITCH = "5cm"


def test_force_parts_are_the_command_lines(boxwing, cli, models):
    r = boxwing.force(sun=[0.3, -0.5, 0.8], pitch=PITCH)
    want = cli("force", models / "gnss_boxwing.yaml", "--sun", "0.3,-0.5,0.8", "--pitch", PITCH, "--json", json_out=True)
    assert r.effects == want["effects"] == ["reflection", "thermal", "emitters"]
    total = np.zeros(3)
    for name in ("reflection", "thermal", "emitters"):
        np.testing.assert_allclose(r.parts[name]["force_N"], want["parts"][name]["force_N"], rtol=2e-9, atol=1e-300, err_msg=name)
        total += r.parts[name]["force_N"]
    np.testing.assert_allclose(total, r.force_N, rtol=1e-14)
    assert r.emitted_power_W == pytest.approx(want["power_W"]["emitted"], rel=2e-9)
    # The antenna: 85 W along +Z recoils along -Z, exactly P / c.
    np.testing.assert_allclose(r.parts["emitters"]["force_N"], [0.0, 0.0, -85.0 / 299792458.0], rtol=1e-15)


def test_thermal_rays_change_the_thermal_part_only_a_little(boxwing):
    plain = boxwing.force(eps=30.0, pitch=PITCH)
    traced = boxwing.force(eps=30.0, pitch=PITCH, thermal_rays=8)
    assert traced.emitted_power_W == pytest.approx(plain.emitted_power_W, rel=1e-12)
    thermal = np.linalg.norm(plain.parts["thermal"]["force_N"])
    assert np.linalg.norm(traced.parts["thermal"]["force_N"] - plain.parts["thermal"]["force_N"]) < 0.5 * thermal
    with pytest.raises(ValueError):
        pixsrp.settings(thermal_rays=-1)


def test_table_parts_and_exclude(boxwing, tmp_path):
    t = boxwing.eps(30.0, pitch=PITCH)
    assert t.effects == ["reflection", "thermal", "emitters"]
    antenna = t.part("emitters")
    np.testing.assert_allclose(antenna["force_N"][:, 2], -85.0 / 299792458.0, rtol=1e-15)
    without = t.exclude(emitters=True)
    assert without.effects == ["reflection", "thermal"]
    np.testing.assert_allclose(without.force_N, t.force_N - antenna["force_N"], rtol=0, atol=1e-22)
    with pytest.raises(ValueError):
        without.part("emitters")
    path = tmp_path / "eps.csv"
    t.write_csv(path)
    back = pixsrp.read_table(path)
    assert back.effects == t.effects
    np.testing.assert_array_equal(back.part("thermal")["force_N"], t.part("thermal")["force_N"])
    value = pixsrp.Lookup(path).at_eps(30.0)
    np.testing.assert_allclose(value["parts"]["thermal"]["force_N"][0], t.part("thermal")["force_N"][1], rtol=1e-15)
    np.testing.assert_allclose(value["parts"]["emitters"]["accel_mps2"][0], [0, 0, -85.0 / 299792458.0 / 1080.0], rtol=1e-14)
