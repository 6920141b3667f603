"""pixsrp tables in Orekit (pixsrp.orekit, java/): the adapter against pixsrp::eval, Orekit's own sphere model, pixsrp's
own propagation example, and its state transition matrix (docs/orekit.md). Offline: GCRF, TAI and analytical Suns,
no Orekit data. Skipped, with the reason, without orekit-jpype or the adapter's jar (no JDK or Maven at install)."""

import math
import sys
from pathlib import Path

import numpy as np
import pytest

import pixsrp

orekit_jpype = pytest.importorskip("orekit_jpype", reason="orekit-jpype is not installed (pip install .[orekit])")
import pixsrp.orekit as po  # noqa: E402

try:
    po.jar_path()
except FileNotFoundError as e:  # pragma: no cover - depends on the machine
    pytest.skip(str(e), allow_module_level=True)

ROOT = Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT / "examples"))
import orbit_loop  # noqa: E402  (pixsrp's own propagation example)

po.start_jvm()
from org.hipparchus.geometry.euclidean.threed import Rotation, Vector3D  # noqa: E402
from org.hipparchus.ode.nonstiff import ClassicalRungeKuttaIntegrator, DormandPrince853Integrator  # noqa: E402
from org.orekit.attitudes import NadirPointing, YawSteering  # noqa: E402
from org.orekit.bodies import OneAxisEllipsoid  # noqa: E402
from org.orekit.forces.radiation import (CylindricallyShadowedLightFluxModel, IsotropicRadiationSingleCoefficient,  # noqa: E402
                                         RadiationPressureModel, SolarRadiationPressure)
from org.orekit.frames import FramesFactory  # noqa: E402
from org.orekit.orbits import CartesianOrbit, KeplerianOrbit, OrbitType, PositionAngleType  # noqa: E402
from org.orekit.propagation import SpacecraftState  # noqa: E402
from org.orekit.propagation.numerical import NumericalPropagator  # noqa: E402
from org.orekit.time import AbsoluteDate, TimeScalesFactory  # noqa: E402
from org.orekit.utils import PVCoordinates  # noqa: E402
from org.pixsrp.orekit import FixedSun  # noqa: E402

GCRF = FramesFactory.getGCRF()
DATE0 = AbsoluteDate(2026, 3, 20, 0, 0, 0.0, TimeScalesFactory.getTAI())
EARTH = OneAxisEllipsoid(6378137.0, 0.0, GCRF)  # a sphere: nadir is the centre, as pixsrp's examples take it
C = 299_792_458.0
AU = 149_597_870_700.0
MODELS = ROOT / "models"


def vec(v):
    return np.array([v.getX(), v.getY(), v.getZ()])


@pytest.fixture(scope="module")
def boxwing_grid(tmp_path_factory):
    """The bundled box-wing's grid with its partials (coarse: the tests compare models over one table)."""
    path = tmp_path_factory.mktemp("orekit") / "boxwing15.csv"
    pixsrp.Model(MODELS / "gnss_boxwing.yaml").grid(15, pitch="5cm", partials=True).write(path)
    return path


# --- The Java reader and interpolation against pixsrp::eval (the C++ library, through pixsrp.Lookup) ---

def test_java_table_interpolates_as_pixsrp_eval(boxwing_grid):
    lookup = pixsrp.Lookup(boxwing_grid)
    table = po.load_table(boxwing_grid)
    assert list(table.parameters()) == lookup.parameters
    rng = np.random.default_rng(7)
    suns = list(rng.normal(size=(300, 3)))
    # The poles, lon +-180 from both sides, nodes and cell edges.
    suns += [np.array(s, float) for s in ([0, 0, 1], [0, 0, -1], [0, 0, 3.5], [-1, 1e-17, 0.3], [-1, -1e-17, 0.3], [-1, 0, 0],
                                          [1, 0, 0], [0.2, 0, 1e-9], [1, 1, 1], [1e-300, 1e-300, 2e-300], [3e300, -1e300, 1e300])]
    worst = 0.0
    for s in suns:
        distance_m, mass_kg = 0.7 * AU, 950.0
        j = table.atSun(s.tolist(), distance_m, mass_kg)
        c = lookup.at_sun(s, distance_m=distance_m, mass_kg=mass_kg, partials=True)
        for got, want in ((j.forceN(), c["force_N"][0]), (j.accelMps2(), c["accel_mps2"][0]), (j.torqueNm(), c["torque_Nm"][0])):
            worst = max(worst, np.max(np.abs(np.array(list(got)) - want)) / np.max(np.abs(want)))
        for i, name in enumerate(lookup.parameters):
            d = table.partialAtSun(s.tolist(), i, distance_m, mass_kg)
            want = c["partials"][name]["force_N"][0]
            worst = max(worst, np.max(np.abs(np.array(list(d.forceN())) - want)) / max(np.max(np.abs(want)), 1e-300))
    assert worst < 1e-12, worst


def test_java_eps_table_interpolates_as_pixsrp_eval(tmp_path):
    path = tmp_path / "eps10.csv"
    pixsrp.Model(MODELS / "gnss_boxwing.yaml").eps(10, pitch="5cm").write(path)
    lookup, table = pixsrp.Lookup(path), po.load_table(path)
    for e in [0.0, 180.0, 10.0, 47.25, 93.0001, 179.99] + list(np.random.default_rng(3).uniform(0, 180, 50)):
        j = table.atEps(float(e), AU, 0.0)
        c = lookup.at_eps(e)
        want = c["force_N"][0]
        assert np.max(np.abs(np.array(list(j.forceN())) - want)) <= 1e-12 * np.max(np.abs(want))
    with pytest.raises(Exception, match="outside the table"):
        table.atEps(181.0, AU, 0.0)


# --- Conventions: B is Orekit's spacecraft frame; yaw steering puts the Sun in B's X-Z half-plane, x >= 0 ---

def test_yaw_steering_puts_the_sun_in_the_xz_half_plane():
    sun = po.low_precision_sun(GCRF)
    law = po.yaw_steering(GCRF, EARTH, sun)
    bare = YawSteering(GCRF, NadirPointing(GCRF, EARTH), sun, Vector3D.PLUS_I)
    orbit = KeplerianOrbit(26_560e3, 0.01, math.radians(55), 0.3, 1.1, 0.0, PositionAngleType.MEAN, GCRF, DATE0, 3.986004418e14)
    worst_y, fixed = 0.0, 0.0
    for k in range(96):  # two orbits
        date = DATE0.shiftedBy(900.0 * k)
        o = orbit.shiftedBy(900.0 * k)
        attitude = law.getAttitude(o, date, GCRF)
        sun_B = vec(attitude.getRotation().applyTo(sun.getPosition(date, GCRF).subtract(o.getPosition())))
        sun_B /= np.linalg.norm(sun_B)
        worst_y = max(worst_y, abs(sun_B[1]))
        assert sun_B[0] >= 0.0
        z_B = vec(attitude.getRotation().applyTo(o.getPosition().negate().normalize()))
        assert np.allclose(z_B, [0, 0, 1], atol=1e-12)  # +Z to the Earth's centre
        # What the propagator asks for is the full attitude (Orekit's bare YawSteering gives the unsteered one).
        rotation = law.getAttitudeRotation(o, date, GCRF)
        assert Rotation.distance(rotation, attitude.getRotation()) < 1e-12
        fixed = max(fixed, Rotation.distance(bare.getAttitudeRotation(o, date, GCRF), bare.getAttitude(o, date, GCRF).getRotation()))
    assert worst_y < 1e-12
    print(f"bare YawSteering.getAttitudeRotation is off its getAttitude by up to {math.degrees(fixed):.1f} deg here")


# --- A sphere's table against Orekit's own isotropic model ---

SPHERE = """name: LAGEOS-like sphere
units: m
mass: 406.965
center_of_mass: [0, 0, 0]
materials:
  shell: {specular: 0.1, diffuse: 0.2}
components:
  - name: ball
    sphere: {center: [0, 0, 0], radius: 0.3}
    material: shell
"""


def propagator(orbit, attitude, mass_kg, force_models, integrator=None):
    p = NumericalPropagator(integrator or DormandPrince853Integrator(1e-3, 300.0, 1e-7, 1e-13))
    p.setOrbitType(OrbitType.CARTESIAN)
    p.setAttitudeProvider(attitude)
    p.setInitialState(SpacecraftState(orbit, attitude.getAttitude(orbit, orbit.getDate(), GCRF), mass_kg))
    for f in force_models:
        p.addForceModel(f)
    return p


def test_sphere_table_matches_isotropic_model_over_6_hours(tmp_path):
    # A LAGEOS-like sphere: r 0.3 m, 407 kg, rho_s 0.1, rho_d 0.2, so Cr = 1 + 4/9 rho_d and the area pi r^2
    # (docs/orekit.md derives it). Traced at 2 mm (the sphere's force to 1.5e-4) on a 4 deg grid (bilinear
    # interpolation of a turning vector: within 6e-4); the attitude nadir-pointing, so the Sun sweeps the table.
    model = pixsrp.Model.from_yaml(SPHERE, "sphere.yaml")
    grid = tmp_path / "sphere4.csv"
    model.grid(4, pitch="2mm").write(grid)
    r0, rho_d, mass = 0.3, 0.2, 406.965
    sun = po.low_precision_sun(GCRF)
    attitude = NadirPointing(GCRF, EARTH)
    orbit = KeplerianOrbit(12_270e3, 0.0045, math.radians(109.8), 0.5, 2.0, 0.3, PositionAngleType.MEAN, GCRF, DATE0,
                           3.986004418e14)
    end = DATE0.shiftedBy(6 * 3600.0)

    def run(sensitive):
        # The same flux for both: pixsrp's 1361 W/m^2 at 1 AU (Orekit's default is 4.56e-6 N/m^2).
        srp = SolarRadiationPressure(AU, 1361.0 / C, sun, EARTH, sensitive) if sensitive else None
        return vec(propagator(orbit, attitude, mass, [srp] if srp else []).propagate(end).getPosition())

    table_end = run(po.TableRadiationSensitive(grid))
    iso_end = run(IsotropicRadiationSingleCoefficient(math.pi * r0 ** 2, 1.0 + 4.0 / 9.0 * rho_d))
    kepler_end = run(None)
    shift = np.linalg.norm(iso_end - kepler_end)
    diff = np.linalg.norm(table_end - iso_end)
    print(f"sphere: SRP moves it {shift:.3f} m in 6 h; table vs isotropic {diff * 1e3:.3f} mm")
    assert shift > 0.2  # the test sees the SRP: 1 mm is 4e-3 of it
    assert diff < 1e-3


# --- The box-wing under yaw steering against pixsrp's own example, and the state transition path ---

def fixed_sun_setup(lookup):
    """orbit_loop's world in Orekit: its Sun fixed in direction (1e6 AU away, the flux scaled to the table's at 1 AU),
    no eclipse (the example has none), its orbit and mass."""
    far = 1e6 * AU
    sun = FixedSun(Vector3D(*(far * orbit_loop.SUN_I)), GCRF)
    flux = CylindricallyShadowedLightFluxModel(lookup.flux_Wpm2 / C * far * far, sun, 0.0)
    a, inc = orbit_loop.A_M, orbit_loop.INCLINATION_RAD
    v0 = math.sqrt(orbit_loop.MU_EARTH / a) * np.array([0.0, math.cos(inc), math.sin(inc)])
    orbit = CartesianOrbit(PVCoordinates(Vector3D(a, 0.0, 0.0), Vector3D(*v0)), GCRF, DATE0, orbit_loop.MU_EARTH)
    return sun, flux, orbit


def test_boxwing_day_matches_the_propagation_example(boxwing_grid):
    lookup = pixsrp.Lookup(boxwing_grid)
    expected = orbit_loop.srp_displacement(lookup, hours=24.0)
    sun, flux, orbit = fixed_sun_setup(lookup)
    attitude = po.yaw_steering(GCRF, EARTH, sun)
    end = DATE0.shiftedBy(86400.0)
    mass = pixsrp.Model(MODELS / "gnss_boxwing.yaml").mass_kg
    with_srp = propagator(orbit, attitude, mass, [RadiationPressureModel(flux, po.TableRadiationSensitive(lookup))]).propagate(end)
    without = propagator(orbit, attitude, mass, []).propagate(end)
    got = vec(with_srp.getPosition()) - vec(without.getPosition())
    rel = np.linalg.norm(got - expected) / np.linalg.norm(expected)
    print(f"box-wing: a day's SRP displacement {np.linalg.norm(expected):.2f} m; Orekit vs the example {rel:.2e}")
    assert rel < 1e-3


def stm_run(lookup, nominal, values=None, selected=()):
    """One RK4 propagation (the example's 60 s steps: finite differences of a fixed-step map are exact to rounding)
    over 12 hours, with drivers set to `values` and `selected` ones differentiated."""
    sun, flux, orbit = fixed_sun_setup(lookup)
    attitude = po.yaw_steering(GCRF, EARTH, sun)
    model = RadiationPressureModel(flux, po.TableRadiationSensitive(lookup, nominal=nominal))
    for d in model.getParametersDrivers():
        if values and d.getName() in values:
            d.setValue(float(values[d.getName()]))
        d.setSelected(d.getName() in selected)
    p = propagator(orbit, attitude, 1080.0, [model], ClassicalRungeKuttaIntegrator(60.0))
    harvester = p.setupMatricesComputation("stm", None, None) if selected else None
    end = p.propagate(DATE0.shiftedBy(12 * 3600.0))
    position = vec(end.getPosition())
    if not selected:
        return position
    jacobian = harvester.getParametersJacobian(end)
    names = [str(n) for n in harvester.getJacobiansColumnsNames()]
    columns = {}
    for k, n in enumerate(names):
        for d in model.getParametersDrivers():
            if n == str(d.getNamesSpanMap().getFirstSpan().getData()):
                columns[d.getName()] = np.array([jacobian.getEntry(i, k) for i in range(3)])
    return position, columns


def test_state_transition_partials(boxwing_grid):
    lookup = pixsrp.Lookup(boxwing_grid)
    nominal = pixsrp.Model(MODELS / "gnss_boxwing.yaml").parameters
    names = ["global radiation factor", "cells.specular", "radiator.diffuse"]
    _, columns = stm_run(lookup, nominal, selected=names)
    # SRP is linear in the global factor: d r / d k at k = 1 is the SRP displacement.
    without = stm_run(lookup, nominal, values={"global radiation factor": 0.0})
    displacement = stm_run(lookup, nominal) - without
    rel_k = np.linalg.norm(columns["global radiation factor"] - displacement) / np.linalg.norm(displacement)
    print(f"d r / d k against the SRP displacement ({np.linalg.norm(displacement):.1f} m): {rel_k:.2e}")
    assert rel_k < 1e-4  # what is left is the displacement's own effect on the geometry, second order
    # A material coefficient: against a central difference of two propagations.
    for name in names[1:]:
        h = 0.01
        fd = (stm_run(lookup, nominal, values={name: nominal[name] + h}) -
              stm_run(lookup, nominal, values={name: nominal[name] - h})) / (2 * h)
        rel = np.linalg.norm(columns[name] - fd) / np.linalg.norm(fd)
        print(f"d r / d {name}: |{np.linalg.norm(fd):.2f}| m, STM against the difference {rel:.2e}")
        assert rel < 1e-5  # rounding in the difference of two 26 000 km positions, and second order


def test_eps_table_needs_the_sun_in_the_xz_plane(tmp_path, boxwing_grid):
    path = tmp_path / "eps5.csv"
    pixsrp.Model(MODELS / "gnss_boxwing.yaml").eps(5, pitch="5cm").write(path)
    lookup = pixsrp.Lookup(path)
    sun, flux, orbit = fixed_sun_setup(lookup)
    end = DATE0.shiftedBy(6 * 3600.0)
    steered = propagator(orbit, po.yaw_steering(GCRF, EARTH, sun), 1080.0,
                         [RadiationPressureModel(flux, po.TableRadiationSensitive(path))]).propagate(end)
    assert np.isfinite(vec(steered.getPosition())).all()
    # Nadir pointing without the yaw: the Sun leaves the X-Z plane, and the table refuses to be read as yaw-steered.
    with pytest.raises(Exception, match="X-Z plane"):
        propagator(orbit, NadirPointing(GCRF, EARTH), 1080.0,
                   [RadiationPressureModel(flux, po.TableRadiationSensitive(path))]).propagate(end)


def test_bad_tables_are_refused_with_the_file_and_line(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("# table: latlon_grid\n# step_deg: 90\nlat_deg,lon_deg,sun_x,sun_y,sun_z,fx_N,fy_N,fz_N,ax_mps2,ay_mps2,az_mps2,"
                   "tx_Nm,ty_Nm,tz_Nm\n0,0,1,0,0,1,2,3,4,5,6,7,8,nan\n")
    with pytest.raises(Exception, match=r"bad.csv:4: tz_Nm 'nan' is not a finite number"):
        po.load_table(bad)
    tiny = tmp_path / "tiny.csv"
    pixsrp.Model(MODELS / "gnss_boxwing.yaml").grid(90, pitch="10cm").write(tiny)
    with pytest.raises(Exception, match="has no partials for 'nosuch.param'"):
        po.TableRadiationSensitive(tiny, nominal={"nosuch.param": 1.0})


def test_orekit_od_example(tmp_path):
    """examples/orekit_od.py: Orekit's batch least squares recovers the two changed coefficients through the partials."""
    import os
    import subprocess
    env = {**os.environ, "PIXSRP_EXAMPLE_QUICK": "1"}
    done = subprocess.run([sys.executable, str(ROOT / "examples" / "orekit_od.py")], capture_output=True, text=True, env=env,
                          cwd=tmp_path)
    assert done.returncode == 0, done.stdout + done.stderr
    rows = {l.split()[0]: [float(x) for x in l.split()[1:]] for l in done.stdout.splitlines()
            if l.split() and l.split()[0] in ("cells.specular", "radiator.diffuse")}
    assert set(rows) == {"cells.specular", "radiator.diffuse"}
    for name, (nominal, truth, estimated, _) in rows.items():
        assert abs(estimated - truth) < 1e-2 * abs(truth - nominal), name
