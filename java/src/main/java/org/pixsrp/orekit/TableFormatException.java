package org.pixsrp.orekit;

/**
 * A pixsrp table that cannot be used: the message is one line naming the file, the line (0 when
 * the fault is not on one line) and what is wrong, as pixsrp's own readers write it.
 */
public final class TableFormatException extends IllegalArgumentException {
    private static final long serialVersionUID = 1L;

    public TableFormatException(final String file, final int line, final String what) {
        super(line > 0 ? file + ":" + line + ": " + what : file + ": " + what);
    }
}
