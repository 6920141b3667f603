package org.pixsrp.orekit;

import org.hipparchus.CalculusFieldElement;
import org.hipparchus.geometry.euclidean.threed.FieldVector3D;
import org.hipparchus.geometry.euclidean.threed.Vector3D;
import org.orekit.frames.Frame;
import org.orekit.time.AbsoluteDate;
import org.orekit.time.FieldAbsoluteDate;
import org.orekit.utils.ExtendedPositionProvider;

/**
 * A Sun at rest in an inertial frame: the simple model of quick studies and of pixsrp's own
 * examples (examples/orbit_loop.py fixes the Sun's direction for a day), so that an Orekit run can
 * be compared with them. Far away (1e6 AU, with the flux model's reference scaled to match) it
 * gives the fixed direction to 1e-11 rad wherever the spacecraft is.
 */
public final class FixedSun implements ExtendedPositionProvider {
    private final Vector3D position;
    private final Frame frame;

    /** @param position the Sun's position [m] in {@code frame}, an inertial frame */
    public FixedSun(final Vector3D position, final Frame frame) {
        this.position = position;
        this.frame = frame;
    }

    @Override
    public Vector3D getPosition(final AbsoluteDate date, final Frame target) {
        return target == frame ? position : frame.getStaticTransformTo(target, date).transformPosition(position);
    }

    @Override
    public <T extends CalculusFieldElement<T>> FieldVector3D<T> getPosition(final FieldAbsoluteDate<T> date, final Frame target) {
        final FieldVector3D<T> p = new FieldVector3D<>(date.getField(), position);
        return target == frame ? p : frame.getStaticTransformTo(target, date).transformPosition(p);
    }
}
