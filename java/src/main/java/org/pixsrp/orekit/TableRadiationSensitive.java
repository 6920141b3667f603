package org.pixsrp.orekit;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Map;

import org.hipparchus.CalculusFieldElement;
import org.hipparchus.geometry.euclidean.threed.FieldRotation;
import org.hipparchus.geometry.euclidean.threed.FieldVector3D;
import org.hipparchus.geometry.euclidean.threed.Rotation;
import org.hipparchus.geometry.euclidean.threed.Vector3D;
import org.hipparchus.util.MathArrays;
import org.orekit.forces.radiation.RadiationSensitive;
import org.orekit.propagation.FieldSpacecraftState;
import org.orekit.propagation.SpacecraftState;
import org.orekit.utils.ParameterDriver;

/**
 * A pixsrp table as an Orekit {@link RadiationSensitive}, for {@code SolarRadiationPressure} or
 * {@code RadiationPressureModel} (docs/orekit.md).
 *
 * <ul>
 *   <li>The Sun direction is the opposite of the flux Orekit gives, taken into the table's body
 *       frame B by the state's attitude: B must be Orekit's spacecraft frame.</li>
 *   <li>The table's force (at 1 AU and its own irradiance) is scaled by the flux's magnitude over
 *       the table's pressure, flux_Wpm2 / c: Orekit's Sun distance, solar constant and lighting
 *       ratio apply. It is divided by the state's mass, not the table's.</li>
 *   <li>Drivers: {@link RadiationSensitive#GLOBAL_RADIATION_FACTOR} (1), which multiplies the
 *       whole acceleration; then, when the table has partials, one per optical parameter named as
 *       pixsrp names it ({@code MATERIAL.PARAM}), whose value p gives the force
 *       F + (p - p0) dF/dp, with p0 the traced value (0 when not given: the driver is then the
 *       offset). Their Gradient derivatives are the table's partials, interpolated as the force
 *       is.</li>
 *   <li>The field version carries the derivatives of the attitude, the flux and the parameters
 *       through the interpolation.</li>
 * </ul>
 *
 * <p>Immutable but for the drivers' values, which Orekit owns; evaluation allocates little and
 * locks nothing.
 */
public final class TableRadiationSensitive implements RadiationSensitive {
    /** Drivers' scales, as Orekit's own radiation models take them. */
    private static final double SCALE = Math.scalb(1.0, -3);
    /** The Sun's y in B, as a fraction of its length, above which an EPS table is refused. */
    public static final double DEFAULT_MAX_SUN_Y = 1e-3;

    private final PixsrpTable table;
    private final double[] nominal;
    private final double maxSunY;
    private final List<ParameterDriver> drivers;

    /** A table whose parameter drivers, if any, hold offsets from the traced values. */
    public TableRadiationSensitive(final PixsrpTable table) {
        this(table, Collections.emptyMap(), DEFAULT_MAX_SUN_Y);
    }

    /**
     * A table whose parameter drivers hold the parameters' values, starting at {@code nominal}
     * (the values the table was traced with, e.g. pixsrp.Model.parameters); a parameter not in
     * the map starts at 0 and is an offset.
     */
    public TableRadiationSensitive(final PixsrpTable table, final Map<String, Double> nominal, final double maxSunY) {
        this.table = table;
        this.maxSunY = maxSunY;
        if (!(table.pressureNpm2() > 0.0)) {
            throw new TableFormatException(table.source(), 0,
                "the table does not say the flux it was traced at (flux_Wpm2), so it cannot be scaled to Orekit's");
        }
        for (final String name : nominal.keySet()) {
            if (!table.parameters().contains(name)) {
                throw new IllegalArgumentException(table.source() + ": the table has no partials for '" + name
                    + "' (it has " + String.join(", ", table.parameters()) + ")");
            }
        }
        final List<ParameterDriver> list = new ArrayList<>();
        list.add(new ParameterDriver(GLOBAL_RADIATION_FACTOR, 1.0, SCALE, 0.0, Double.POSITIVE_INFINITY));
        this.nominal = new double[table.parameters().size()];
        for (int i = 0; i < this.nominal.length; ++i) {
            final String name = table.parameters().get(i);
            this.nominal[i] = nominal.getOrDefault(name, 0.0);
            list.add(new ParameterDriver(name, this.nominal[i], SCALE, Double.NEGATIVE_INFINITY, Double.POSITIVE_INFINITY));
        }
        this.drivers = Collections.unmodifiableList(list);
    }

    public PixsrpTable getTable() {
        return table;
    }

    @Override
    public List<ParameterDriver> getRadiationParametersDrivers() {
        return drivers;
    }

    @Override
    public Vector3D radiationPressureAcceleration(final SpacecraftState state, final Vector3D flux, final double[] parameters) {
        final double pressure = flux.getNorm();
        if (pressure == 0.0) {
            return Vector3D.ZERO;
        }
        final Rotation toBody = state.getAttitude().getRotation();
        final Vector3D sunB = toBody.applyTo(flux.negate());
        double[] offsets = null;
        if (nominal.length > 0) {
            offsets = new double[nominal.length];
            for (int i = 0; i < nominal.length; ++i) {
                offsets[i] = parameters[i + 1] - nominal[i];
            }
        }
        final double[] forceB = table.forceAt1Au(sunB.getX(), sunB.getY(), sunB.getZ(), offsets, maxSunY);
        final double k = parameters[0] * pressure / table.pressureNpm2() / state.getMass();
        return toBody.applyInverseTo(new Vector3D(k * forceB[0], k * forceB[1], k * forceB[2]));
    }

    @Override
    public <T extends CalculusFieldElement<T>> FieldVector3D<T> radiationPressureAcceleration(final FieldSpacecraftState<T> state,
                                                                                              final FieldVector3D<T> flux,
                                                                                              final T[] parameters) {
        final T pressure = flux.getNorm();
        if (pressure.getReal() == 0.0) {
            return FieldVector3D.getZero(pressure.getField());
        }
        final FieldRotation<T> toBody = state.getAttitude().getRotation();
        final FieldVector3D<T> sunB = toBody.applyTo(flux.negate());
        T[] offsets = null;
        if (nominal.length > 0) {
            offsets = MathArrays.buildArray(pressure.getField(), nominal.length);
            for (int i = 0; i < nominal.length; ++i) {
                offsets[i] = parameters[i + 1].subtract(nominal[i]);
            }
        }
        final FieldVector3D<T> forceB = table.forceAt1Au(sunB, offsets, maxSunY);
        final T k = parameters[0].multiply(pressure).divide(table.pressureNpm2()).divide(state.getMass());
        return toBody.applyInverseTo(forceB.scalarMultiply(k));
    }
}
