package io.github.stpiwc.trajectory;

import java.io.Serializable;
import java.time.Instant;

/**
 * One GPS sample p_i(t_i, x_i, y_i) of the trajectory (thesis section 2.2), with the speed the
 * receiver reported.
 *
 * @param index    position in the trajectory, from 0
 * @param time     the instant of the fix; {@code null} for a trace recorded without times (only TP
 *                 and nearest-road match such a trip)
 * @param latDeg   latitude [deg], in [-90, 90]
 * @param lonDeg   longitude [deg], in [-180, 180]
 * @param speedMps reported speed [m/s]; {@code NaN} when unknown
 * @param line     line of the source file the fix was read from (0 when not read from a file)
 */
public record GpsFix(int index, Instant time, double latDeg, double lonDeg, double speedMps, long line)
        implements Serializable {

    public GpsFix {
        if (!(latDeg >= -90 && latDeg <= 90) || !(lonDeg >= -180 && lonDeg <= 180)) {
            throw new IllegalArgumentException("coordinates out of range: " + latDeg + ", " + lonDeg);
        }
    }

    /** Whether the fix has a time. */
    public boolean hasTime() {
        return time != null;
    }

    /**
     * Seconds from this fix to a later one (negative when {@code later} is earlier) [s]; NaN when
     * either has no time.
     */
    public double secondsTo(GpsFix later) {
        if (time == null || later.time == null) {
            return Double.NaN;
        }
        long s = later.time.getEpochSecond() - time.getEpochSecond();
        int n = later.time.getNano() - time.getNano();
        return s + n / 1e9;
    }
}
