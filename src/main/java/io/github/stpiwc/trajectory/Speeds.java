package io.github.stpiwc.trajectory;

import io.github.stpiwc.InputException;
import java.util.Locale;

/**
 * Recorded speeds as a trip's fixes keep them: a negative speed, or one faster than sound, is no
 * measurement of a road vehicle (a receiver's "unknown" as -1, an overflow as 1e308): it is read as
 * unknown ({@code NaN}, as an empty field is), so that neither the STP window nor the check of speeds
 * against distance over time uses it, and the trip's reader says how many in one warning.
 */
final class Speeds {

    /** Faster than this no vehicle on a road drives: the speed of sound at sea level [m/s]. */
    static final double FASTEST_MPS = 343;

    private Speeds() {
    }

    /** Whether a speed [m/s] is kept: at least 0, at most {@link #FASTEST_MPS}. */
    static boolean usable(double mps) {
        return mps >= 0 && mps <= FASTEST_MPS;
    }

    /** The speeds of one trip read as unknown: how many, and the first with its line. */
    static final class Dropped {
        private int count;
        private long firstLine;
        private String first;

        /** Counts a speed not used, as it was written. */
        void add(long line, String text) {
            if (count++ == 0) {
                firstLine = line;
                first = text;
            }
        }

        /** The trip's warning; {@code null} when every speed was kept. */
        String warning() {
            if (count == 0) {
                return null;
            }
            return String.format(Locale.ROOT, "%d speed%s negative or faster than sound (over %.0f m/s), read as "
                    + "unknown (the first %s at line %d): no vehicle on a road records %s", count, count == 1 ? "" : "s",
                    FASTEST_MPS, InputException.excerpt(first), firstLine, count == 1 ? "it" : "them");
        }
    }
}
