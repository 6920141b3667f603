"""Pictures of SRP models (matplotlib): lat/lon maps, EPS curves with their Fourier fit, the parts of the force
(reflection, thermal, emitters), spin tables, spin-axis drift tracks and hit point clouds. Each function draws into a new figure (or the axes given) and returns the
figure and what it drew, so that a script can adjust it; :func:`main` is the ``pixsrp-plot`` command.

Accelerations are drawn in nm/s^2 (the unit POD analysts read SRP in), forces in micronewtons, torques in
micronewton metres; angles in degrees. Colour ranges are the data's own range, minimum to maximum.
"""

from __future__ import annotations

import argparse
import os
import sys
from typing import List, Optional, Sequence

import numpy as np

import matplotlib.pyplot as plt
from matplotlib.colors import Normalize

from . import _core, fit_fourier, read_spin_table, read_table

NM = 1e9  # m/s^2 -> nm/s^2
MICRO = 1e6

FIGSIZE = (10.0, 7.5)  # inches: 1000 x 750 pixels at the default 100 dpi
QUANTITIES = {"norm": "|a|", "ax": "a_x", "ay": "a_y", "az": "a_z"}


def _figure(ax=None, ncols: int = 1, nrows: int = 1, figsize=FIGSIZE, **kw):
    if ax is not None:
        return ax.figure, np.atleast_1d(ax)
    fig, axes = plt.subplots(nrows, ncols, figsize=figsize, squeeze=False, **kw)
    return fig, axes.ravel()


def _quantity(accel_mps2: np.ndarray, quantity: str) -> np.ndarray:
    if quantity == "norm":
        return np.linalg.norm(accel_mps2, axis=1) * NM
    if quantity in ("ax", "ay", "az"):
        return accel_mps2[:, "xyz".index(quantity[1])] * NM
    raise ValueError(f"unknown quantity {quantity!r} (norm, ax, ay or az)")


def grid_axes(table) -> tuple:
    """The longitudes and latitudes [deg] of a lat/lon grid table, and its rows as an index array (lon, lat)."""
    if table.kind != "latlon_grid":
        raise ValueError(f"a lat/lon map needs a grid table, not a '{table.kind}' table")
    lon, lat = np.asarray(table.lon_deg), np.asarray(table.lat_deg)
    lons, lats = np.unique(lon), np.unique(lat)
    if lons.size * lats.size != lon.size:
        raise ValueError("the grid table is not a full lon x lat grid")
    return lons, lats


def plot_latlon(table, quantity: str = "norm", ax=None, cmap: Optional[str] = None):
    """One lat/lon map of ``quantity`` (``norm`` = |a|, ``ax``, ``ay``, ``az``) of a grid table, in nm/s^2 at 1 AU:
    Sun longitude in B along x, latitude along y. Returns (figure, mesh); the colour range is the data's range."""
    lons, lats = grid_axes(table)
    values = _quantity(np.asarray(table.accel_mps2), quantity).reshape(lons.size, lats.size).T  # rows: latitude
    fig, (a,) = _figure(ax)
    norm = Normalize(vmin=float(values.min()), vmax=float(values.max()))
    mesh = a.pcolormesh(lons, lats, values, shading="nearest", norm=norm, cmap=cmap or ("viridis" if quantity == "norm" else "RdBu_r"))
    a.set_xlabel("Sun longitude in B [deg]")
    a.set_ylabel("Sun latitude in B [deg]")
    a.set_xlim(lons[0], lons[-1])
    a.set_ylim(lats[0], lats[-1])
    a.set_xticks(np.arange(-180, 181, 60))
    a.set_yticks(np.arange(-90, 91, 30))
    a.set_title(f"{QUANTITIES[quantity]} [nm/s$^2$]")
    fig.colorbar(mesh, ax=a, label=f"{QUANTITIES[quantity]} [nm/s$^2$]")
    return fig, mesh


def plot_grid(table, title: Optional[str] = None):
    """The four maps of a grid table: |a|, a_x, a_y and a_z (nm/s^2). Returns (figure, {quantity: mesh})."""
    fig, axes = _figure(ncols=2, nrows=2, layout="constrained")
    meshes = {}
    for a, q in zip(axes, QUANTITIES):
        meshes[q] = plot_latlon(table, q, ax=a)[1]
    fig.suptitle(title or _title(table, "SRP acceleration at 1 AU, body frame"))
    return fig, meshes


def plot_directions(table, quantity: str = "norm", ax=None):
    """A list of directions (``pixsrp dirs``) on the lat/lon plane, coloured by ``quantity`` in nm/s^2."""
    values = _quantity(np.asarray(table.accel_mps2), quantity)
    fig, (a,) = _figure(ax, layout="constrained")
    norm = Normalize(vmin=float(values.min()), vmax=float(values.max()))
    points = a.scatter(table.lon_deg, table.lat_deg, c=values, norm=norm, cmap="viridis", s=30)
    a.set_xlim(-180, 180)
    a.set_ylim(-90, 90)
    a.set_xlabel("Sun longitude in B [deg]")
    a.set_ylabel("Sun latitude in B [deg]")
    fig.colorbar(points, ax=a, label=f"{QUANTITIES[quantity]} [nm/s$^2$]")
    a.set_title(_title(table, f"{QUANTITIES[quantity]} at 1 AU"))
    return fig, points


def plot_eps(table, order: Optional[int] = None):
    """EPS curves of a_x, a_y, a_z (nm/s^2) with the least-squares Fourier fit (``pixsrp eps``'s), and below them the
    fit's residuals. Returns (figure, fit)."""
    if table.kind != "eps":
        raise ValueError(f"EPS curves need an eps table, not a '{table.kind}' table")
    fit = fit_fourier(table, order)
    eps = np.asarray(table.eps_deg)
    accel = np.asarray(table.accel_mps2) * NM
    dense = np.linspace(eps.min(), eps.max(), 721)
    model, at_points = np.asarray(fit(list(dense))) * NM, np.asarray(fit(list(eps))) * NM
    fig, (top, bottom) = _figure(nrows=2, layout="constrained", gridspec_kw={"height_ratios": [3, 1]}, sharex=True)
    for k, (name, colour) in enumerate(zip(("a_x", "a_y", "a_z"), ("C0", "C1", "C2"))):
        top.plot(eps, accel[:, k], "o", ms=3, color=colour, label=f"{name} traced")
        top.plot(dense, model[:, k], "-", lw=1, color=colour, label=f"{name} Fourier order {fit.order}")
        bottom.plot(eps, accel[:, k] - at_points[:, k], ".-", ms=3, lw=0.8, color=colour, label=name)
    top.set_ylabel("acceleration at 1 AU [nm/s$^2$]")
    top.legend(ncol=3, fontsize="small")
    top.set_title(_title(table, f"EPS sweep (perturbation {fit.perturb_deg:g} deg)"))
    bottom.set_xlabel("EPS angle [deg]")
    bottom.set_ylabel("residual [nm/s$^2$]")
    bottom.axhline(0.0, color="0.5", lw=0.5)
    bottom.set_xlim(eps.min(), eps.max())
    return fig, fit


PARTS = ("reflection", "thermal", "emitters")


def table_parts(table) -> dict:
    """A table's accelerations by part (m/s^2, rows x 3): ``total``, ``reflection`` (the total less the other parts) and
    each of ``thermal`` and ``emitters`` the table has."""
    total = np.asarray(table.accel_mps2)
    parts = {"total": total}
    others = [name for name in PARTS[1:] if name in table.effects]
    if not others:
        raise ValueError("the table has no thermal or emitters parts: its model re-radiates nothing and emits nothing")
    rest = total.copy()
    for name in others:
        parts[name] = np.asarray(table.part(name)["accel_mps2"])
        rest = rest - parts[name]
    parts["reflection"] = rest
    return parts


def plot_parts(table):
    """The parts of an EPS or spin table's acceleration (nm/s^2) against its angle, one panel per axis: the total,
    reflected and absorbed sunlight, thermal re-radiation and the emitters. Returns (figure, {part: rows x 3})."""
    if table.kind not in ("eps", "spin"):
        raise ValueError(f"parts are drawn against EPS or the solar aspect angle, not for a '{table.kind}' table")
    parts = table_parts(table)
    angle = np.asarray(table.eps_deg if table.kind == "eps" else table.gamma_deg)
    fig, axes = _figure(nrows=3, layout="constrained", sharex=True)
    styles = {"total": ("k", "-", 1.6), "reflection": ("C0", "--", 1.0), "thermal": ("C3", "-", 1.0), "emitters": ("C2", ":", 1.2)}
    for k, a in enumerate(axes):
        for name, values in parts.items():
            colour, line, width = styles[name]
            a.plot(angle, values[:, k] * NM, line, color=colour, lw=width, label=name)
        a.set_ylabel(f"a_{'xyz'[k]} [nm/s$^2$]")
        a.axhline(0.0, color="0.6", lw=0.5)
    axes[0].legend(ncol=4, fontsize="small")
    axes[0].set_title(_title(table, "parts of the acceleration at 1 AU"))
    axes[-1].set_xlabel("EPS angle [deg]" if table.kind == "eps" else "solar aspect angle [deg]")
    axes[-1].set_xlim(angle.min(), angle.max())
    return fig, parts


def plot_spin(table):
    """A spin table: spin-averaged force (uN) and torque (uN m) in the sun-spin-axis frame vs solar aspect angle."""
    gamma = np.asarray(table.gamma_deg)
    force, torque = np.asarray(table.force_N) * MICRO, np.asarray(table.torque_Nm) * MICRO
    fig, (top, bottom) = _figure(nrows=2, layout="constrained", sharex=True)
    for k, name in enumerate(("x_s", "y_s", "z_s")):
        top.plot(gamma, force[:, k], label=f"F {name}")
        bottom.plot(gamma, torque[:, k], label=f"T {name}")
    top.set_ylabel("force at 1 AU [uN]")
    bottom.set_ylabel("torque at 1 AU [uN m]")
    bottom.set_xlabel("solar aspect angle gamma [deg]")
    bottom.set_xlim(0, 180)
    top.legend()
    bottom.legend()
    top.set_title("Spin-averaged SRP, sun-spin-axis frame (van der Ha & Lappas 2007, Eq. 4)")
    return fig, (top, bottom)


def plot_drift(tracks: Sequence[dict], labels: Optional[Sequence[str]] = None):
    """Spin-axis drift tracks in the style of van der Ha & Lappas Fig. 5: the spin axis projected on the plane normal
    to the ecliptic north pole (xi, eta, in degrees), one curve per track, and beside it the excursion from the
    starting axis over the days, integrated and from the approximate solution (Eq. 55). ``tracks`` are dicts of
    arrays with ``ecliptic`` (n x 3), ``day``, ``excursion_deg`` and ``analytic_excursion_deg``: what
    :func:`pixsrp.drift` returns, or :func:`read_drift` reads."""
    fig, (left, right) = _figure(ncols=2, layout="constrained", figsize=(12.0, 6.0))
    labels = list(labels) if labels is not None else [f"track {i + 1}" for i in range(len(tracks))]
    for i, (t, label) in enumerate(zip(tracks, labels)):
        e = np.asarray(t["ecliptic"])
        xi, eta = np.degrees(e[:, 0]), np.degrees(e[:, 1])
        colour = f"C{i}"
        left.plot(xi, eta, "-", color=colour, label=label)
        left.plot(xi[:1], eta[:1], "o", color=colour)
        right.plot(t["day"], t["excursion_deg"], "-", color=colour, label=f"{label}, integrated")
        right.plot(t["day"], t["analytic_excursion_deg"], "--", color=colour, label=f"{label}, Eq. (55)")
    left.set_aspect("equal", adjustable="datalim")
    left.set_xlabel("xi [deg] (towards the vernal equinox)")
    left.set_ylabel("eta [deg]")
    left.set_title("Spin axis projected on the ecliptic plane")
    left.legend(fontsize="small")
    right.set_xlabel("days")
    right.set_ylabel("excursion from the starting axis [deg]")
    right.legend(fontsize="small")
    right.set_title("Attitude excursion")
    return fig, (left, right)


def read_drift(path) -> dict:
    """A drift track (CSV) written by ``pixsrp drift -o``, as the dict :func:`plot_drift` takes."""
    data = np.genfromtxt(path, delimiter=",", names=True, comments="#")
    if data.dtype.names is None or "xi" not in data.dtype.names:
        raise ValueError(f"{path}: not a drift track (no xi column)")
    return {
        "day": data["day"],
        "ecliptic": np.column_stack([data["xi"], data["eta"], data["zeta"]]),
        "excursion_deg": data["excursion_deg"],
        "analytic_excursion_deg": data["analytic_excursion_deg"],
    }


_PLY_DTYPE = np.dtype(
    [("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("nx", "<f4"), ("ny", "<f4"), ("nz", "<f4"), ("bounce", "u1"),
     ("component", "<i4"), ("fx", "<f4"), ("fy", "<f4"), ("fz", "<f4")]
)


def read_hits(path) -> dict:
    """A hit point cloud (binary PLY, docs/tables.md) written by ``pixsrp force --hits``: points, normals, forces (n x 3),
    bounce and component (n)."""
    with open(path, "rb") as f:
        header = []
        while True:
            line = f.readline()
            if not line:
                raise ValueError(f"{path}: not a pixsrp hit cloud (no end_header)")
            header.append(line.decode("ascii", "replace").strip())
            if header[-1] == "end_header":
                break
        if header[0] != "ply" or "format binary_little_endian 1.0" not in header:
            raise ValueError(f"{path}: not a binary little-endian PLY file")
        count = next((int(h.split()[2]) for h in header if h.startswith("element vertex ")), None)
        if count is None:
            raise ValueError(f"{path}: no vertex element")
        data = np.frombuffer(f.read(), dtype=_PLY_DTYPE, count=count)
    return {
        "points_B": np.column_stack([data["x"], data["y"], data["z"]]).astype(float),
        "normals_B": np.column_stack([data["nx"], data["ny"], data["nz"]]).astype(float),
        "forces_N": np.column_stack([data["fx"], data["fy"], data["fz"]]).astype(float),
        "bounce": data["bounce"].astype(int),
        "component": data["component"].astype(int),
    }


def plot_hits(hits, max_points: int = 200_000, seed: int = 1):
    """The hit point cloud as a 3D scatter in B, coloured by the force of each hit (nN). ``hits`` is a
    :class:`pixsrp.ForceResult` traced with ``hits=True``, or the dict :func:`read_hits` returns. At most
    ``max_points`` hits are drawn (an even random choice); the colour range is that of all hits."""
    if isinstance(hits, _core.ForceResult):
        points, forces = np.asarray(hits.hit_points_B), np.asarray(hits.hit_forces_N)
    else:
        points, forces = np.asarray(hits["points_B"]), np.asarray(hits["forces_N"])
    if len(points) == 0:
        raise ValueError("the hit cloud is empty")
    magnitude = np.linalg.norm(forces, axis=1) * NM
    norm = Normalize(vmin=float(magnitude.min()), vmax=float(magnitude.max()))
    chosen = np.arange(len(points))
    if len(points) > max_points:
        chosen = np.sort(np.random.default_rng(seed).choice(len(points), max_points, replace=False))
    fig = plt.figure(figsize=FIGSIZE, layout="constrained")
    a = fig.add_subplot(projection="3d")
    p = points[chosen]
    cloud = a.scatter(p[:, 0], p[:, 1], p[:, 2], c=magnitude[chosen], norm=norm, cmap="inferno", s=1, depthshade=False)
    a.set_xlabel("x_B [m]")
    a.set_ylabel("y_B [m]")
    a.set_zlabel("z_B [m]")
    span = (p.max(axis=0) - p.min(axis=0)).max() / 2 or 1.0
    centre = (p.max(axis=0) + p.min(axis=0)) / 2
    for setter, c in zip((a.set_xlim, a.set_ylim, a.set_zlim), centre):
        setter(c - span, c + span)
    fig.colorbar(cloud, ax=a, shrink=0.7, label="|F| per hit [nN]")
    a.set_title(f"Hit point cloud: {len(points)} hits" + (f" ({len(chosen)} drawn)" if len(chosen) < len(points) else ""))
    return fig, cloud


def _title(table, what: str) -> str:
    model = os.path.basename(table.metadata.get("model_file", "") or "")
    pitch = table.metadata.get("pitch_m", "")
    return f"{what}: {model}, pitch {float(pitch) * 1e3:g} mm" if model and pitch else what


def plot_file(paths: Sequence[str], quantity: Optional[str] = None, order: Optional[int] = None, parts: bool = False):
    """Whatever the file(s) hold, as ``pixsrp-plot`` draws it: a figure. ``parts``: an EPS or spin table's parts."""
    first = paths[0]
    if parts:
        if len(paths) > 1 or first.endswith(".ply"):
            raise ValueError("--parts draws one EPS or spin table")
        return plot_parts(read_table(first))[0]
    if first.endswith(".ply"):
        return plot_hits(read_hits(first))[0]
    kind = _table_kind(first)
    if kind == "drift":
        return plot_drift([read_drift(p) for p in paths], [os.path.basename(p) for p in paths])[0]
    if len(paths) > 1:
        raise ValueError("only drift tracks are drawn several to a picture")
    if kind == "spin":
        return plot_spin(read_spin_table(first))[0]
    table = read_table(first)
    if table.kind == "latlon_grid":
        return plot_grid(table)[0] if quantity in (None, "all") else plot_latlon(table, quantity)[0]
    if table.kind == "eps":
        return plot_eps(table, order)[0]
    return plot_directions(table, quantity if quantity not in (None, "all") else "norm")[0]


def _table_kind(path: str) -> str:
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            for line in f:
                if not line.startswith("#"):
                    break
                if line.startswith("# table:"):
                    return line.split(":", 1)[1].strip()
    except OSError as e:
        raise ValueError(f"{path}: cannot read: {e.strerror}") from None
    raise ValueError(f"{path}: not a pixsrp table (no '# table:' line) or hit cloud (.ply)")


def main(argv: Optional[List[str]] = None) -> int:
    """``pixsrp-plot TABLE [TABLE ...] -o FILE.png``: grid maps, EPS curves with their fit, spin tables, drift tracks
    (several to a picture), or a hit cloud (.ply). Bad input: one line on stderr, exit status 2, no picture."""
    parser = argparse.ArgumentParser(prog="pixsrp-plot", description=main.__doc__)
    parser.add_argument("tables", nargs="+", metavar="TABLE")
    parser.add_argument("-o", "--output", required=True, help="picture to write (.png, .pdf, .svg)")
    parser.add_argument("--quantity", choices=["all", "norm", "ax", "ay", "az"], default=None,
                        help="grids: one map of this quantity instead of all four")
    parser.add_argument("--fourier-order", type=int, default=None, help="EPS tables: order of the fit drawn")
    parser.add_argument("--parts", action="store_true",
                        help="EPS and spin tables: the acceleration's parts (reflection, thermal, emitters) instead")
    parser.add_argument("--dpi", type=int, default=100)
    args = parser.parse_args(argv)
    plt.switch_backend("Agg")  # files only: no display needed
    try:
        fig = plot_file(args.tables, args.quantity, args.fourier_order, args.parts)
    except (ValueError, OSError) as e:
        print(f"pixsrp-plot: error: {e}", file=sys.stderr)
        return 2
    directory = os.path.dirname(os.path.abspath(args.output))
    if not os.path.isdir(directory):
        print(f"pixsrp-plot: error: cannot write '{args.output}': the directory does not exist", file=sys.stderr)
        return 2
    temp = f"{args.output}.tmp{os.getpid()}{os.path.splitext(args.output)[1]}"
    try:
        fig.savefig(temp, dpi=args.dpi)
        os.replace(temp, args.output)
    finally:
        if os.path.exists(temp):
            os.remove(temp)
        plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())
