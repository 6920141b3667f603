"""pixsrp tables in Orekit: a ``RadiationSensitive`` over a grid or EPS table, with its partials (docs/orekit.md).

    pip install .[orekit]          # orekit-jpype from PyPI; a JDK (11 or later) on the machine

    import pixsrp.orekit as po
    po.start_jvm()                 # orekit-jpype's JVM, with pixsrp's jar on its class path
    from org.orekit.forces.radiation import SolarRadiationPressure
    srp = SolarRadiationPressure(sun, earth, po.TableRadiationSensitive("gnss_grid.csv"))

The force model is the Java class ``org.pixsrp.orekit.TableRadiationSensitive`` (java/), which this module builds
for you: Orekit calls it from Java, both in its double and in its ``Field`` (``Gradient``) overloads, so a
propagation or an orbit determination never calls back into Python for a force (such a call costs ~100 us).

Conventions (tested in python/tests/orekit):

- The table's body frame B is Orekit's spacecraft frame: the Sun direction is the opposite of Orekit's flux
  vector, taken into B by the state's attitude, and the acceleration is taken back by it.
- The force is the table's (1 AU, the irradiance it was traced at) times Orekit's flux magnitude over the table's
  pressure flux_Wpm2 / c, so Orekit's solar constant, Sun distance and eclipse apply; it is divided by the state's
  mass, not the table's.
- For pixsrp's yaw steering (+Z to the Earth, the Sun in the X-Z half-plane with x >= 0, +Y along the array axis)
  use :func:`yaw_steering`: Orekit's ``YawSteering`` over ``NadirPointing`` with phasing axis +X, with the rotation
  the propagator asks for mended (Orekit 13.1 gives the nadir-pointing one).
- Drivers: ``GLOBAL_RADIATION_FACTOR``, then one per ``MATERIAL.PARAM`` of the table's partials.

No Orekit data is needed: :func:`low_precision_sun` is an analytical Sun (``ExtendedPositionProvider``); with GCRF
and TAI (or TT) nothing is read from disk. Orekit's ``CelestialBodyFactory.getSun()`` works too once an orekit-data
set is loaded.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Mapping, Optional, Union

_JAR_NAME = "pixsrp-orekit.jar"


def jar_path() -> Path:
    """The adapter's jar: ``$PIXSRP_OREKIT_JAR``, else the one installed with this package."""
    env = os.environ.get("PIXSRP_OREKIT_JAR")
    if env:
        p = Path(env)
        if not p.is_file():
            raise FileNotFoundError(f"PIXSRP_OREKIT_JAR is {env}, which is not a file")
        return p
    p = Path(__file__).resolve().parent / "java" / _JAR_NAME
    if not p.is_file():
        raise FileNotFoundError(
            f"pixsrp's Orekit jar is not installed ({p}): the package was built without a JDK and Maven. Install them "
            "(Debian: default-jdk-headless maven) and `pip install .[orekit]` again, or build java/ with Maven and set "
            "PIXSRP_OREKIT_JAR to its target/pixsrp-orekit.jar")
    return p


def start_jvm(vmargs: Optional[str] = None) -> None:
    """Starts orekit-jpype's JVM with the adapter's jar on its class path (once; later calls check it is there).

    Raises RuntimeError if a JVM is already running without the jar: a JVM's class path is fixed when it starts,
    so call this before anything else starts it (``orekit_jpype.initVM``)."""
    try:
        import jpype
        import orekit_jpype
    except ImportError as e:  # pragma: no cover - the message is the point
        raise ImportError("pixsrp.orekit needs orekit-jpype: pip install .[orekit]") from e
    if jpype.isJVMStarted():
        try:
            jpype.JClass("org.pixsrp.orekit.TableRadiationSensitive")
        except TypeError as e:
            raise RuntimeError(
                "a JVM is running without pixsrp's jar: call pixsrp.orekit.start_jvm() before orekit_jpype.initVM(), "
                f"or pass additional_classpaths=[{str(jar_path())!r}] to it") from e
        return
    _java_packages_first()
    orekit_jpype.initVM(vmargs=vmargs, additional_classpaths=[str(jar_path())])


def _java_packages_first() -> None:
    """Java packages importable from Python (``from org.orekit... import``), found before any folder named ``java``
    on sys.path: Python run from this repository's root would otherwise import its java/ folder as a namespace
    package in place of Java's own ``java.io`` and ``java.util``."""
    import sys

    import jpype.imports  # noqa: F401  (installs JPype's finder)
    finders = [f for f in sys.meta_path if type(f).__module__.startswith("jpype")]
    for f in finders:
        sys.meta_path.remove(f)
    sys.meta_path[:0] = finders
    stale = sys.modules.get("java")
    if stale is not None and getattr(stale, "__file__", None) is None and not type(stale).__module__.startswith("jpype"):
        del sys.modules["java"]


def _java(name: str):
    start_jvm()
    import jpype
    return jpype.JClass(name)


def load_table(table: Union[str, os.PathLike, "object"]):
    """A pixsrp CSV table (grid or EPS; its partials beside it are read too) as ``org.pixsrp.orekit.PixsrpTable``.
    ``table``: a path, or a :class:`pixsrp.Lookup` (its file is read again, by the Java reader)."""
    path = getattr(table, "path", table)
    Paths = _java("java.nio.file.Paths")
    return _java("org.pixsrp.orekit.PixsrpTable").load(Paths.get(os.fspath(path)))


def TableRadiationSensitive(table, nominal: Optional[Mapping[str, float]] = None, max_sun_y: float = 1e-3):
    """The ``RadiationSensitive`` over a pixsrp table (a path, a :class:`pixsrp.Lookup`, or a table from
    :func:`load_table`).

    ``nominal``: the values the table was traced with for its partials' parameters (``pixsrp.Model.parameters``);
    the drivers then hold the parameters' values, starting there. Without it they hold offsets from the traced
    values, starting at 0. ``max_sun_y``: an EPS table needs the Sun in B's X-Z plane (yaw steering); a Sun whose
    y exceeds this fraction of its length is refused."""
    Java = _java("org.pixsrp.orekit.TableRadiationSensitive")
    t = table if _is_java_table(table) else load_table(table)
    m = _java("java.util.HashMap")()
    Double = _java("java.lang.Double")
    for k, v in (nominal or {}).items():
        m.put(str(k), Double(float(v)))
    return Java(t, m, float(max_sun_y))


def _is_java_table(table) -> bool:
    try:
        return table.getClass().getName() == "org.pixsrp.orekit.PixsrpTable"
    except AttributeError:
        return False


def low_precision_sun(frame=None):
    """The Astronomical Almanac's analytical Sun as an Orekit ``ExtendedPositionProvider`` in ``frame`` (GCRF by
    default): no ephemeris files."""
    if frame is None:
        frame = _java("org.orekit.frames.FramesFactory").getGCRF()
    return _java("org.pixsrp.orekit.LowPrecisionSun")(frame)


def yaw_steering(inertial_frame, earth, sun):
    """pixsrp's yaw-steered attitude in Orekit (``org.pixsrp.orekit.YawSteeringLaw``): Orekit's ``YawSteering`` over
    ``NadirPointing`` with phasing axis +X. +Z points to the nadir (the centre, for a spherical ``earth``), +Y is
    normal to the Sun, and the Sun lies in the X-Z half-plane with x >= 0, as docs/conventions.md defines for
    yaw-steered GNSS tables.

    Use it rather than ``YawSteering`` itself: in Orekit 13.1 that law's ``getAttitudeRotation``, which the numerical
    propagator calls, returns the nadir-pointing rotation without the yaw (docs/orekit.md)."""
    return _java("org.pixsrp.orekit.YawSteeringLaw")(inertial_frame, earth, sun)
