package io.github.stpiwc.fleet;

import io.github.stpiwc.InputException;
import io.github.stpiwc.flags.Remedies;
import io.github.stpiwc.trajectory.CsvRows;
import io.github.stpiwc.trajectory.GpsFix;
import io.github.stpiwc.trajectory.TripOptions;
import java.nio.file.Path;

/**
 * Reads the lines of a fleet's fixes by the library's trip-reading rules ({@link CsvRows}): the
 * columns by the names of a header (a file's first line; for a topic, {@link FixReading#topicHeader()}),
 * found as {@code match} finds them or named by the column options, epoch units by magnitude or as
 * told, dates in the options' zone, the same one-line messages. The trip column is the vehicle's. A
 * bad line, a blank one included, becomes its reason {@code source:line: problem}, never an exception:
 * a stream goes on past it (the job counts it on a side output).
 */
final class FixLines {

    private final CsvRows rows;

    private FixLines(CsvRows rows) {
        this.rows = rows;
    }

    /**
     * The reader of the lines a header names.
     *
     * @param source what messages call the input (a file name, a topic partition)
     * @throws InputException when the header has no latitude, longitude, time or vehicle column, or
     *                        lacks one the options name; its message said in the launcher's flags by {@link #told}
     */
    static FixLines ofHeader(String source, String header, TripOptions options) {
        Path at = Path.of(source);
        CsvRows rows = CsvRows.ofHeader(at, header, options);
        if (!rows.hasTrip()) {
            throw new InputException(at, 1, 0, "no vehicle column (named track_id, trip_id, trip, vehicle_id or id; "
                    + "or name it with --trip-column)");
        }
        if (!rows.hasTime()) {
            throw new InputException(at, 1, 0, "no time column (named timestamp, time or datetime; or name it with "
                    + "--time-column): a fleet is matched in event time");
        }
        return new FixLines(rows);
    }

    /** The one line a refused input gives (a header, the map), its remedy in the launcher's flags. */
    static String told(InputException e) {
        // the fleet has no --skip-bad-rows: a stream always goes past a bad line
        return e.messageWithRemedy(
                e.remedy() == InputException.Remedy.SKIP_BAD_ROWS ? "" : Remedies.inFlags(e.remedy()));
    }

    /** How the columns were read, as {@code match} says it. */
    String readAs() {
        return rows.readAs();
    }

    /**
     * Reads a line (no line break).
     *
     * @param source   what the message of a bad line calls the input (a file name, a topic partition)
     * @param line     the line number (or offset) in the source
     * @param ingestMs the wall-clock time it was read [ms]
     */
    FixInput parse(String source, String text, long line, long ingestMs) {
        String where = source + ":" + line + ": ";
        if (text.isBlank()) {
            return FixInput.bad(where + "blank line");
        }
        try {
            CsvRows.Row r = rows.read(text, 0, line);
            GpsFix f = r.fix();
            if (!f.hasTime()) {
                return FixInput.bad(where + "no time in the time column");
            }
            return FixInput.of(new FleetFix(r.trip(), f.time().toEpochMilli(), f.latDeg(), f.lonDeg(), f.speedMps(),
                    ingestMs));
        } catch (IllegalArgumentException | ArithmeticException e) {
            return FixInput.bad(where + e.getMessage());
        }
    }
}
