"""pixsrp: solar radiation pressure of spacecraft by pixel-array ray tracing (Ziebart 2004).

The C++ library under Python. Load a spacecraft file once, then trace one Sun direction or a sweep::

    import pixsrp
    model = pixsrp.Model("models/gnss_boxwing.yaml")
    r = model.force(sun=[0.3, -0.2, 0.9], pitch="5mm")
    r.force_N, r.accel_mps2, r.torque_Nm          # numpy arrays, at 1 AU
    grid = model.grid(step_deg=10, pitch="2cm")   # a Table of numpy columns
    grid.write("grid.spo", format="spad")

    lookup = pixsrp.Lookup("grid.csv")            # pixsrp::eval: load once, evaluate many
    lookup.at_sun(suns_B, distance_au=1.0)["accel_mps2"]

Conventions are the command line's (see docs/conventions.md): the body frame B, Sun vectors pointing to the Sun,
lat = asin(s_z), lon = atan2(s_y, s_x), force at 1 AU unless the flux says otherwise, torque about
the centre of mass. Pictures: :mod:`pixsrp.plot` (and the ``pixsrp-plot`` command).
"""

from __future__ import annotations

import math
import os
from typing import Optional, Sequence, Union

import numpy as np

from . import _core
from ._core import (  # noqa: F401  (re-exported)
    FourierModel,
    ForceResult,
    InputError,
    Table,
    TraceSettings,
    ecliptic_pole,
    from_ra_dec,
)

__version__ = _core.__version__

AU_m = 149597870700.0
DEFAULT_FLUX_Wpm2 = 1361.0
DEFAULT_SEED = 20040101

Length = Union[str, float]


def length_m(value: Length) -> float:
    """A length in metres from a number (metres) or a string as ``--pitch`` reads it: ``"2mm"``, ``"0.5cm"``,
    ``"3um"``, ``"0.01"``."""
    if isinstance(value, str):
        return _core.parse_length_m(value)
    v = float(value)
    if not (v > 0.0 and math.isfinite(v)):
        raise ValueError(f"{value!r} must be a positive length")
    return v


def settings(
    pitch: Length = "5mm",
    bounces: int = 3,
    diffuse_rays: int = 0,
    thermal_rays: int = 0,
    seed: int = DEFAULT_SEED,
    flux_Wpm2: float = DEFAULT_FLUX_Wpm2,
    threads: int = 0,
    uniform: bool = False,
    partials: bool = False,
) -> TraceSettings:
    """The tracing options of every command (``--pitch``, ``--bounces``, ...), with their defaults.

    ``threads`` is how the trace runs, not what it computes: the library takes it apart from the rest.
    ``partials=True`` carries the exact derivatives with respect to every optical parameter (``--partials``,
    docs/partials.md): not with diffuse or thermal rays."""
    if bounces < 0 or diffuse_rays < 0 or thermal_rays < 0 or threads < 0:
        raise ValueError("bounces, diffuse_rays, thermal_rays and threads must not be negative")
    if not (flux_Wpm2 > 0.0 and math.isfinite(flux_Wpm2)):
        raise ValueError("the flux must be a positive number")
    if partials and (diffuse_rays > 0 or thermal_rays > 0):
        raise ValueError("partials are not carried along diffuse or thermal rays: use diffuse_rays=0 and thermal_rays=0")
    s = TraceSettings()
    s.pitch_m = length_m(pitch)
    s.bounces = int(bounces)
    s.diffuse_rays = int(diffuse_rays)
    s.thermal_rays = int(thermal_rays)
    s.seed = int(seed)
    s.flux_Wpm2 = float(flux_Wpm2)
    s.threads = int(threads)
    s.adaptive = not uniform
    s.partials = bool(partials)
    return s


def _vectors(x, what: str) -> np.ndarray:
    a = np.ascontiguousarray(np.asarray(x, dtype=np.float64))
    if a.shape == (3,) or (a.ndim == 2 and a.shape[1] == 3):
        return a
    raise ValueError(f"{what} must be a 3-vector or an n x 3 array, not of shape {a.shape}")


def sun_from_latlon(lat_deg, lon_deg) -> np.ndarray:
    """Sun unit vector(s) in B from latitude and longitude [deg] (see docs/conventions.md), as the library computes them."""
    lat, lon = np.broadcast_arrays(np.asarray(lat_deg, float), np.asarray(lon_deg, float))
    out = np.array([_core.sun_from_latlon(a, b) for a, b in zip(lat.ravel(), lon.ravel())]).reshape(lat.shape + (3,))
    return out


def sun_from_eps(eps_deg, perturb_deg: float = 0.0) -> np.ndarray:
    """The Sun of a yaw-steered spacecraft at EPS angle(s) [deg], turned ``perturb_deg`` off the nominal plane (see docs/conventions.md)."""
    e = np.asarray(eps_deg, float)
    return np.array([_core.sun_from_eps(x, float(perturb_deg)) for x in e.ravel()]).reshape(e.shape + (3,))


def _earth_place(earth: str, date, north_B):
    """The Knocke Earth's days from its epoch and the north pole in B (the uniform Earth needs neither)."""
    if earth not in ("uniform", "knocke"):
        raise ValueError("earth must be 'uniform' or 'knocke'")
    if earth == "knocke" and (date is None or north_B is None):
        raise ValueError("the Knocke Earth needs date and north_B")
    days = _core.knocke_days(_core.unix_days(date)) if earth == "knocke" else 0.0
    return days, _vectors(north_B if north_B is not None else (0.0, 0.0, 1.0), "north_B")


class Model:
    """A spacecraft file (see docs/spacecraft-file.md), read, checked (errors refused; warnings too with ``strict``) and ready to trace.

    ``threads`` caps Embree's build threads (0: every core). Any number of Python threads may trace
    one Model at once (the GIL is released while tracing); each gets the result a lone call gets.
    """

    def __init__(self, path: Union[str, os.PathLike], threads: int = 0, strict: bool = False, *, _core_model=None):
        self._m = _core_model if _core_model is not None else _core.Model.load(os.fspath(path), threads, strict)

    @classmethod
    def from_yaml(cls, text: str, name: str = "<yaml>", base_dir: str = ".", threads: int = 0, strict: bool = False) -> "Model":
        """A model from spacecraft YAML held in memory; mesh paths are relative to ``base_dir``."""
        return cls(None, _core_model=_core.Model.parse(text, name, base_dir, threads, strict))

    name = property(lambda self: self._m.name)
    mass_kg = property(lambda self: self._m.mass_kg)
    center_of_mass_m = property(lambda self: self._m.center_of_mass_m)
    component_names = property(lambda self: self._m.component_names)
    parameters = property(lambda self: self._m.parameters,
                          doc="The optical parameters partials are taken with respect to: {'MATERIAL.PARAM': value}, in order")

    def with_parameters(self, values: dict, threads: int = 0) -> "Model":
        """The same model with optical parameters set ({'MATERIAL.PARAM': value}, as :attr:`parameters` names them): a
        material's specular or diffuse changed with the other held fixed. For fitting and finite differences; the values
        are not range-checked (a fit may step outside [0, 1])."""
        return Model(None, _core_model=self._m.with_parameters({str(k): float(v) for k, v in values.items()}, threads))

    def force(
        self,
        sun: Optional[Sequence[float]] = None,
        *,
        latlon: Optional[Sequence[float]] = None,
        eps: Optional[float] = None,
        perturb_deg: float = 0.0,
        hits: bool = False,
        **options,
    ) -> ForceResult:
        """One Sun direction, as ``pixsrp force``: give exactly one of ``sun`` (X,Y,Z in B), ``latlon`` ([deg]) and
        ``eps`` ([deg], arrays set for the nominal Sun, the body turned by ``perturb_deg``). ``options`` are those of
        :func:`settings`. ``hits=True`` keeps the hit point cloud (``hit_points_B``, ``hit_forces_N``, ...)."""
        if sum(x is not None for x in (sun, latlon, eps)) != 1:
            raise ValueError("give exactly one of sun, latlon and eps")
        if perturb_deg and eps is None:
            raise ValueError("perturb_deg goes with eps")
        if sun is not None:
            s = articulation = _core.direction_from_sun(_vectors(sun, "sun"))
        elif latlon is not None:
            lat, lon = (float(v) for v in latlon)
            s = articulation = _core.direction_from_latlon(lat, lon)
        else:
            if not 0.0 <= eps <= 180.0:
                raise ValueError("the EPS angle must lie in [0, 180] deg")
            articulation, s = _core.sun_from_eps(eps, 0.0), _core.sun_from_eps(eps, perturb_deg)
        return self._m.force(s, articulation, settings(**options), hits)

    def erp(self, altitude_km: float, sun, *, earth: str = "uniform", albedo: float = 0.3, ir_exitance_Wpm2: float = 239.0,
            date: Optional[str] = None, north_B=None, solar_Wpm2: float = DEFAULT_FLUX_Wpm2, cap_rings: int = 7, cap_azimuths: int = 8,
            **options) -> dict:
        """Earth radiation pressure at one nadir-pointing geometry, as ``pixsrp erp --sun``: the Earth at +Z_B, ``sun`` the
        Sun in B. ``earth="knocke"`` needs ``date`` (ISO, UTC: the season) and ``north_B`` (the Earth's axis in B: the
        latitudes). Returns ``force_N``, ``accel_mps2``, ``torque_Nm``, ``parts`` (``albedo``, ``ir``), ``directions`` and
        ``estimated_error_N`` (docs/earth-radiation.md)."""
        days, north = _earth_place(earth, date, north_B)
        return self._m.erp(float(altitude_km) * 1e3, _vectors(sun, "sun"), earth, float(albedo), float(ir_exitance_Wpm2), days, north,
                           float(solar_Wpm2), int(cap_rings), int(cap_azimuths), settings(**options))

    def erp_response(self, path, min_altitude_km: float, *, rings: int = 15, azimuths: int = 48, array_step_deg: float = 10.0,
                     edge_on_step_deg: float = 2.0, cap_rings: int = 7, cap_azimuths: int = 8, **options) -> int:
        """Writes the response table :class:`ErpLookup` evaluates at any geometry from ``min_altitude_km`` up, as
        ``pixsrp erp --response``; returns its entry count."""
        return self._m.erp_response(os.fspath(path), float(min_altitude_km) * 1e3, int(rings), int(azimuths), float(array_step_deg),
                                    float(edge_on_step_deg), int(cap_rings), int(cap_azimuths), settings(**options))

    def grid(self, step_deg: float = 2.5, *, checkpoint=None, resume: bool = False, **options) -> Table:
        """Lat/lon grid as ``pixsrp grid``: lon -180..180 (outer), lat -90..90 (inner), both ends included."""
        return self._m.sweep("grid", float(step_deg), 0.0, None, None, settings(**options), _path(checkpoint), resume)

    def eps(self, step_deg: float = 1.0, perturb_deg: float = 0.0, *, checkpoint=None, resume: bool = False, **options) -> Table:
        """EPS sweep 0..180 deg as ``pixsrp eps``; :func:`fit_fourier` gives the fit it writes beside its table."""
        return self._m.sweep("eps", float(step_deg), float(perturb_deg), None, None, settings(**options), _path(checkpoint), resume)

    def dirs(self, sun=None, *, latlon=None, checkpoint=None, resume: bool = False, **options) -> Table:
        """Any list of directions as ``pixsrp dirs``: ``sun`` (n x 3, normalised) or ``latlon`` (n x 2, [deg])."""
        if (sun is None) == (latlon is None):
            raise ValueError("give one of sun and latlon")
        suns = None if sun is None else _vectors(sun, "sun").reshape(-1, 3)
        ll = None if latlon is None else np.ascontiguousarray(np.asarray(latlon, float).reshape(-1, 2))
        return self._m.sweep("dirs", 0.0, 0.0, suns, ll, settings(**options), _path(checkpoint), resume)

    def spin(
        self, axis=(0.0, 0.0, 1.0), phases: int = 72, gamma_step_deg: float = 1.0, *, checkpoint=None, resume: bool = False, **options
    ) -> SpinTable:
        """Spin-averaged force and torque vs solar aspect angle, as ``pixsrp spin`` (van der Ha & Lappas 2007)."""
        if phases < 1:
            raise ValueError("at least one spin phase is needed")
        return self._m.spin(_vectors(axis, "axis"), int(phases), float(gamma_step_deg), settings(**options), _path(checkpoint), resume)


# A spin table is a Table of kind "spin" (gamma_deg, force_N, torque_Nm ... columns), traced or
# read back; the old names stay for code that uses them.
SpinTable = Table
SpinTableFile = Table


def _path(p):
    return None if p is None else os.fspath(p)


def read_table(path) -> Table:
    """A table (CSV) written by ``pixsrp grid``, ``eps`` or ``dirs``."""
    return _core.read_table(os.fspath(path))


def read_spin_table(path) -> SpinTableFile:
    """A spin table (CSV) written by ``pixsrp spin``."""
    return _core.read_spin_table(os.fspath(path))


def fit_fourier(table: Table, order: Optional[int] = None) -> FourierModel:
    """Least-squares Fourier series of an EPS table's acceleration (order 8 by default, or what the sweep supports)."""
    return _core.fit_fourier(table, order)


def write_table(table: Table, path, format: str = "csv", system_name: Optional[str] = None):
    """Writes a table as ``pixsrp grid -o PATH --format FORMAT`` would: csv, spad, basilisk or surfer (three files)."""
    path = os.fspath(path)
    if format == "csv":
        return table.write_csv(path)
    if format == "spad":
        return table.write_spad(path, system_name or "pixsrp")
    if format == "basilisk":
        return table.write_basilisk(path)
    if format == "surfer":
        return table.write_surfer(path)
    raise ValueError(f"unknown table format {format!r} (csv, spad, basilisk or surfer)")


Table.write = write_table  # table.write(path, format=...)


def _stats(r: ForceResult) -> dict:
    """The trace's figures, as ``pixsrp force --json`` prints them beside the force."""
    return {
        "pixels": r.pixels,
        "primary_rays": r.primary_rays,
        "samples": r.samples,
        "rays": r.rays,
        "adaptive": r.adaptive,
        "hits_per_bounce": r.hits_per_bounce,
        "intercepted_area_m2": r.intercepted_area_m2,
        "power_W": {"incident": r.incident_power_W, "absorbed": r.absorbed_power_W, "escaped": r.escaped_power_W,
                    "untraced": r.untraced_power_W},
        "seconds": r.seconds,
    }


ForceResult.stats = property(_stats)


class Lookup:
    """A grid (CSV or SPAD), EPS table or Fourier model loaded once, evaluated as an orbit-determination code does
    (``pixsrp::eval``): bilinear on grids, linear in EPS, forces scaled by (AU/r)^2, thread-safe and vectorised."""

    def __init__(self, path, flux_Wpm2: float = 0.0):
        """``flux_Wpm2``: the irradiance at 1 AU your force model assumes; a SPAD file's area vectors become forces at it
        (0: 1361 W/m^2), a pixsrp table's forces are scaled to it from the flux they were traced at (0: as traced)."""
        self.path = os.fspath(path)
        self._l = _core.Lookup.load(self.path, float(flux_Wpm2))

    kind = property(lambda self: self._l.kind)
    flux_Wpm2 = property(lambda self: self._l.flux_Wpm2, doc="The irradiance at 1 AU the forces are for [W/m^2]")
    mass_kg = property(lambda self: self._l.mass_kg, doc="The table's own mass [kg], 0 if it has none (SPAD)")
    parameters = property(lambda self: self._l.parameters,
                          doc="The optical parameters of the table's partials (TABLE.partials.csv beside it), [] without")

    @staticmethod
    def _distance(distance_m, distance_au):
        if distance_m is not None and distance_au is not None:
            raise ValueError("give distance_m or distance_au, not both")
        d = np.asarray(distance_m if distance_m is not None else (1.0 if distance_au is None else distance_au) * AU_m, float)
        if np.any(~(d > 0.0)):
            raise ValueError("the Sun distance must be positive")
        return np.ascontiguousarray(d.reshape(-1))

    def at_sun(self, sun_B, distance_m=None, distance_au=None, mass_kg: float = 0.0, partials: bool = False) -> dict:
        """Sun direction(s) in B (3 or n x 3, any length): ``{"accel_mps2", "force_N", "torque_Nm"}`` arrays, n x 3, and
        for a table with thermal or emitters parts ``"parts": {"thermal": {...}, "emitters": {...}}`` of the same arrays.
        ``partials=True`` (a table traced with partials) adds ``"partials": {"MATERIAL.PARAM": {...}}`` of the same
        arrays, ``"jacobian_mps2"`` (n x 3 x parameters) and ``"parameters"``, interpolated as the value is."""
        if mass_kg < 0.0:
            raise ValueError("the mass must be positive")
        return self._l.at_sun(_vectors(sun_B, "sun_B"), self._distance(distance_m, distance_au), float(mass_kg), bool(partials))

    def at_eps(self, eps_deg, distance_m=None, distance_au=None, mass_kg: float = 0.0, partials: bool = False) -> dict:
        """EPS angle(s) [deg] of an EPS table or Fourier model: the same arrays as :meth:`at_sun`."""
        e = np.ascontiguousarray(np.asarray(eps_deg, float).reshape(-1))
        return self._l.at_eps(e, self._distance(distance_m, distance_au), float(mass_kg), bool(partials))


class ErpLookup:
    """An Earth radiation response table (``pixsrp erp --response``) loaded once and evaluated as an orbit-determination code
    does (``pixsrp::eval``'s ErpLookup): the cap's nodes of the direct trace, the response interpolated there; vectorised."""

    def __init__(self, path):
        self._l = _core.ErpLookup.load(os.fspath(path))

    min_altitude_km = property(lambda self: self._l.min_altitude_m / 1e3, doc="The lowest altitude the table serves [km]")
    mass_kg = property(lambda self: self._l.mass_kg)

    def at_body(self, sun_B, altitude_km, *, earth: str = "uniform", albedo: float = 0.3, ir_exitance_Wpm2: float = 239.0,
                date: Optional[str] = None, north_B=None, solar_Wpm2: float = DEFAULT_FLUX_Wpm2, mass_kg: float = 0.0) -> dict:
        """Sun direction(s) in B (3 or n x 3) and altitude(s) [km] of a nadir-pointing spacecraft: ``{"accel_mps2",
        "force_N", "torque_Nm", "parts": {"albedo": ..., "ir": ...}}`` of n x 3 arrays. ``earth="knocke"`` needs ``date``
        and ``north_B`` (one vector, or one per Sun)."""
        days, north = _earth_place(earth, date, north_B)
        h = np.ascontiguousarray(np.asarray(altitude_km, float).reshape(-1) * 1e3)
        return self._l.at_body(_vectors(sun_B, "sun_B"), h, earth, float(albedo), float(ir_exitance_Wpm2), days, north, float(solar_Wpm2),
                               float(mass_kg))

    def at_state(self, position_m, sun_position_m, *, yaw_deg=0.0, date: str = "2000-01-01T12:00", earth: str = "uniform",
                 albedo: float = 0.3, ir_exitance_Wpm2: float = 239.0, mass_kg: float = 0.0) -> dict:
        """From positions [m] of the spacecraft and the Sun in an Earth-centred inertial frame whose Z is the Earth's axis
        (n x 3, or one Sun for all), the yaw [deg] about +Z_B from yaw steering, and the date (ISO, UTC; one for all)."""
        if earth not in ("uniform", "knocke"):
            raise ValueError("earth must be 'uniform' or 'knocke'")
        r = _vectors(position_m, "position_m")
        yaw = np.ascontiguousarray(np.radians(np.asarray(yaw_deg, float).reshape(-1)))
        days = np.ascontiguousarray(np.full(1, _core.unix_days(date)))
        return self._l.at_state(r, _vectors(sun_position_m, "sun_position_m"), yaw, days, earth, float(mass_kg), float(albedo),
                                float(ir_exitance_Wpm2))


def drift(spin_table, inertia_kgm2: float, spin_rpm: float, axis_radec=None, ecliptic_pole_north: Optional[bool] = None,
          start_day: float = 0.0, days: float = 365.25, distance_au: float = 1.0, step_day: float = 0.05,
          output_step_day: float = 1.0) -> dict:
    """Spin-axis drift under a spin table's torque, as ``pixsrp drift``: the track as arrays and the summary figures."""
    table = spin_table if isinstance(spin_table, Table) else read_spin_table(spin_table)
    if (axis_radec is None) == (ecliptic_pole_north is None):
        raise ValueError("give one of axis_radec and ecliptic_pole_north")
    axis = ecliptic_pole(ecliptic_pole_north) if axis_radec is None else from_ra_dec(*axis_radec)
    return _core.integrate_drift(table, inertia_kgm2, spin_rpm, np.ascontiguousarray(axis), start_day, days, distance_au, step_day,
                                 output_step_day)


def spin_rate(spin_table, inertia_kgm2: float, spin_rpm: float, days: float, sun_angle_deg: float, eccentricity: float = 0.01674,
              aphelion_day: float = 0.0, output_step_day: float = 1.0) -> dict:
    """Spin-rate change under a spin table's torque about the axis at a fixed sun angle, as ``pixsrp spinrate``."""
    table = spin_table if isinstance(spin_table, Table) else read_spin_table(spin_table)
    return _core.integrate_spin_rate(table, inertia_kgm2, spin_rpm, days, sun_angle_deg, eccentricity, aphelion_day, output_step_day)


__all__ = [
    "AU_m", "ErpLookup", "FourierModel", "ForceResult", "InputError", "Lookup", "Model", "SpinTable", "SpinTableFile", "Table",
    "TraceSettings", "drift", "fit_fourier", "length_m", "read_spin_table", "read_table", "settings", "spin_rate",
    "sun_from_eps", "sun_from_latlon", "write_table",
]
