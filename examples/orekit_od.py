"""Orbit determination in Orekit with a pixsrp table: estimate two optical coefficients through the table's partials.

    pip install .[orekit]      # a JDK and Maven on the machine (docs/orekit.md)
    python examples/orekit_od.py

The bundled GNSS box-wing is traced as a lat/lon grid with its partials. A GPS-like orbit (26 560 km, 55 deg) is
propagated in Orekit for two days with that table as its SRP model (pixsrp.orekit.TableRadiationSensitive), the
spacecraft yaw-steered (pixsrp.orekit.yaw_steering), the Sun analytical (no Orekit data is read).

"Observed" positions, every 20 minutes, come from a second table traced with two coefficients changed: the solar
cells' specular reflectance +25 % and the radiators' diffuse reflectance -30 %. Orekit's BatchLSEstimator then fits
the orbit (starting 20 m and 2 cm/s off) and the two coefficients, whose drivers the nominal table's partials give
their Gradient derivatives, and prints what it recovered against the truth.

PIXSRP_EXAMPLE_QUICK=1 makes it coarse and fast (one day, 10 cm pixels, 15 deg grid).
"""

import math
import os
import tempfile
import time
from pathlib import Path

import numpy as np

import pixsrp
import pixsrp.orekit as po

quick = os.environ.get("PIXSRP_EXAMPLE_QUICK") == "1"
models = Path(__file__).resolve().parent.parent / "models"
step_deg, pitch, days = (15, "10cm", 1.0) if quick else (5, "2cm", 2.0)

nominal = pixsrp.Model(models / "gnss_boxwing.yaml")
p0 = nominal.parameters
truth = {"cells.specular": 1.25 * p0["cells.specular"], "radiator.diffuse": 0.70 * p0["radiator.diffuse"]}
work = Path(tempfile.mkdtemp())
start = time.perf_counter()
nominal.grid(step_deg, pitch=pitch, partials=True).write(work / "nominal.csv")
nominal.with_parameters(truth).grid(step_deg, pitch=pitch).write(work / "truth.csv")
print(f"traced the nominal grid with partials and the true grid ({step_deg} deg, {pitch}) in {time.perf_counter() - start:.1f} s")

po.start_jvm()
from org.hipparchus.geometry.euclidean.threed import Vector3D  # noqa: E402
from org.hipparchus.linear import QRDecomposer  # noqa: E402
from org.hipparchus.optim.nonlinear.vector.leastsquares import GaussNewtonOptimizer  # noqa: E402
from org.orekit.bodies import OneAxisEllipsoid  # noqa: E402
from org.orekit.estimation.leastsquares import BatchLSEstimator  # noqa: E402
from org.orekit.estimation.measurements import ObservableSatellite, Position  # noqa: E402
from org.orekit.forces.radiation import SolarRadiationPressure  # noqa: E402
from org.orekit.frames import FramesFactory  # noqa: E402
from org.orekit.orbits import CartesianOrbit, KeplerianOrbit, OrbitType, PositionAngleType  # noqa: E402
from org.orekit.propagation import SpacecraftState  # noqa: E402
from org.orekit.propagation.conversion import DormandPrince853IntegratorBuilder, NumericalPropagatorBuilder  # noqa: E402
from org.orekit.propagation.numerical import NumericalPropagator  # noqa: E402
from org.hipparchus.ode.nonstiff import DormandPrince853Integrator  # noqa: E402
from org.orekit.time import AbsoluteDate, TimeScalesFactory  # noqa: E402
from org.orekit.utils import Constants, PVCoordinates  # noqa: E402

gcrf = FramesFactory.getGCRF()
date0 = AbsoluteDate(2026, 6, 1, 0, 0, 0.0, TimeScalesFactory.getTAI())
earth = OneAxisEllipsoid(Constants.WGS84_EARTH_EQUATORIAL_RADIUS, 0.0, gcrf)  # spherical: nadir is the centre
sun = po.low_precision_sun(gcrf)
attitude = po.yaw_steering(gcrf, earth, sun)
mu = Constants.WGS84_EARTH_MU
orbit = KeplerianOrbit(26_560e3, 0.005, math.radians(55.0), 0.4, 1.6, 0.2, PositionAngleType.MEAN, gcrf, date0, mu)


def srp(table, values=None):
    """Orekit's solar radiation pressure (with the Earth's shadow) over a pixsrp table, at pixsrp's solar constant."""
    sensitive = po.TableRadiationSensitive(table, nominal=p0 if values is None else values)
    return SolarRadiationPressure(Constants.IAU_2012_ASTRONOMICAL_UNIT, 1361.0 / 299_792_458.0, sun, earth, sensitive)


# The observations: positions of the true spacecraft every 20 minutes.
truth_propagator = NumericalPropagator(DormandPrince853Integrator(1e-3, 300.0, 1e-7, 1e-14))
truth_propagator.setOrbitType(OrbitType.CARTESIAN)
truth_propagator.setAttitudeProvider(attitude)
truth_propagator.setInitialState(SpacecraftState(orbit, attitude.getAttitude(orbit, date0, gcrf), nominal.mass_kg))
truth_propagator.addForceModel(srp(work / "truth.csv", values={}))
satellite = ObservableSatellite(0)
measurements = []
for k in range(int(days * 72) + 1):
    state = truth_propagator.propagate(date0.shiftedBy(1200.0 * k))
    measurements.append(Position(state.getDate(), state.getPosition(), 0.01, 1.0, satellite))

# The fit: the orbit from a guess 20 m and 2 cm/s off, and the two coefficients from their nominal values.
pv = orbit.getPVCoordinates()
guess = CartesianOrbit(PVCoordinates(pv.getPosition().add(Vector3D(12.0, -10.0, 12.0)), pv.getVelocity().add(Vector3D(0.0, 0.02, 0.0))),
                       gcrf, date0, mu)
builder = NumericalPropagatorBuilder(guess, DormandPrince853IntegratorBuilder(1e-3, 300.0, 1e-6), PositionAngleType.MEAN, 1.0,
                                     attitude)
builder.setMass(nominal.mass_kg)
builder.addForceModel(srp(work / "nominal.csv"))
for driver in builder.getPropagationParametersDrivers().getDrivers():
    driver.setSelected(driver.getName() in truth)
estimator = BatchLSEstimator(GaussNewtonOptimizer(QRDecomposer(1e-11), False), builder)
estimator.setParametersConvergenceThreshold(1e-3)
estimator.setMaxIterations(20)
estimator.setMaxEvaluations(25)
for m in measurements:
    estimator.addMeasurement(m)
start = time.perf_counter()
estimated = estimator.estimate()[0]
fit_s = time.perf_counter() - start
initial_error_m = estimated.getInitialState().getPosition().subtract(pv.getPosition()).getNorm()

residuals = []
for m in measurements:
    state = estimated.propagate(m.getDate())
    residuals.append(np.linalg.norm(np.array(state.getPosition().subtract(m.getPosition()).toArray())))
print(f"{len(measurements)} positions over {days:g} day(s); Orekit's batch least squares: {estimator.getIterationsCount()} iterations, "
      f"{fit_s:.1f} s, RMS position residual {math.sqrt(np.mean(np.square(residuals))) * 1e3:.2f} mm")
print(f"{'coefficient':<18} {'nominal':>10} {'truth':>12} {'estimated':>14} {'error':>10}")
recovered = {}
for driver in estimator.getPropagatorParametersDrivers(True).getDrivers():
    name = driver.getName()
    recovered[name] = driver.getValue()
    print(f"{name:<18} {p0[name]:>10.6f} {truth[name]:>12.6f} {recovered[name]:>14.8f} {recovered[name] - truth[name]:>10.2e}")
print(f"initial position error after the fit: {initial_error_m * 1e3:.2f} mm "
      f"(the guess was {guess.getPVCoordinates().getPosition().subtract(pv.getPosition()).getNorm():.1f} m off)")
# Recovered to within 1 % of the change: what is left is the fit's propagation error (1e-6 m tolerance against the
# truth's 1e-7), at the mm level over a day, which the weakly seen radiator coefficient feels most.
assert all(abs(recovered[n] - truth[n]) < 1e-2 * abs(truth[n] - p0[n]) for n in truth), recovered
