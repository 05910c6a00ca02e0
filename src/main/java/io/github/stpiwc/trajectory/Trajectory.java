package io.github.stpiwc.trajectory;

import java.nio.file.Path;
import java.util.List;
import org.locationtech.jts.geom.Envelope;

/**
 * A trip as read from a file.
 *
 * @param source      the file it was read from
 * @param fixes       the fixes in file order
 * @param skippedRows rows skipped as unreadable (only with {@link TripOptions#skipBadRows()}; else 0)
 */
public record Trajectory(Path source, List<GpsFix> fixes, int skippedRows) {

    public Trajectory {
        fixes = List.copyOf(fixes);
    }

    public int size() {
        return fixes.size();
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
