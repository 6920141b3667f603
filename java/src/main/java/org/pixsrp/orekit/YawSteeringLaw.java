package org.pixsrp.orekit;

import java.util.List;
import java.util.stream.Stream;

import org.hipparchus.CalculusFieldElement;
import org.hipparchus.Field;
import org.hipparchus.geometry.euclidean.threed.FieldRotation;
import org.hipparchus.geometry.euclidean.threed.Rotation;
import org.hipparchus.geometry.euclidean.threed.Vector3D;
import org.orekit.attitudes.Attitude;
import org.orekit.attitudes.AttitudeProvider;
import org.orekit.attitudes.FieldAttitude;
import org.orekit.attitudes.NadirPointing;
import org.orekit.attitudes.YawSteering;
import org.orekit.bodies.BodyShape;
import org.orekit.frames.Frame;
import org.orekit.propagation.events.EventDetector;
import org.orekit.propagation.events.FieldEventDetector;
import org.orekit.time.AbsoluteDate;
import org.orekit.time.FieldAbsoluteDate;
import org.orekit.utils.ExtendedPositionProvider;
import org.orekit.utils.FieldPVCoordinatesProvider;
import org.orekit.utils.PVCoordinatesProvider;
import org.orekit.utils.ParameterDriver;

/**
 * pixsrp's yaw-steered attitude in Orekit (docs/conventions.md, docs/orekit.md): Orekit's
 * {@link YawSteering} over {@link NadirPointing} with phasing axis +X. +Z points to the nadir (the
 * centre of a spherical Earth), +Y is normal to the Sun, and the Sun lies in the X-Z half-plane
 * with x &gt;= 0, as yaw-steered GNSS tables and EPS tables assume.
 *
 * <p>Why a class and not the two Orekit laws alone: in Orekit 13.1, {@code YawSteering} inherits
 * {@code getAttitudeRotation} from {@code GroundPointing}, which returns the nadir-pointing
 * rotation without the yaw. The numerical propagator asks for the rotation alone when no force
 * model needs the attitude's rates, so a propagation with the bare {@code YawSteering} evaluates
 * SRP in an attitude up to 180 deg off in yaw (found here: 0.37 in the rotation matrix on a GPS
 * orbit, 0.25 % on a day's SRP displacement). This law answers both questions with the full
 * yaw-steered attitude.
 */
public final class YawSteeringLaw implements AttitudeProvider {
    private final AttitudeProvider law;

    /**
     * @param inertialFrame the frame the attitude is computed in (GCRF)
     * @param earth the central body (a sphere gives the geocentric nadir)
     * @param sun the Sun
     */
    public YawSteeringLaw(final Frame inertialFrame, final BodyShape earth, final ExtendedPositionProvider sun) {
        this.law = new YawSteering(inertialFrame, new NadirPointing(inertialFrame, earth), sun, Vector3D.PLUS_I);
    }

    @Override
    public Attitude getAttitude(final PVCoordinatesProvider pv, final AbsoluteDate date, final Frame frame) {
        return law.getAttitude(pv, date, frame);
    }

    @Override
    public <T extends CalculusFieldElement<T>> FieldAttitude<T> getAttitude(final FieldPVCoordinatesProvider<T> pv,
                                                                            final FieldAbsoluteDate<T> date, final Frame frame) {
        return law.getAttitude(pv, date, frame);
    }

    @Override
    public Rotation getAttitudeRotation(final PVCoordinatesProvider pv, final AbsoluteDate date, final Frame frame) {
        return law.getAttitude(pv, date, frame).getRotation();
    }

    @Override
    public <T extends CalculusFieldElement<T>> FieldRotation<T> getAttitudeRotation(final FieldPVCoordinatesProvider<T> pv,
                                                                                    final FieldAbsoluteDate<T> date,
                                                                                    final Frame frame) {
        return law.getAttitude(pv, date, frame).getRotation();
    }

    @Override
    public Stream<EventDetector> getEventDetectors() {
        return law.getEventDetectors();
    }

    @Override
    public <T extends CalculusFieldElement<T>> Stream<FieldEventDetector<T>> getFieldEventDetectors(final Field<T> field) {
        return law.getFieldEventDetectors(field);
    }

    @Override
    public List<ParameterDriver> getParametersDrivers() {
        return law.getParametersDrivers();
    }
}
