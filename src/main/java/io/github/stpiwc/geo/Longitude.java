package io.github.stpiwc.geo;

/**
 * Longitudes on a circle: the difference of two taken the short way round, so that two points a few
 * metres apart across the antimeridian (179.998 and -179.998) are 0.004 degrees apart, not 359.996.
 * Each function returns its argument's plain arithmetic unchanged wherever no wrap is needed (a
 * difference within ±180 degrees, a longitude within [-180, 180)), so that results off the
 * antimeridian are the same doubles as without it. No allocation; plain arithmetic.
 */
public final class Longitude {

    private Longitude() {
    }

    /**
     * The difference {@code toDeg - fromDeg} the short way round, in [-180, 180] [deg], for
     * longitudes in [-180, 180] (any difference within ±540 degrees).
     */
    public static double delta(double fromDeg, double toDeg) {
        return wrap(toDeg - fromDeg);
    }

    /** A difference of longitudes within ±540 degrees brought into [-180, 180] [deg]. */
    public static double wrap(double dDeg) {
        return dDeg > 180 ? dDeg - 360 : dDeg < -180 ? dDeg + 360 : dDeg;
    }

    /** Any longitude brought into [-180, 180) [deg]; one already there is returned as it is. */
    public static double normalize(double lonDeg) {
        if (lonDeg >= -180 && lonDeg < 180) {
            return lonDeg;
        }
        double r = (lonDeg + 180) % 360;
        return (r < 0 ? r + 360 : r) - 180;
    }

    /**
     * The longitude halfway between two, the short way round [deg]: {@code (a + b) / 2} when they
     * are within 180 degrees, else the point on the other side, near the antimeridian.
     */
    public static double midpoint(double aDeg, double bDeg) {
        double m = (aDeg + bDeg) / 2;
        double d = bDeg - aDeg;
        if (d <= 180 && d >= -180) {
            return m;
        }
        return m >= 0 ? m - 180 : m + 180;
    }

    /**
     * Whether a longitude lies in the range [minDeg, maxDeg], or in it moved by a turn: a range of
     * {@code RoadNetwork#extent()} across the antimeridian runs past 180.
     */
    public static boolean within(double lonDeg, double minDeg, double maxDeg) {
        return lonDeg >= minDeg && lonDeg <= maxDeg || lonDeg + 360 >= minDeg && lonDeg + 360 <= maxDeg
                || lonDeg - 360 >= minDeg && lonDeg - 360 <= maxDeg;
    }
}
