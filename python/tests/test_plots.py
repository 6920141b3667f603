"""Each plot renders a PNG of the expected size, not blank, whose colour range is the table's data range."""

import subprocess
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import pixsrp  # noqa: E402
from pixsrp import plot  # noqa: E402

PITCH = "5cm"


def saved(fig, path, dpi=100):
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return mpimg.imread(path)


def expect_picture(image, width, height):
    assert image.shape[:2] == (height, width)
    rgb = image[..., :3]
    assert rgb.std() > 0.05, "blank picture"
    assert len(np.unique((rgb * 255).astype(int).reshape(-1, 3), axis=0)) > 50, "too few colours for a plot"


@pytest.fixture(scope="module")
def grid(boxwing):
    return boxwing.grid(step_deg=15, pitch=PITCH)


def test_grid_maps_span_the_tables_range(grid, tmp_path):
    fig, meshes = plot.plot_grid(grid)
    accel_nm = np.asarray(grid.accel_mps2) * 1e9
    data = {"norm": np.linalg.norm(accel_nm, axis=1), "ax": accel_nm[:, 0], "ay": accel_nm[:, 1], "az": accel_nm[:, 2]}
    for q, mesh in meshes.items():
        assert mesh.norm.vmin == pytest.approx(data[q].min(), rel=1e-12), q
        assert mesh.norm.vmax == pytest.approx(data[q].max(), rel=1e-12), q
        np.testing.assert_allclose(np.sort(np.asarray(mesh.get_array()).ravel()), np.sort(data[q]), rtol=1e-12)
    expect_picture(saved(fig, tmp_path / "grid.png"), 1000, 750)


def test_one_map_puts_longitude_and_latitude_on_its_axes(grid, tmp_path):
    fig, mesh = plot.plot_latlon(grid, "az")
    a = fig.axes[0]
    assert a.get_xlim() == (-180.0, 180.0) and a.get_ylim() == (-90.0, 90.0)
    assert "nm/s" in fig.axes[1].get_ylabel()  # the colour bar
    expect_picture(saved(fig, tmp_path / "az.png"), 1000, 750)


def test_eps_curves_carry_the_fit_and_its_residuals(boxwing, tmp_path):
    table = boxwing.eps(step_deg=5, pitch=PITCH)
    fig, fit = plot.plot_eps(table, order=6)
    top, bottom = fig.axes
    traced = [l for l in top.get_lines() if l.get_linestyle() == "None"]
    accel_nm = np.asarray(table.accel_mps2) * 1e9
    for k, line in enumerate(traced):
        np.testing.assert_allclose(line.get_ydata(), accel_nm[:, k])
    lo, hi = top.get_ylim()
    assert lo <= accel_nm.min() and hi >= accel_nm.max()
    residuals = np.concatenate([l.get_ydata() for l in bottom.get_lines() if len(l.get_ydata()) == len(table)])
    assert np.abs(residuals).max() == pytest.approx(np.max(fit.max_residual_mps2) * 1e9, rel=1e-6)
    expect_picture(saved(fig, tmp_path / "eps.png"), 1000, 750)


def test_parts_plot_draws_the_tables_parts(boxwing, models, tmp_path):
    table = boxwing.eps(step_deg=10, pitch=PITCH)
    fig, parts = plot.plot_parts(table)
    assert set(parts) == {"total", "reflection", "thermal", "emitters"}
    for k, a in enumerate(fig.axes[:3]):
        drawn = {line.get_label(): line.get_ydata() for line in a.get_lines() if line.get_label() in parts}
        np.testing.assert_allclose(drawn["total"], np.asarray(table.accel_mps2)[:, k] * 1e9)
        np.testing.assert_allclose(drawn["thermal"], np.asarray(table.part("thermal")["accel_mps2"])[:, k] * 1e9)
        np.testing.assert_allclose(drawn["reflection"] + drawn["thermal"] + drawn["emitters"], drawn["total"], rtol=1e-12, atol=1e-12)
    expect_picture(saved(fig, tmp_path / "parts.png"), 1000, 750)
    with pytest.raises(ValueError, match="no thermal or emitters parts"):
        plot.plot_parts(pixsrp.Model(models / "minisat_box.yaml").eps(step_deg=30, pitch=PITCH))


def test_spin_table_and_drift_tracks(models, tmp_path):
    spin = pixsrp.Model(models / "contour_cylinder.yaml").spin(gamma_step_deg=10, phases=8, pitch=PITCH)
    fig, (top, bottom) = plot.plot_spin(spin)
    np.testing.assert_allclose(top.get_lines()[0].get_ydata(), np.asarray(spin.force_N)[:, 0] * 1e6)
    expect_picture(saved(fig, tmp_path / "spin.png"), 1000, 750)
    spin.write_csv(tmp_path / "spin.csv")
    tracks = [pixsrp.drift(tmp_path / "spin.csv", 350, 20, axis_radec=(0, 90), start_day=d) for d in (0, 91.3)]
    fig, (left, right) = plot.plot_drift(tracks, ["vernal equinox", "summer solstice"])
    xi = left.get_lines()[0].get_xdata()
    np.testing.assert_allclose(xi, np.degrees(tracks[0]["ecliptic"][:, 0]))
    expect_picture(saved(fig, tmp_path / "drift.png"), 1200, 600)


def test_hit_cloud_colours_span_the_hit_forces(boxwing, tmp_path):
    r = boxwing.force(sun=[1, 0.4, 0.5], pitch="2cm", hits=True)
    fig, cloud = plot.plot_hits(r)
    magnitude = np.linalg.norm(r.hit_forces_N, axis=1) * 1e9
    assert cloud.norm.vmin == pytest.approx(magnitude.min(), rel=1e-12)
    assert cloud.norm.vmax == pytest.approx(magnitude.max(), rel=1e-12)
    expect_picture(saved(fig, tmp_path / "hits.png"), 1000, 750)
    r.write_hits_ply(tmp_path / "hits.ply")
    back = plot.read_hits(tmp_path / "hits.ply")
    np.testing.assert_allclose(back["points_B"], r.hit_points_B, rtol=1e-6, atol=1e-6)


def run_plot(*args):
    """The installed ``pixsrp-plot`` command (beside this Python)."""
    command = Path(sys.executable).with_name("pixsrp-plot")
    return subprocess.run([str(command), *map(str, args)], capture_output=True, text=True)


def test_the_pixsrp_plot_command_draws_every_kind_of_file(boxwing, grid, models, tmp_path):
    grid.write(tmp_path / "grid.csv")
    boxwing.eps(step_deg=10, pitch=PITCH).write(tmp_path / "eps.csv")
    boxwing.dirs(latlon=[(10, 20), (-45, 170), (60, -100), (0, 0)], pitch=PITCH).write(tmp_path / "dirs.csv")
    spin = pixsrp.Model(models / "contour_cylinder.yaml").spin(gamma_step_deg=15, phases=6, pitch=PITCH)
    spin.write_csv(tmp_path / "spin.csv")
    boxwing.force(sun=[0, 0.3, 1], pitch="3cm", hits=True).write_hits_ply(tmp_path / "hits.ply")
    cases = [(["grid.csv"], 1000, 750), (["grid.csv", "--quantity", "ay"], 1000, 750), (["eps.csv"], 1000, 750),
             (["dirs.csv"], 1000, 750), (["spin.csv"], 1000, 750), (["hits.ply"], 1000, 750), (["eps.csv", "--parts"], 1000, 750)]
    # The installed command once (a process of its own starts matplotlib anew: 3-4 s), its entry point for the rest.
    for n, (args, width, height) in enumerate(cases):
        out = tmp_path / (args[0] + f"{n}.png")
        argv = [str(tmp_path / a) if a.endswith((".csv", ".ply")) else a for a in args] + ["-o", str(out)]
        if n == 0:
            done = run_plot(*argv)
            assert done.returncode == 0, done.stderr
        else:
            assert pixsrp.plot.main(argv) == 0
        expect_picture(mpimg.imread(out), width, height)


def test_the_pixsrp_plot_command_refuses_bad_input_in_one_line(tmp_path):
    (tmp_path / "junk.csv").write_text("a,b\n1,2\n")
    done = run_plot(tmp_path / "junk.csv", "-o", tmp_path / "junk.png")
    assert done.returncode == 2
    assert done.stderr.count("\n") == 1 and "junk.csv" in done.stderr and "error" in done.stderr
    assert not (tmp_path / "junk.png").exists()
    done = run_plot(tmp_path / "none.csv", "-o", tmp_path / "x.png")
    assert done.returncode == 2 and done.stderr.count("\n") == 1
