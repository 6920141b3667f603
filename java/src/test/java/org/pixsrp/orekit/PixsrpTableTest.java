package org.pixsrp.orekit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;

import org.hipparchus.analysis.differentiation.Gradient;
import org.hipparchus.geometry.euclidean.threed.FieldVector3D;
import org.hipparchus.util.MathArrays;
import org.junit.jupiter.api.Test;

/**
 * The reader and the interpolation on small hand-made tables; the comparison with pixsrp::eval
 * itself, on traced tables, is python/tests/orekit/test_orekit.py.
 */
class PixsrpTableTest {
    private static final String HEADER = "lat_deg,lon_deg,sun_x,sun_y,sun_z,fx_N,fy_N,fz_N,ax_mps2,ay_mps2,az_mps2,tx_Nm,ty_Nm,tz_Nm\n";

    /** A 90 deg grid whose force at a node is f(lat, lon), with partials d/dp = 2 f. */
    private static String grid(final boolean partials) {
        final StringBuilder b = new StringBuilder("# mass_kg: 100\n# flux_Wpm2: 1361\n# table: latlon_grid\n# step_deg: 90\n");
        if (partials) {
            b.append("# partials: a.specular\n").append("lat_deg,lon_deg,sun_x,sun_y,sun_z");
            for (final String c : new String[] {"fx_N", "fy_N", "fz_N", "ax_mps2", "ay_mps2", "az_mps2", "tx_Nm", "ty_Nm", "tz_Nm"}) {
                b.append(",d").append(c).append("/da.specular");
            }
            b.append('\n');
        } else {
            b.append(HEADER);
        }
        for (int i = 0; i <= 4; ++i) {
            for (int j = 0; j <= 2; ++j) {
                final double lat = -90 + 90 * j;
                final double lon = -180 + 90 * i;
                final double f = partials ? 2 * value(lat, lon) : value(lat, lon);
                b.append(lat).append(',').append(lon).append(",0,0,0,").append(f).append(',').append(-f).append(",0.5,")
                    .append(f / 100).append(',').append(-f / 100).append(",0.005,1,2,3\n");
            }
        }
        return b.toString();
    }

    private static double value(final double lat, final double lon) {
        return Math.abs(lat) == 90 ? lat : 1 + 0.5 * Math.cos(Math.toRadians(lon)) + 0.1 * lat;  // a pole: one value
    }

    @Test
    void nodesAreExactAndCellsBilinear() {
        final PixsrpTable t = PixsrpTable.parse(grid(false), "g.csv", null, null);
        assertEquals(PixsrpTable.Kind.LATLON_GRID, t.kind());
        final double[] f = t.atLatLon(0, 90, PixsrpTable.ASTRONOMICAL_UNIT_M, 0).forceN();
        assertEquals(value(0, 90), f[0], 0.0);
        // Halfway between lon 0 and 90 at the equator, and at lat 45 between the equator and the pole.
        assertEquals(0.5 * (value(0, 0) + value(0, 90)), t.atLatLon(0, 45, PixsrpTable.ASTRONOMICAL_UNIT_M, 0).forceN()[0], 1e-15);
        assertEquals(0.5 * (value(0, 0) + 90), t.atLatLon(45, 0, PixsrpTable.ASTRONOMICAL_UNIT_M, 0).forceN()[0], 1e-15);
        // (AU / r)^2 and the mass.
        final PixsrpTable.Value v = t.atLatLon(0, 90, 2 * PixsrpTable.ASTRONOMICAL_UNIT_M, 50);
        assertEquals(value(0, 90) / 4, v.forceN()[0], 1e-15);
        assertEquals(value(0, 90) / 4 / 50, v.accelMps2()[0], 1e-17);
    }

    @Test
    void continuousAcrossTheDateLineAndAtThePoles() {
        final PixsrpTable t = PixsrpTable.parse(grid(false), "g.csv", null, null);
        final double[] east = t.atSun(new double[] {-1, 1e-12, 0.2}, PixsrpTable.ASTRONOMICAL_UNIT_M, 0).forceN();
        final double[] west = t.atSun(new double[] {-1, -1e-12, 0.2}, PixsrpTable.ASTRONOMICAL_UNIT_M, 0).forceN();
        assertEquals(east[0], west[0], 1e-9);
        final double[] pole = t.atSun(new double[] {1e-13, 3e-13, 1}, PixsrpTable.ASTRONOMICAL_UNIT_M, 0).forceN();
        assertEquals(90.0, pole[0], 1e-9);
        assertEquals(t.atLatLon(10, 540, PixsrpTable.ASTRONOMICAL_UNIT_M, 0).forceN()[0],
                     t.atLatLon(10, 180, PixsrpTable.ASTRONOMICAL_UNIT_M, 0).forceN()[0], 1e-15);
    }

    @Test
    void fieldInterpolationDifferentiatesTheDoubleOne() {
        final PixsrpTable t = PixsrpTable.parse(grid(false), "g.csv", grid(true), "g.partials.csv");
        assertEquals(1, t.parameters().size());
        final Random random = new Random(5);
        for (int n = 0; n < 50; ++n) {
            final double[] s = {random.nextGaussian(), random.nextGaussian(), random.nextGaussian()};
            final double p = 0.3 * random.nextGaussian();
            // Variables: the Sun's three components and the parameter's offset.
            final FieldVector3D<Gradient> sun = new FieldVector3D<>(Gradient.variable(4, 0, s[0]), Gradient.variable(4, 1, s[1]),
                Gradient.variable(4, 2, s[2]));
            final Gradient[] offsets = MathArrays.buildArray(sun.getX().getField(), 1);
            offsets[0] = Gradient.variable(4, 3, p);
            final FieldVector3D<Gradient> f = t.forceAt1Au(sun, offsets, 1e-3);
            final double[] plain = t.forceAt1Au(s[0], s[1], s[2], new double[] {p}, 1e-3);
            assertEquals(plain[0], f.getX().getValue(), 1e-13 * (1 + Math.abs(plain[0])));
            final double h = 1e-6;
            for (int k = 0; k < 4; ++k) {
                final double[] up = s.clone();
                final double[] down = s.clone();
                double pu = p;
                double pd = p;
                if (k < 3) {
                    up[k] += h;
                    down[k] -= h;
                } else {
                    pu += h;
                    pd -= h;
                }
                final double fd = (t.forceAt1Au(up[0], up[1], up[2], new double[] {pu}, 1e-3)[0]
                    - t.forceAt1Au(down[0], down[1], down[2], new double[] {pd}, 1e-3)[0]) / (2 * h);
                assertEquals(fd, f.getX().getPartialDerivative(k), 1e-6 * (1 + Math.abs(fd)), "derivative " + k);
            }
            // The parameter's derivative is the partial, interpolated as the force is.
            assertEquals(t.partialAtSun(s, 0, PixsrpTable.ASTRONOMICAL_UNIT_M, 100).forceN()[0], f.getX().getPartialDerivative(3), 1e-13);
        }
    }

    @Test
    void badTablesAreRefusedNamingTheFileAndLine() {
        final String rows = grid(false);
        TableFormatException e = assertThrows(TableFormatException.class,
            () -> PixsrpTable.parse(rows.replace("# table: latlon_grid\n", ""), "a.csv", null, null));
        assertTrue(e.getMessage().startsWith("a.csv: no '# table:' line"), e.getMessage());
        e = assertThrows(TableFormatException.class, () -> PixsrpTable.parse(rows.replace("# step_deg: 90", "# step_deg: 45"), "b.csv", null, null));
        assertTrue(e.getMessage().contains("must have 45 rows, not 15"), e.getMessage());
        e = assertThrows(TableFormatException.class, () -> PixsrpTable.parse(rows.replaceFirst(",1,2,3\n", ",1,2\n"), "c.csv", null, null));
        assertTrue(e.getMessage().matches("c\\.csv:\\d+: expected 14 values, found 13"), e.getMessage());
        e = assertThrows(TableFormatException.class,
            () -> PixsrpTable.parse(rows, "d.csv", grid(true).replace("# mass_kg: 100", "# mass_kg: 200"), "d.partials.csv"));
        assertTrue(e.getMessage().startsWith("d.partials.csv:1: the partials are of another run: their mass_kg is '200'"), e.getMessage());
        e = assertThrows(TableFormatException.class, () -> PixsrpTable.parse(rows.replace("# table: latlon_grid", "# table: spin"), "e.csv", null, null));
        assertTrue(e.getMessage().contains("a 'spin' table cannot be interpolated"), e.getMessage());
        final PixsrpTable t = PixsrpTable.parse(rows, "f.csv", null, null);
        e = assertThrows(TableFormatException.class, () -> t.atSun(new double[] {0, 0, 0}, PixsrpTable.ASTRONOMICAL_UNIT_M, 0));
        assertTrue(e.getMessage().contains("finite and not zero"), e.getMessage());
        e = assertThrows(TableFormatException.class, () -> t.atSun(new double[] {1, Double.NaN, 0}, PixsrpTable.ASTRONOMICAL_UNIT_M, 0));
        assertTrue(e.getMessage().contains("finite and not zero"), e.getMessage());
        e = assertThrows(TableFormatException.class, () -> t.atLatLon(0, 0, -1, 0));
        assertTrue(e.getMessage().contains("Sun distance must be positive"), e.getMessage());
    }
}
