package org.pixsrp.orekit;

import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/** The CSV of a pixsrp table: '# key: value' lines, a header, rows of numbers. */
final class CsvText {
    final Map<String, String> metadata = new LinkedHashMap<>();
    final Map<String, Integer> metadataLines = new LinkedHashMap<>();
    List<String> header = Collections.emptyList();
    int headerLine;
    final List<double[]> rows = new ArrayList<>();
    final List<Integer> rowLines = new ArrayList<>();
    String file;

    static CsvText read(final String text, final String file) {
        final CsvText csv = new CsvText();
        csv.file = file;
        final String[] lines = text.split("\n", -1);
        for (int n = 0; n < lines.length; ++n) {
            final String line = lines[n].strip();
            final int lineNo = n + 1;
            if (line.isEmpty()) {
                continue;
            }
            if (line.charAt(0) == '#') {
                final int colon = line.indexOf(':');
                if (colon >= 0) {
                    final String key = line.substring(1, colon).strip();
                    csv.metadata.put(key, line.substring(colon + 1).strip());
                    csv.metadataLines.put(key, lineNo);
                }
                continue;
            }
            final String[] cells = line.split(",", -1);
            if (csv.header.isEmpty()) {
                final List<String> h = new ArrayList<>();
                for (final String c : cells) {
                    h.add(c.strip());
                }
                csv.header = h;
                csv.headerLine = lineNo;
                continue;
            }
            if (cells.length != csv.header.size()) {
                throw new TableFormatException(file, lineNo, "expected " + csv.header.size() + " values, found " + cells.length);
            }
            final double[] row = new double[cells.length];
            for (int c = 0; c < cells.length; ++c) {
                try {
                    row[c] = Double.parseDouble(cells[c].strip());
                } catch (NumberFormatException e) {
                    row[c] = Double.NaN;
                }
                if (!Double.isFinite(row[c])) {
                    throw new TableFormatException(file, lineNo, csv.header.get(c) + " '" + cells[c].strip() + "' is not a finite number");
                }
            }
            csv.rows.add(row);
            csv.rowLines.add(lineNo);
        }
        if (csv.header.isEmpty()) {
            throw new TableFormatException(file, lines.length, "not a pixsrp table: no header row");
        }
        if (csv.rows.isEmpty()) {
            throw new TableFormatException(file, lines.length, "the table has no rows");
        }
        return csv;
    }

    int column(final String name) {
        final int c = header.indexOf(name);
        if (c < 0) {
            throw new TableFormatException(file, headerLine, "the header has no column " + name);
        }
        return c;
    }

    int metadataLine(final String key) {
        return metadataLines.getOrDefault(key, 0);
    }

    double number(final String key, final double fallback) {
        final String v = metadata.get(key);
        if (v == null) {
            return fallback;
        }
        try {
            final double x = Double.parseDouble(v);
            if (Double.isFinite(x)) {
                return x;
            }
        } catch (NumberFormatException e) {
            // reported below
        }
        throw new TableFormatException(file, metadataLine(key), key + " '" + v + "' is not a finite number");
    }
}
