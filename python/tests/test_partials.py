"""Estimation partials through the bindings (docs/partials.md): those of the command line, in tables and lookups."""

import numpy as np
import pytest

import pixsrp

PITCH = "5cm"


def test_force_partials_are_the_command_lines(boxwing, cli, models):
    r = boxwing.force(sun=[0.3, -0.5, 0.8], pitch=PITCH, partials=True)
    want = cli("force", models / "gnss_boxwing.yaml", "--sun", "0.3,-0.5,0.8", "--pitch", PITCH, "--partials", "--json",
               json_out=True)
    assert list(r.partials) == list(boxwing.parameters)
    assert set(want["partials"]) == set(r.partials)
    for name, p in r.partials.items():
        for key in ("force_N", "accel_mps2", "torque_Nm"):
            np.testing.assert_allclose(p[key], want["partials"][name][key], rtol=2e-9, atol=1e-300, err_msg=name)
    assert boxwing.force(sun=[0.3, -0.5, 0.8], pitch=PITCH).partials == {}
    with pytest.raises(ValueError):
        pixsrp.settings(partials=True, diffuse_rays=2)


def test_with_parameters_changes_one_coefficient(boxwing):
    # Linear with no bounce and no thermal part: F(p + h) = F(p) + h dF/dp to rounding. The box-wing has thermal
    # parts, so compare the reflection part only, which is linear in mli.diffuse at 0 bounces.
    p = boxwing.parameters["mli.diffuse"]
    moved = boxwing.with_parameters({"mli.diffuse": p + 0.01})
    assert moved.parameters["mli.diffuse"] == pytest.approx(p + 0.01)
    assert moved.parameters["cells.specular"] == boxwing.parameters["cells.specular"]
    base = boxwing.force(eps=40.0, pitch=PITCH, bounces=0, partials=True)
    r = moved.force(eps=40.0, pitch=PITCH, bounces=0)
    np.testing.assert_allclose(r.force_N, base.force_N + 0.01 * base.partials["mli.diffuse"]["force_N"], rtol=1e-12, atol=1e-20)
    with pytest.raises(ValueError):
        boxwing.with_parameters({"nothing.specular": 0.1})


def test_table_partials_lookup_and_round_trip(boxwing, tmp_path):
    t = boxwing.eps(30.0, pitch=PITCH, partials=True)
    assert t.parameters == list(boxwing.parameters)
    columns = t.partials()
    assert columns["mli.diffuse"]["accel_mps2"].shape == (len(t), 3)
    path = tmp_path / "eps.csv"
    t.write(path)
    assert (tmp_path / "eps.partials.csv").exists()
    back = pixsrp.read_table(path)
    np.testing.assert_array_equal(back.partials()["cells.specular"]["force_N"], columns["cells.specular"]["force_N"])
    lookup = pixsrp.Lookup(path)
    assert lookup.parameters == t.parameters
    v = lookup.at_eps([30.0, 45.0], partials=True)
    assert v["jacobian_mps2"].shape == (2, 3, len(t.parameters))
    # At a row: the row's partials exactly; between rows: their mean at the midpoint.
    k = t.parameters.index("mli.diffuse")
    np.testing.assert_array_equal(v["jacobian_mps2"][0, :, k], columns["mli.diffuse"]["accel_mps2"][1])
    np.testing.assert_allclose(v["partials"]["mli.diffuse"]["accel_mps2"][1],
                               0.5 * (columns["mli.diffuse"]["accel_mps2"][1] + columns["mli.diffuse"]["accel_mps2"][2]),
                               rtol=1e-14, atol=1e-30)
    assert "partials" not in lookup.at_eps(45.0)
