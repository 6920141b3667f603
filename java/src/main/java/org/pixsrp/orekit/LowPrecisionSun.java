package org.pixsrp.orekit;

import org.hipparchus.CalculusFieldElement;
import org.hipparchus.geometry.euclidean.threed.FieldVector3D;
import org.hipparchus.geometry.euclidean.threed.Vector3D;
import org.orekit.frames.Frame;
import org.orekit.time.AbsoluteDate;
import org.orekit.time.FieldAbsoluteDate;
import org.orekit.utils.ExtendedPositionProvider;

/**
 * The Sun's geocentric position from the Astronomical Almanac's low-precision formulae (about
 * 0.01 deg in direction from 1950 to 2050, 1e-4 in distance), in the frame it is built with (an
 * inertial Earth-centred frame such as GCRF, taken as the mean equator and equinox of J2000),
 * for Orekit runs without its data files: no JPL ephemerides are read. The same formulae give the
 * Sun of {@code pixsrp erp --date}. In a field, the date's derivatives go through.
 */
public final class LowPrecisionSun implements ExtendedPositionProvider {
    private static final double DEG = Math.PI / 180.0;
    private static final double AU_M = PixsrpTable.ASTRONOMICAL_UNIT_M;
    private final Frame frame;

    /** @param frame the Earth-centred inertial frame the formulae's position is given in (GCRF) */
    public LowPrecisionSun(final Frame frame) {
        this.frame = frame;
    }

    @Override
    public Vector3D getPosition(final AbsoluteDate date, final Frame target) {
        final double n = date.durationFrom(AbsoluteDate.J2000_EPOCH) / 86400.0;  // days from J2000 (TT)
        final double meanLon = 280.460 + 0.9856474 * n;
        final double g = (357.528 + 0.9856003 * n) * DEG;
        final double lambda = (meanLon + 1.915 * Math.sin(g) + 0.020 * Math.sin(2.0 * g)) * DEG;
        final double eps = (23.439 - 4e-7 * n) * DEG;
        final double r = AU_M * (1.00014 - 0.01671 * Math.cos(g) - 0.00014 * Math.cos(2.0 * g));
        final Vector3D p = new Vector3D(r * Math.cos(lambda), r * Math.cos(eps) * Math.sin(lambda), r * Math.sin(eps) * Math.sin(lambda));
        return target == frame ? p : frame.getStaticTransformTo(target, date).transformPosition(p);
    }

    @Override
    public <T extends CalculusFieldElement<T>> FieldVector3D<T> getPosition(final FieldAbsoluteDate<T> date, final Frame target) {
        final T n = date.durationFrom(FieldAbsoluteDate.getJ2000Epoch(date.getField())).divide(86400.0);
        final T meanLon = n.multiply(0.9856474).add(280.460);
        final T g = n.multiply(0.9856003).add(357.528).multiply(DEG);
        final T lambda = meanLon.add(g.sin().multiply(1.915)).add(g.multiply(2.0).sin().multiply(0.020)).multiply(DEG);
        final T eps = n.multiply(-4e-7).add(23.439).multiply(DEG);
        final T r = g.cos().multiply(-0.01671).add(1.00014).subtract(g.multiply(2.0).cos().multiply(0.00014)).multiply(AU_M);
        final FieldVector3D<T> p = new FieldVector3D<>(r.multiply(lambda.cos()), r.multiply(eps.cos()).multiply(lambda.sin()),
            r.multiply(eps.sin()).multiply(lambda.sin()));
        return target == frame ? p : frame.getStaticTransformTo(target, date).transformPosition(p);
    }
}
