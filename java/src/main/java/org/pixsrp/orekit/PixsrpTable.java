package org.pixsrp.orekit;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import java.util.Map;

import org.hipparchus.CalculusFieldElement;
import org.hipparchus.geometry.euclidean.threed.FieldVector3D;

/**
 * A pixsrp SRP table, a lat/lon grid ({@code pixsrp grid}) or an EPS table ({@code pixsrp eps}),
 * with its partials ({@code TABLE.partials.csv} beside it) when they are there, read once and
 * evaluated as {@code pixsrp::eval::SrpLookup} evaluates it: bilinear in (lon, lat) on grids,
 * continuous across lon +-180 and at the poles; linear in EPS; the same operations in the same
 * order, so that a value agrees with the C++ library's to rounding (docs/orekit.md). Immutable,
 * so thread-safe.
 *
 * <p>Forces are those of the table: at the Sun distance of 1 AU and the irradiance the table was
 * traced at ({@link #fluxWpm2()}). {@link TableRadiationSensitive} scales them to the flux Orekit
 * gives.
 */
public final class PixsrpTable {
    /** Which table: the two that can be interpolated for a Sun direction. */
    public enum Kind { LATLON_GRID, EPS }

    /** The astronomical unit [m], as pixsrp::kAstronomicalUnit_m. */
    public static final double ASTRONOMICAL_UNIT_M = 149_597_870_700.0;
    /** The speed of light [m/s], as pixsrp::kSpeedOfLight_mps. */
    public static final double SPEED_OF_LIGHT_MPS = 299_792_458.0;
    private static final double DEG = Math.PI / 180.0;
    private static final String[] VALUE_COLUMNS = {"fx_N", "fy_N", "fz_N", "tx_Nm", "ty_Nm", "tz_Nm"};

    /** A value: force [N], acceleration [m/s^2] and torque [N m] in the table's body frame B. */
    public record Value(double[] forceN, double[] accelMps2, double[] torqueNm) { }

    private final String source;
    private final Kind kind;
    private final double massKg;
    private final double fluxWpm2;
    private final double latStepDeg;
    private final double lonStepDeg;
    private final int nLat;
    private final int nLon;
    private final double[] epsDeg;
    /** Per node: fx, fy, fz, tx, ty, tz. Grid nodes lon-major, or EPS rows. */
    private final double[] nodes;
    private final List<String> parameters;
    /** Per node, per parameter: d(fx, fy, fz, tx, ty, tz). */
    private final double[] partialNodes;

    private PixsrpTable(final String source, final Kind kind, final double massKg, final double fluxWpm2,
                        final double latStepDeg, final double lonStepDeg, final int nLat, final int nLon,
                        final double[] epsDeg, final double[] nodes, final List<String> parameters,
                        final double[] partialNodes) {
        this.source = source;
        this.kind = kind;
        this.massKg = massKg;
        this.fluxWpm2 = fluxWpm2;
        this.latStepDeg = latStepDeg;
        this.lonStepDeg = lonStepDeg;
        this.nLat = nLat;
        this.nLon = nLon;
        this.epsDeg = epsDeg;
        this.nodes = nodes;
        this.parameters = parameters;
        this.partialNodes = partialNodes;
    }

    /**
     * Reads a CSV table, and {@code STEM.partials.csv} beside it when that file is there.
     *
     * @throws TableFormatException for a file that is not a pixsrp grid or EPS table, or partials
     *         that are not of this table, naming the file and line
     */
    public static PixsrpTable load(final Path path) {
        final String text = read(path);
        final String stem = path.getFileName().toString().replaceFirst("\\.[^.]*$", "");
        final Path partials = path.resolveSibling(stem + ".partials.csv");
        return parse(text, path.toString(), Files.isRegularFile(partials) ? read(partials) : null, partials.toString());
    }

    /** The same from text: {@code partialsText} null for a table without partials. */
    public static PixsrpTable parse(final String text, final String fileName, final String partialsText,
                                    final String partialsName) {
        final CsvText table = CsvText.read(text, fileName);
        final String kindName = table.metadata.get("table");
        if (kindName == null) {
            throw new TableFormatException(fileName, 0, "no '# table:' line: a pixsrp grid or eps table says which it is");
        }
        final Kind kind;
        final String[] labels;
        if (kindName.equals("latlon_grid")) {
            kind = Kind.LATLON_GRID;
            labels = new String[] {"lat_deg", "lon_deg", "sun_x", "sun_y", "sun_z"};
        } else if (kindName.equals("eps")) {
            kind = Kind.EPS;
            labels = new String[] {"eps_deg", "perturb_deg", "sun_x", "sun_y", "sun_z"};
        } else {
            throw new TableFormatException(fileName, table.metadataLine("table"),
                "a '" + kindName + "' table cannot be interpolated: use a grid or an eps table");
        }
        for (int i = 0; i < labels.length; ++i) {
            if (table.header.size() <= i || !table.header.get(i).equals(labels[i])) {
                throw new TableFormatException(fileName, table.headerLine,
                    "a '" + kindName + "' table's header begins " + String.join(",", labels));
            }
        }
        final int[] valueColumns = new int[VALUE_COLUMNS.length];
        for (int c = 0; c < VALUE_COLUMNS.length; ++c) {
            valueColumns[c] = table.column(VALUE_COLUMNS[c]);
        }
        final double massKg = table.number("mass_kg", 0.0);
        final double fluxWpm2 = table.number("flux_Wpm2", 0.0);
        final double step = table.number("step_deg", 0.0);
        final int rows = table.rows.size();
        final double[] nodes = new double[rows * 6];
        for (int r = 0; r < rows; ++r) {
            for (int c = 0; c < 6; ++c) {
                nodes[r * 6 + c] = table.rows.get(r)[valueColumns[c]];
            }
        }
        int nLat = 0;
        int nLon = 0;
        double[] eps = new double[0];
        if (kind == Kind.LATLON_GRID) {
            final double cells = step > 0.0 ? 180.0 / step : 0.0;
            nLat = (int) Math.round(Math.min(cells, 1e6));
            nLon = (int) Math.round(Math.min(2.0 * cells, 2e6));
            final long expected = (long) (nLon + 1) * (nLat + 1);
            if (nLat < 1 || Math.abs(cells - nLat) > 1e-9 || rows != expected) {
                throw new TableFormatException(fileName, 0,
                    "a grid of step " + step + " deg must have " + expected + " rows, not " + rows);
            }
            for (int k = 0; k < rows; ++k) {
                final double[] row = table.rows.get(k);
                final int i = k / (nLat + 1);
                final int j = k % (nLat + 1);
                if (Math.abs(row[1] - (-180.0 + i * step)) > 1e-9 || Math.abs(row[0] - (-90.0 + j * step)) > 1e-9) {
                    throw new TableFormatException(fileName, table.rowLines.get(k), "row " + (k + 1) + " is at lat " + row[0]
                        + " lon " + row[1] + ": a grid runs lon-major from -180 with lat ascending from -90");
                }
            }
        } else {
            if (rows < 2) {
                throw new TableFormatException(fileName, 0, "an eps table needs at least two rows, not " + rows);
            }
            eps = new double[rows];
            for (int k = 0; k < rows; ++k) {
                eps[k] = table.rows.get(k)[0];
                if (k > 0 && !(eps[k] > eps[k - 1])) {
                    throw new TableFormatException(fileName, table.rowLines.get(k),
                        "the EPS angles of an eps table must increase down the table");
                }
            }
        }
        List<String> parameters = Collections.emptyList();
        double[] partialNodes = new double[0];
        if (partialsText != null) {
            final CsvText p = CsvText.read(partialsText, partialsName);
            for (final Map.Entry<String, String> e : p.metadata.entrySet()) {
                final String mine = table.metadata.get(e.getKey());
                if (!e.getKey().equals("partials") && mine != null && !mine.equals(e.getValue())) {
                    throw new TableFormatException(partialsName, p.metadataLine(e.getKey()), "the partials are of another run: their "
                        + e.getKey() + " is '" + e.getValue() + "', the table's '" + mine + "'");
                }
            }
            final String names = p.metadata.get("partials");
            if (names == null) {
                throw new TableFormatException(partialsName, 0, "not a pixsrp partials table: no '# partials: ...' line");
            }
            final List<String> list = new ArrayList<>();
            for (final String n : names.split(",")) {
                list.add(n.trim());
            }
            parameters = Collections.unmodifiableList(list);
            if (p.rows.size() != rows) {
                throw new TableFormatException(partialsName, 0, p.rows.size() + " rows, but the table has " + rows);
            }
            final int np = parameters.size();
            final int[] columns = new int[np * 6];
            for (int i = 0; i < np; ++i) {
                for (int c = 0; c < 6; ++c) {
                    columns[i * 6 + c] = p.column("d" + VALUE_COLUMNS[c] + "/d" + parameters.get(i));
                }
            }
            partialNodes = new double[rows * np * 6];
            for (int r = 0; r < rows; ++r) {
                final double[] row = p.rows.get(r);
                final double[] mine = table.rows.get(r);
                for (int c = 0; c < labels.length; ++c) {
                    if (row[c] != mine[c] && !(row[c] == 0.0 && mine[c] == 0.0)) {
                        throw new TableFormatException(partialsName, p.rowLines.get(r),
                            "row " + (r + 1) + " is not the table's row " + (r + 1) + " (its direction differs)");
                    }
                }
                for (int k = 0; k < np * 6; ++k) {
                    partialNodes[r * np * 6 + k] = row[columns[k]];
                }
            }
        }
        return new PixsrpTable(fileName, kind, massKg, fluxWpm2, step, step, nLat, nLon, eps, nodes, parameters, partialNodes);
    }

    public Kind kind() {
        return kind;
    }

    /** The file the table was read from, as its messages name it. */
    public String source() {
        return source;
    }

    /** The table's own mass [kg], 0 if it has none. */
    public double massKg() {
        return massKg;
    }

    /** The irradiance at 1 AU the forces were traced at [W/m^2] (0 if the table does not say). */
    public double fluxWpm2() {
        return fluxWpm2;
    }

    /** The radiation pressure the forces are for: flux / c [N/m^2]. */
    public double pressureNpm2() {
        return fluxWpm2 / SPEED_OF_LIGHT_MPS;
    }

    /** The optical parameters of the partials, {@code MATERIAL.PARAM}, in order; empty without. */
    public List<String> parameters() {
        return parameters;
    }

    public boolean hasPartials() {
        return !parameters.isEmpty();
    }

    /** The nodes an evaluation blends and their weights: 4 on a grid, 2 in an EPS table. */
    private record Stencil(int[] node, double[] weight) { }

    /** The latitude and longitude [deg] of a Sun vector, as pixsrp::eval computes them. */
    static double[] latLonOf(final double x, final double y, final double z, final String source) {
        final double largest = Math.max(Math.abs(x), Math.max(Math.abs(y), Math.abs(z)));
        if (!Double.isFinite(largest) || !(largest > 0.0)) {
            throw new TableFormatException(source, 0, "the Sun vector must be finite and not zero, not [" + x + ", " + y + ", " + z + "]");
        }
        final double sx = x / largest;
        final double sy = y / largest;
        final double sz = z / largest;
        final double norm = Math.sqrt(sx * sx + sy * sy + sz * sz);
        final double ux = sx / norm;
        final double uy = sy / norm;
        final double uz = sz / norm;
        return new double[] {Math.asin(Math.max(-1.0, Math.min(1.0, uz))) / DEG, Math.atan2(uy, ux) / DEG};
    }

    private Stencil gridStencil(final double latDeg, final double lonDegIn) {
        if (kind != Kind.LATLON_GRID) {
            throw new TableFormatException(source, 0, "an EPS table is evaluated at an EPS angle");
        }
        if (!(Math.abs(latDeg) <= 90.0)) {
            throw new TableFormatException(source, 0, "the latitude must lie in [-90, 90] deg, not " + latDeg);
        }
        if (!Double.isFinite(lonDegIn)) {
            throw new TableFormatException(source, 0, "the longitude must be finite, not " + lonDegIn);
        }
        final double lonDeg = Math.abs(lonDegIn) > 180.0 ? Math.IEEEremainder(lonDegIn, 360.0) : lonDegIn;
        final double u = Math.max(0.0, Math.min((lonDeg + 180.0) / lonStepDeg, nLon));
        final double v = Math.max(0.0, Math.min((latDeg + 90.0) / latStepDeg, nLat));
        final int i = Math.min((int) u, nLon - 1);
        final int j = Math.min((int) v, nLat - 1);
        final double fu = u - i;
        final double fv = v - j;
        return new Stencil(new int[] {node(i, j), node(i + 1, j), node(i, j + 1), node(i + 1, j + 1)},
            new double[] {(1 - fu) * (1 - fv), fu * (1 - fv), (1 - fu) * fv, fu * fv});
    }

    private int node(final int i, final int j) {
        return i * (nLat + 1) + j;
    }

    /** The pair of rows around an EPS angle, refused outside the table. */
    private int lowerRow(final double e) {
        if (kind != Kind.EPS) {
            throw new TableFormatException(source, 0, "a lat/lon grid is evaluated for a Sun direction");
        }
        if (!Double.isFinite(e)) {
            throw new TableFormatException(source, 0, "the EPS angle must be finite, not " + e);
        }
        if (e < epsDeg[0] || e > epsDeg[epsDeg.length - 1]) {
            throw new TableFormatException(source, 0,
                "EPS " + e + " deg is outside the table's " + epsDeg[0] + " .. " + epsDeg[epsDeg.length - 1] + " deg");
        }
        int hi = Arrays.binarySearch(epsDeg, e);
        hi = hi >= 0 ? hi + 1 : -hi - 1;  // the first row above e, as std::upper_bound
        return Math.min(hi, epsDeg.length - 1) - 1;
    }

    private Stencil epsStencil(final double e) {
        final int lo = lowerRow(e);
        final double f = (e - epsDeg[lo]) / (epsDeg[lo + 1] - epsDeg[lo]);
        return new Stencil(new int[] {lo, lo + 1}, new double[] {1 - f, f});
    }

    /** Grids: the value for a Sun direction in B (any length but finite and not zero). */
    public Value atSun(final double[] sunB, final double distanceM, final double massKgIn) {
        final double[] latLon = latLonOf(sunB[0], sunB[1], sunB[2], source);
        return atLatLon(latLon[0], latLon[1], distanceM, massKgIn);
    }

    public Value atLatLon(final double latDeg, final double lonDeg, final double distanceM, final double massKgIn) {
        return valueAt(gridStencil(latDeg, lonDeg), distanceM, massKgIn);
    }

    /** EPS tables: linear in EPS between rows. */
    public Value atEps(final double eps, final double distanceM, final double massKgIn) {
        return valueAt(epsStencil(eps), distanceM, massKgIn);
    }

    /** d(value)/d(parameter i) at a Sun direction (grids) or EPS angle: force [N], accel, torque. */
    public Value partialAtSun(final double[] sunB, final int parameter, final double distanceM, final double massKgIn) {
        final double[] latLon = latLonOf(sunB[0], sunB[1], sunB[2], source);
        return partialAt(gridStencil(latLon[0], latLon[1]), parameter, distanceM, massKgIn);
    }

    public Value partialAtEps(final double eps, final int parameter, final double distanceM, final double massKgIn) {
        return partialAt(epsStencil(eps), parameter, distanceM, massKgIn);
    }

    private double massFor(final double massKgIn) {
        if (!(massKgIn >= 0.0) || !Double.isFinite(massKgIn)) {
            throw new TableFormatException(source, 0, "the mass must be positive, not " + massKgIn);
        }
        final double m = massKgIn > 0.0 ? massKgIn : massKg;
        if (!(m > 0.0)) {
            throw new TableFormatException(source, 0, "the table holds no mass: give one");
        }
        return m;
    }

    private double distanceScale(final double distanceM) {
        if (!(distanceM > 0.0) || !Double.isFinite(distanceM)) {
            throw new TableFormatException(source, 0, "the Sun distance must be positive and finite, not " + distanceM + " m");
        }
        return (ASTRONOMICAL_UNIT_M / distanceM) * (ASTRONOMICAL_UNIT_M / distanceM);
    }

    /** The blend, channel by channel, in the order pixsrp::eval adds: w0 n0 + w1 n1 + ... */
    private static double[] blend(final Stencil s, final double[] values, final int stride, final int offset) {
        final double[] out = new double[6];
        for (int c = 0; c < 6; ++c) {
            double sum = s.weight[0] * values[s.node[0] * stride + offset + c];
            for (int k = 1; k < s.node.length; ++k) {
                sum += s.weight[k] * values[s.node[k] * stride + offset + c];
            }
            out[c] = sum;
        }
        return out;
    }

    private Value finish(final double[] ft, final double distanceM, final double massKgIn) {
        final double mass = massFor(massKgIn);
        final double scale = distanceScale(distanceM);
        final double[] f = {scale * ft[0], scale * ft[1], scale * ft[2]};
        return new Value(f, new double[] {f[0] / mass, f[1] / mass, f[2] / mass},
            new double[] {scale * ft[3], scale * ft[4], scale * ft[5]});
    }

    private Value valueAt(final Stencil s, final double distanceM, final double massKgIn) {
        return finish(blend(s, nodes, 6, 0), distanceM, massKgIn);
    }

    private Value partialAt(final Stencil s, final int parameter, final double distanceM, final double massKgIn) {
        if (parameter < 0 || parameter >= parameters.size()) {
            throw new TableFormatException(source, 0, "the table has " + parameters.size() + " partials, not a parameter " + parameter);
        }
        return finish(blend(s, partialNodes, parameters.size() * 6, parameter * 6), distanceM, massKgIn);
    }

    // --- For the force model: the force at 1 AU in B, with the parameters' offsets applied. ---

    /**
     * The force [N] in B at 1 AU and the table's flux, for a Sun vector in B, plus
     * {@code sum_i offsets[i] dF/dp_i} (offsets may be null: none). Grids take the direction;
     * EPS tables take eps = atan2(x, z), the Sun in the X-Z plane as yaw steering keeps it, and
     * refuse a Sun whose y exceeds {@code maxSunY} of its length.
     */
    public double[] forceAt1Au(final double x, final double y, final double z, final double[] offsets, final double maxSunY) {
        final Stencil s;
        if (kind == Kind.LATLON_GRID) {
            final double[] latLon = latLonOf(x, y, z, source);
            s = gridStencil(latLon[0], latLon[1]);
        } else {
            s = epsStencil(epsOf(x, y, z, maxSunY));
        }
        final double[] ft = blend(s, nodes, 6, 0);
        final double[] f = {ft[0], ft[1], ft[2]};
        if (offsets != null) {
            final int np = parameters.size();
            for (int i = 0; i < np; ++i) {
                if (offsets[i] != 0.0) {
                    final double[] d = blend(s, partialNodes, np * 6, i * 6);
                    f[0] += offsets[i] * d[0];
                    f[1] += offsets[i] * d[1];
                    f[2] += offsets[i] * d[2];
                }
            }
        }
        return f;
    }

    private double epsOf(final double x, final double y, final double z, final double maxSunY) {
        final double norm = Math.sqrt(x * x + y * y + z * z);
        if (!Double.isFinite(norm) || !(norm > 0.0)) {
            throw new TableFormatException(source, 0, "the Sun vector must be finite and not zero, not [" + x + ", " + y + ", " + z + "]");
        }
        if (Math.abs(y) > maxSunY * norm) {
            throw new TableFormatException(source, 0, "an EPS table needs the Sun in the X-Z plane (yaw steering); its y is "
                + (y / norm) + " of its length, above " + maxSunY + ": use a grid for this attitude");
        }
        return Math.atan2(x, z) / DEG;
    }

    /** The same in a field: the derivatives go through the direction, the weights and the offsets. */
    public <T extends CalculusFieldElement<T>> FieldVector3D<T> forceAt1Au(final FieldVector3D<T> sunB, final T[] offsets,
                                                                            final double maxSunY) {
        final T zero = sunB.getX().getField().getZero();
        final int[] node;
        final List<T> weight = new ArrayList<>(4);
        if (kind == Kind.LATLON_GRID) {
            final T norm = sunB.getNorm();
            if (!Double.isFinite(norm.getReal()) || !(norm.getReal() > 0.0)) {
                throw new TableFormatException(source, 0, "the Sun vector must be finite and not zero, not " + sunB.toVector3D());
            }
            final T lat = sunB.getZ().divide(norm).asin().divide(DEG);
            final T lon = sunB.getY().atan2(sunB.getX()).divide(DEG);
            T u = lon.add(180.0).divide(lonStepDeg);
            T v = lat.add(90.0).divide(latStepDeg);
            u = u.getReal() < 0.0 ? zero : u.getReal() > nLon ? zero.add(nLon) : u;
            v = v.getReal() < 0.0 ? zero : v.getReal() > nLat ? zero.add(nLat) : v;
            final int i = Math.min((int) u.getReal(), nLon - 1);
            final int j = Math.min((int) v.getReal(), nLat - 1);
            final T fu = u.subtract(i);
            final T fv = v.subtract(j);
            node = new int[] {node(i, j), node(i + 1, j), node(i, j + 1), node(i + 1, j + 1)};
            weight.add(fu.negate().add(1).multiply(fv.negate().add(1)));
            weight.add(fu.multiply(fv.negate().add(1)));
            weight.add(fu.negate().add(1).multiply(fv));
            weight.add(fu.multiply(fv));
        } else {
            final FieldVector3D<T> n = sunB.normalize();
            epsOf(n.getX().getReal(), n.getY().getReal(), n.getZ().getReal(), maxSunY);
            final T e = n.getX().atan2(n.getZ()).divide(DEG);
            final int lo = lowerRow(e.getReal());
            final T f = e.subtract(epsDeg[lo]).divide(epsDeg[lo + 1] - epsDeg[lo]);
            node = new int[] {lo, lo + 1};
            weight.add(f.negate().add(1));
            weight.add(f);
        }
        final int np = parameters.size();
        T fx = zero;
        T fy = zero;
        T fz = zero;
        for (int k = 0; k < node.length; ++k) {
            final int base = node[k] * 6;
            T cx = zero.add(nodes[base]);
            T cy = zero.add(nodes[base + 1]);
            T cz = zero.add(nodes[base + 2]);
            if (offsets != null) {
                for (int i = 0; i < np; ++i) {
                    final int d = (node[k] * np + i) * 6;
                    cx = cx.add(offsets[i].multiply(partialNodes[d]));
                    cy = cy.add(offsets[i].multiply(partialNodes[d + 1]));
                    cz = cz.add(offsets[i].multiply(partialNodes[d + 2]));
                }
            }
            fx = fx.add(weight.get(k).multiply(cx));
            fy = fy.add(weight.get(k).multiply(cy));
            fz = fz.add(weight.get(k).multiply(cz));
        }
        return new FieldVector3D<>(fx, fy, fz);
    }

    private static String read(final Path path) {
        try {
            return Files.readString(path, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new TableFormatException(path.toString(), 0, "cannot be read: " + e.getMessage());
        }
    }
}
