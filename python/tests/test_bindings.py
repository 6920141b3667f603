"""The bindings return what the command line returns for the same run."""

import json

import numpy as np
import pytest

import pixsrp
from conftest import rows

PITCH = "5cm"


@pytest.mark.parametrize(
    "how, cli_args",
    [
        ({"sun": [0.3, -0.2, 0.9]}, ["--sun", "0.3,-0.2,0.9"]),
        ({"latlon": (-20.0, 135.0)}, ["--latlon", "-20,135"]),
        ({"eps": 37.0, "perturb_deg": 2.0}, ["--eps", "37", "--perturb-deg", "2"]),
    ],
)
def test_force_is_the_command_lines(boxwing, cli, models, how, cli_args):
    r = boxwing.force(**how, pitch=PITCH, bounces=2)
    want = cli("force", models / "gnss_boxwing.yaml", *cli_args, "--pitch", PITCH, "--bounces", "2", "--json", json_out=True)
    # The command line prints 10 significant digits; the counts exactly.
    for key, got in (("force_N", r.force_N), ("accel_mps2", r.accel_mps2), ("torque_Nm", r.torque_Nm), ("sun_B", r.sun_B)):
        np.testing.assert_allclose(got, want[key], rtol=2e-9, atol=1e-300, err_msg=key)
    got = json.loads(r.report_json())
    for key in ("rays", "primary_rays", "pixels", "hits_per_bounce", "force_N", "torque_Nm", "components"):
        assert got[key] == want[key], key
    assert r.rays == want["rays"] and r.pixels == want["pixels"]
    assert list(r.hits_per_bounce) == want["hits_per_bounce"]
    assert isinstance(r.force_N, np.ndarray) and r.force_N.shape == (3,)
    stats = r.stats
    assert stats["rays"] == want["rays"] and list(stats["hits_per_bounce"]) == want["hits_per_bounce"]
    assert stats["power_W"]["incident"] == pytest.approx(want["power_W"]["incident"], rel=2e-9)


def test_hit_cloud_is_the_command_lines(boxwing, cli, models, tmp_path):
    r = boxwing.force(sun=[1, 0.5, 0.2], pitch=PITCH, hits=True)
    r.write_hits_ply(tmp_path / "py.ply")
    cli("force", models / "gnss_boxwing.yaml", "--sun", "1,0.5,0.2", "--pitch", PITCH, "--hits", tmp_path / "cli.ply", "--json")
    assert (tmp_path / "py.ply").read_bytes() == (tmp_path / "cli.ply").read_bytes()
    assert r.hit_points_B.shape == (len(r.hit_bounces), 3) and len(r.hit_bounces) == sum(r.hits_per_bounce)
    # The hits carry the light's force and the heat re-emitted where they are; the antenna beam is no hit.
    np.testing.assert_allclose(r.hit_forces_N.sum(axis=0), r.force_N - r.parts["emitters"]["force_N"], rtol=1e-9)


def test_grid_table_and_every_writer_are_the_command_lines(boxwing, cli, models, tmp_path):
    grid = boxwing.grid(step_deg=30, pitch=PITCH)
    assert len(grid) == 13 * 7 and grid.kind == "latlon_grid"
    assert grid.accel_mps2.shape == (91, 3) and grid.lat_deg.shape == (91,)
    for fmt, name in (("csv", "g.csv"), ("spad", "g.spo"), ("basilisk", "g.xml"), ("surfer", "g.grd")):
        cli("grid", models / "gnss_boxwing.yaml", "--step", 30, "--pitch", PITCH, "--format", fmt, "-o", tmp_path / f"cli_{name}", "--quiet")
        grid.write(tmp_path / f"py_{name}", format=fmt, system_name=boxwing.name)
    for name in ("g.csv", "g.spo", "g.xml", "g_x.grd", "g_y.grd", "g_z.grd"):
        assert rows(tmp_path / f"py_{name}") == rows(tmp_path / f"cli_{name}"), name
    back = pixsrp.read_table(tmp_path / "cli_g.csv")
    for column in ("lat_deg", "lon_deg", "sun_B", "force_N", "accel_mps2", "torque_Nm"):
        np.testing.assert_array_equal(getattr(back, column), getattr(grid, column), err_msg=column)


def test_eps_table_and_fourier_fit_are_the_command_lines(boxwing, cli, models, tmp_path):
    cli("eps", models / "gnss_boxwing.yaml", "--step", 10, "--perturb-deg", 1.5, "--pitch", PITCH, "-o", tmp_path / "cli.csv", "--quiet")
    table = boxwing.eps(step_deg=10, perturb_deg=1.5, pitch=PITCH)
    table.write(tmp_path / "py.csv")
    assert rows(tmp_path / "py.csv") == rows(tmp_path / "cli.csv")
    fit = pixsrp.fit_fourier(table)
    fit.write_json(tmp_path / "py.fourier.json")
    assert rows(tmp_path / "py.fourier.json") == rows(tmp_path / "cli.fourier.json")
    np.testing.assert_allclose(fit(list(table.eps_deg)), table.accel_mps2, atol=5 * fit.max_residual_mps2.max())


def test_directions_and_spin_tables_are_the_command_lines(boxwing, cli, models, tmp_path):
    (tmp_path / "dirs.csv").write_text("lat_deg,lon_deg\n10,20\n-45,170\n89,-3\n")
    cli("dirs", models / "gnss_boxwing.yaml", "--input", tmp_path / "dirs.csv", "--pitch", PITCH, "-o", tmp_path / "cli.csv", "--quiet")
    boxwing.dirs(latlon=[(10, 20), (-45, 170), (89, -3)], pitch=PITCH).write(tmp_path / "py.csv")
    assert rows(tmp_path / "py.csv") == rows(tmp_path / "cli.csv")

    spinner = pixsrp.Model(models / "minisat_box.yaml")
    cli("spin", models / "minisat_box.yaml", "--gamma-step", 30, "--phases", 8, "--pitch", "2cm", "-o", tmp_path / "cli_spin.csv", "--quiet")
    spin = spinner.spin(gamma_step_deg=30, phases=8, pitch="2cm")
    spin.write_csv(tmp_path / "py_spin.csv")
    assert rows(tmp_path / "py_spin.csv") == rows(tmp_path / "cli_spin.csv")
    assert spin.gamma_deg.tolist() == [0, 30, 60, 90, 120, 150, 180]


def test_lookup_evaluates_many_suns_at_once_as_the_command_line_does(boxwing, cli, models, tmp_path):
    boxwing.grid(step_deg=15, pitch=PITCH).write(tmp_path / "grid.csv")
    lookup = pixsrp.Lookup(tmp_path / "grid.csv")
    assert lookup.kind == "latlon_grid" and lookup.mass_kg == boxwing.mass_kg
    suns = np.array([[0.3, -0.2, 0.9], [1, 0, 0], [-0.5, 0.5, -0.7], [0, 0, 1]])
    bulk = lookup.at_sun(suns, distance_au=1.3)
    for k, s in enumerate(suns):
        want = cli("eval", tmp_path / "grid.csv", "--sun", ",".join(map(str, s)), "--distance-au", 1.3, "--json", json_out=True)
        np.testing.assert_allclose(bulk["accel_mps2"][k], want["accel_mps2"], rtol=2e-9, atol=1e-300)
        np.testing.assert_allclose(bulk["torque_Nm"][k], want["torque_Nm"], rtol=2e-9, atol=1e-300)
        np.testing.assert_array_equal(lookup.at_sun(s, distance_au=1.3)["force_N"][0], bulk["force_N"][k])


def test_spin_drift_and_spin_rate_are_the_command_lines(cli, models, tmp_path):
    pixsrp.Model(models / "contour_cylinder.yaml").spin(gamma_step_deg=10, phases=8, pitch="5cm").write_csv(tmp_path / "spin.csv")
    want = cli("drift", tmp_path / "spin.csv", "--inertia", 350, "--spin-rpm", 20, "--ecliptic-pole", "north", "--json", json_out=True)
    got = pixsrp.drift(tmp_path / "spin.csv", inertia_kgm2=350, spin_rpm=20, ecliptic_pole_north=True)
    for key in ("max_excursion_deg", "day_of_max", "analytic_max_excursion_deg", "eq60_max_excursion_deg", "gamma_ave_deg"):
        assert got[key] == pytest.approx(want[key], rel=1e-5), key
    assert got["ecliptic"].shape == (len(got["day"]), 3)
    want = cli("spinrate", tmp_path / "spin.csv", "--inertia", 350, "--spin-rpm", 20, "--sun-angle-deg", 60, "--days", 100, "--json",
               json_out=True)
    got = pixsrp.spin_rate(tmp_path / "spin.csv", inertia_kgm2=350, spin_rpm=20, days=100, sun_angle_deg=60)
    assert got["spin_rpm_end"] == pytest.approx(want["spin_rpm_end"], rel=1e-5)


def test_checkpoints_resume_into_the_same_table(boxwing, tmp_path):
    whole = boxwing.grid(step_deg=30, pitch=PITCH)
    again = boxwing.grid(step_deg=30, pitch=PITCH, checkpoint=tmp_path / "g.ckpt", resume=True)
    np.testing.assert_array_equal(again.force_N, whole.force_N)
    # In Python the checkpoint stays (the table is in memory, not yet written): 67 directions, poles once.
    records = [l for l in (tmp_path / "g.ckpt").read_text().splitlines() if not l.startswith("#")]
    assert len(records) == 13 * 5 + 2
    resumed = boxwing.grid(step_deg=30, pitch=PITCH, checkpoint=tmp_path / "g.ckpt", resume=True)
    np.testing.assert_array_equal(resumed.torque_Nm, whole.torque_Nm)
    with pytest.raises(pixsrp.InputError, match="the checkpoint is of another run: its pitch_m"):
        boxwing.grid(step_deg=30, pitch="4cm", checkpoint=tmp_path / "g.ckpt", resume=True)


def test_bad_input_raises_one_clear_error(models, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nmass: 10\nmaterials: {}\ncomponents: []\nbogus: 1\n")
    with pytest.raises(pixsrp.InputError, match=r"bad.yaml:5: error: unknown key 'bogus'"):
        pixsrp.Model(bad)
    assert issubclass(pixsrp.InputError, ValueError)
    with pytest.raises(ValueError, match="positive length"):
        pixsrp.Model(models / "gnss_boxwing.yaml").force(sun=[0, 0, 1], pitch="-1mm")
    with pytest.raises(ValueError, match="exactly one"):
        pixsrp.Model(models / "gnss_boxwing.yaml").force(sun=[0, 0, 1], eps=3)
    with pytest.raises(ValueError, match="does not divide"):
        pixsrp.Model(models / "gnss_boxwing.yaml").grid(step_deg=7)
    with pytest.raises(pixsrp.InputError):
        pixsrp.Lookup(tmp_path / "none.csv")


def test_python_threads_may_trace_one_model_at_once(boxwing):
    """Four Python threads on one Model (the GIL released while tracing): each direction's result is the serial one, bit for bit."""
    import threading

    suns = [pixsrp.sun_from_latlon(lat, lon) for lat in (-60.0, -20.0, 15.0, 50.0, 80.0) for lon in (-170.0, -90.0, 0.0, 45.0, 135.0)]
    serial = [boxwing.force(sun=s, pitch="6cm", threads=1) for s in suns]
    got = [None] * len(suns)
    start = threading.Barrier(4)

    def work(t):
        start.wait()
        for i in range(t, len(suns), 4):
            got[i] = boxwing.force(sun=suns[i], pitch="6cm", threads=1)

    threads = [threading.Thread(target=work, args=(t,)) for t in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for a, b in zip(got, serial):
        np.testing.assert_array_equal(a.force_N, b.force_N)
        np.testing.assert_array_equal(a.torque_Nm, b.torque_Nm)
        assert a.rays == b.rays


def test_lookup_refuses_bad_sun_vectors_and_distances(boxwing, tmp_path):
    """A NaN, infinite or zero Sun vector, or a distance that is not positive, is an InputError, never a crash."""
    boxwing.grid(step_deg=30, pitch="8cm").write_csv(tmp_path / "g.csv")
    lookup = pixsrp.Lookup(tmp_path / "g.csv")
    for bad in ([np.nan, 0, 0], [np.inf, 0, 0], [0, 0, 0], [-np.inf, np.nan, 1]):
        with pytest.raises(pixsrp.InputError, match="Sun vector"):
            lookup.at_sun(np.array([bad], dtype=float))
    with pytest.raises(ValueError, match="distance"):
        lookup.at_sun([1, 0, 0], distance_m=np.nan)
    # Vectors whose norm is no double still have a direction.
    np.testing.assert_array_equal(lookup.at_sun([[1e308, 1e308, 0], [1e-320, 1e-320, 0]])["force_N"], lookup.at_sun([[1, 1, 0], [1, 1, 0]])["force_N"])


def test_lookup_takes_the_flux_of_the_callers_force_model(boxwing, tmp_path):
    """SPAD area vectors become forces at the flux given; a pixsrp table's forces scale from the flux they were traced at."""
    table = boxwing.grid(step_deg=30, pitch="8cm")
    table.write_spad(tmp_path / "g.spo", "boxwing")
    table.write_csv(tmp_path / "g.csv")
    sun = [[0.3, -0.2, 0.9]]
    at1361 = pixsrp.Lookup(tmp_path / "g.spo").at_sun(sun, mass_kg=1000.0)["force_N"]
    at1000 = pixsrp.Lookup(tmp_path / "g.spo", flux_Wpm2=1000.0).at_sun(sun, mass_kg=1000.0)["force_N"]
    np.testing.assert_allclose(at1000, at1361 * 1000.0 / 1361.0, rtol=1e-14)
    csv1000 = pixsrp.Lookup(tmp_path / "g.csv", flux_Wpm2=1000.0).at_sun(sun)["force_N"]
    np.testing.assert_allclose(csv1000, pixsrp.Lookup(tmp_path / "g.csv").at_sun(sun)["force_N"] * 1000.0 / 1361.0, rtol=1e-14)
    with pytest.raises(pixsrp.InputError, match="flux"):
        pixsrp.Lookup(tmp_path / "g.spo", flux_Wpm2=-5.0)
