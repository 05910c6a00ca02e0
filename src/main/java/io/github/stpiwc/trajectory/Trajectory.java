package io.github.stpiwc.trajectory;

import java.nio.file.Path;
import java.util.List;
import org.locationtech.jts.geom.Envelope;

/**
 * A trip as read from a file.
 *
 * @param source      the file it was read from
 * @param name        the trip's name: the value of its trip column, or the file's name
 * @param fixes       the fixes in file order
 * @param skippedRows rows skipped as unreadable (only with {@link TripOptions#skipBadRows()}; else 0)
 * @param readAs      how it was read: the columns, units and zone used
 * @param warnings    what the reader found doubtful but did not refuse, one line each
 */
public record Trajectory(Path source, String name, List<GpsFix> fixes, int skippedRows, String readAs,
                         List<String> warnings) {

    public Trajectory {
        fixes = List.copyOf(fixes);
        warnings = List.copyOf(warnings);
    }

    /** A trip named after its file, read without remarks. */
    public Trajectory(Path source, List<GpsFix> fixes, int skippedRows) {
        this(source, source == null || source.getFileName() == null ? "trip" : source.getFileName().toString(), fixes,
                skippedRows, "", List.of());
    }

    public int size() {
        return fixes.size();
    }

    /** Whether every fix has a time (a trip recorded without times has none). */
    public boolean timed() {
        for (GpsFix f : fixes) {
            if (!f.hasTime()) {
                return false;
            }
        }
        return true;
    }

    /** The bounding box of the fixes, x longitude and y latitude [deg]; empty (null) without fixes. */
    public Envelope extent() {
        Envelope box = new Envelope();
        for (GpsFix f : fixes) {
            box.expandToInclude(f.lonDeg(), f.latDeg());
        }
        return box;
    }
}
