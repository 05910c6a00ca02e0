package io.github.stpiwc.trajectory;

import java.nio.file.Path;
import java.util.List;

/**
 * A trip as read from a file.
 *
 * @param source      the file it was read from
 * @param fixes       the fixes in file order
 * @param skippedRows rows skipped as unreadable (only with {@code --skip-bad-rows}; else 0)
 */
public record Trajectory(Path source, List<GpsFix> fixes, int skippedRows) {

    public Trajectory {
        fixes = List.copyOf(fixes);
    }

    public int size() {
        return fixes.size();
    }
}
