package io.github.stpiwc.iwc;

import io.github.stpiwc.trajectory.GpsFix;

/**
 * The heading h of spec section 6 as fixes arrive: the bearing of the latest pair of consecutive
 * fixes at least {@link Directions#MIN_SEPARATION_M} apart; undefined ({@code NaN}) until one such
 * pair has been seen. Not thread-safe: one per trip.
 */
public final class LastHeading {

    private double rad = Double.NaN;

    /** Takes the pair (previous, fix) and returns h after it [rad]; {@code previous} null: h unchanged. */
    public double update(GpsFix previous, GpsFix fix) {
        if (previous != null) {
            double h = Directions.bearingRad(previous, fix);
            if (!Double.isNaN(h)) {
                rad = h;
            }
        }
        return rad;
    }

    /** Sets h, as a snapshot of the trip held it [rad]; {@code NaN}: undefined. */
    public void restore(double headingRad) {
        rad = headingRad;
    }

    /** h [rad], {@code NaN} while undefined. */
    public double rad() {
        return rad;
    }
}
