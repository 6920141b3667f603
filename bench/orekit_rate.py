"""Force evaluations per second in an Orekit propagation: pixsrp's Java adapter, a Python one, and Orekit's own
box-and-array model, on the same run (docs/orekit.md, docs/speed.md).

    build-py/venv/bin/python bench/orekit_rate.py [DAYS]

A GPS-like orbit, yaw-steered, propagated with a fixed-step RK4 (60 s: 4 force evaluations a step, so every model is
evaluated the same number of times) for DAYS days (default 2), once per model, after a warm-up run:

- no SRP at all (what the rest of the propagation costs);
- pixsrp.orekit.TableRadiationSensitive (Java, org.pixsrp.orekit) over the bundled box-wing's 5 deg grid;
- the same table through a RadiationSensitive written in Python (JPype's @JImplements) calling pixsrp.Lookup, as a
  Python user might write it: every evaluation is a call from Java into Python;
- Orekit's BoxAndSolarArraySpacecraft (a convex box and a Sun-pointing array, no shadowing, no reflections).

Then the same with the state transition matrix and the global factor's partial (the Field<Gradient> path), for the
Java adapter and Orekit's box. It prints each model's evaluations per second of SRP alone (the propagation's time less
the no-SRP run's, over the evaluations), and of the whole propagation.
"""

import math
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import pixsrp
import pixsrp.orekit as po

days = float(sys.argv[1]) if len(sys.argv) > 1 else 2.0
root = Path(__file__).resolve().parent.parent
table_path = Path(tempfile.mkdtemp()) / "gnss_grid5.csv"
pixsrp.Model(root / "models" / "gnss_boxwing.yaml").grid(5, pitch="5cm").write(table_path)
lookup = pixsrp.Lookup(table_path)

po.start_jvm()
from jpype import JImplements, JOverride  # noqa: E402
from org.hipparchus.geometry.euclidean.threed import Vector3D  # noqa: E402
from org.hipparchus.ode.nonstiff import ClassicalRungeKuttaIntegrator  # noqa: E402
from org.orekit.bodies import OneAxisEllipsoid  # noqa: E402
from org.orekit.forces import BoxAndSolarArraySpacecraft  # noqa: E402
from org.orekit.forces.radiation import RadiationSensitive, SolarRadiationPressure  # noqa: E402
from org.orekit.frames import FramesFactory  # noqa: E402
from org.orekit.orbits import KeplerianOrbit, OrbitType, PositionAngleType  # noqa: E402
from org.orekit.propagation import SpacecraftState  # noqa: E402
from org.orekit.propagation.numerical import NumericalPropagator  # noqa: E402
from org.orekit.time import AbsoluteDate, TimeScalesFactory  # noqa: E402
from org.orekit.utils import Constants, ParameterDriver  # noqa: E402

gcrf = FramesFactory.getGCRF()
date0 = AbsoluteDate(2026, 6, 1, 0, 0, 0.0, TimeScalesFactory.getTAI())
earth = OneAxisEllipsoid(Constants.WGS84_EARTH_EQUATORIAL_RADIUS, 0.0, gcrf)
sun = po.low_precision_sun(gcrf)
attitude = po.yaw_steering(gcrf, earth, sun)
orbit = KeplerianOrbit(26_560e3, 0.005, math.radians(55.0), 0.4, 1.6, 0.2, PositionAngleType.MEAN, gcrf, date0,
                       Constants.WGS84_EARTH_MU)
step_s = 60.0
evaluations = 4 * int(round(days * 86400.0 / step_s))


@JImplements(RadiationSensitive)
class PythonTable:
    """A RadiationSensitive in Python over pixsrp.Lookup (double overload only)."""

    def __init__(self):
        self.drivers = [ParameterDriver(RadiationSensitive.GLOBAL_RADIATION_FACTOR, 1.0, 0.125, 0.0, math.inf)]
        self.pressure = lookup.flux_Wpm2 / 299_792_458.0

    @JOverride
    def getRadiationParametersDrivers(self):
        from java.util import ArrayList
        a = ArrayList()
        for d in self.drivers:
            a.add(d)
        return a

    @JOverride
    def radiationPressureAcceleration(self, state, flux, parameters):
        rotation = state.getAttitude().getRotation()
        s = rotation.applyTo(flux.negate())
        f = lookup.at_sun(np.array([s.getX(), s.getY(), s.getZ()]))["force_N"][0]
        k = parameters[0] * flux.getNorm() / self.pressure / state.getMass()
        return rotation.applyInverseTo(Vector3D(k * f[0], k * f[1], k * f[2]))


def box():
    return BoxAndSolarArraySpacecraft(1.8, 2.0, 2.4, sun, 23.0, Vector3D.PLUS_J, 2.2, 0.0, 0.8, 0.1)


def run(sensitive, stm=False):
    p = NumericalPropagator(ClassicalRungeKuttaIntegrator(step_s))
    p.setOrbitType(OrbitType.CARTESIAN)
    p.setAttitudeProvider(attitude)
    p.setInitialState(SpacecraftState(orbit, attitude.getAttitude(orbit, date0, gcrf), 1080.0))
    if sensitive is not None:
        model = SolarRadiationPressure(sun, earth, sensitive)
        for d in model.getParametersDrivers():
            d.setSelected(stm and d.getName() == RadiationSensitive.GLOBAL_RADIATION_FACTOR)
        p.addForceModel(model)
    if stm:
        p.setupMatricesComputation("stm", None, None)
    start = time.perf_counter()
    p.propagate(date0.shiftedBy(days * 86400.0))
    return time.perf_counter() - start


def measure(label, make, stm=False, repeat=3):
    run(make(), stm)  # warm-up: the JIT
    return label, min(run(make(), stm) for _ in range(repeat))


print(f"Orekit propagation, GPS-like orbit, yaw steering, RK4 {step_s:g} s, {days:g} days: {evaluations} SRP evaluations "
      f"per run (best of 3, after a warm-up); the box-wing's 5 deg grid")
for stm in (False, True):
    base = measure("no SRP", lambda: None, stm)
    rows = [measure("pixsrp Java adapter (TableRadiationSensitive)", lambda: po.TableRadiationSensitive(table_path), stm)]
    if not stm:
        rows.append(measure("pixsrp table through a Python RadiationSensitive", PythonTable, stm, repeat=1))
    rows.append(measure("Orekit BoxAndSolarArraySpacecraft", box, stm))
    print(f"\n{'with the STM and the global factor (Field<Gradient>)' if stm else 'plain (double)'}:")
    print(f"  {base[0]:<52} {base[1]:7.3f} s  {evaluations / base[1]:>10.0f} evaluations/s of the propagation")
    for label, seconds in rows:
        srp_s = max(seconds - base[1], 1e-9)
        print(f"  {label:<52} {seconds:7.3f} s  {evaluations / seconds:>10.0f} /s of the propagation, "
              f"{evaluations / srp_s:>10.0f} /s of SRP alone ({srp_s / evaluations * 1e6:.2f} us each)")
