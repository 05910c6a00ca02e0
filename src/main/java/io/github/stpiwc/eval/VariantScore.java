package io.github.stpiwc.eval;

import java.util.Arrays;

/**
 * The thesis's table row for one matcher over one track or a pool of tracks (tables 4-2 to 4-5,
 * scored by spec section 11), with matching times.
 *
 * @param judged    points judged (within 50 m of the true route)
 * @param unjudged  points asked but not judged
 * @param unmatched points asked that got no segment (judged or not)
 * @param position  judged points scoring 2, "candidates include position"
 * @param direction judged points scoring 1, "candidates include direction"
 * @param wrong     judged points scoring -1, "wrong candidate"
 * @param nanos     matching time of every point asked, sorted ascending [ns]
 * @param routeErrorM for a matcher with a route: the length of its route not on the true route plus
 *                  that of the true route it does not cover, between the first and the last judged
 *                  point (Newson and Krumm's d− + d+) [m]; 0 without a route
 * @param trueRouteM the length of the true route between those points (d0) [m]; 0 without a route
 */
public record VariantScore(int judged, int unjudged, int unmatched, int position, int direction, int wrong,
                           long[] nanos, double routeErrorM, double trueRouteM) {

    /** The same counts, without a route. */
    public VariantScore(int judged, int unjudged, int unmatched, int position, int direction, int wrong,
                        long[] nanos) {
        this(judged, unjudged, unmatched, position, direction, wrong, nanos, 0, 0);
    }

    /** The same row with the route mismatch of the matcher's route. */
    public VariantScore withRoute(RouteJudge.Mismatch m) {
        return new VariantScore(judged, unjudged, unmatched, position, direction, wrong, nanos, m.errorM(),
                m.trueRouteM());
    }

    /**
     * Newson and Krumm's route mismatch fraction (d− + d+) / d0 [%]; NaN for a matcher without a
     * route.
     */
    public double routeMismatchPct() {
        return trueRouteM > 0 ? 100.0 * routeErrorM / trueRouteM : Double.NaN;
    }

    /** "Goodness percentage": the share of judged points on the true route [%]. */
    public double goodnessPct() {
        return judged == 0 ? Double.NaN : 100.0 * position / judged;
    }

    /** "Direction percentage": the share of judged points scoring 2 or 1 [%]. */
    public double directionPct() {
        return judged == 0 ? Double.NaN : 100.0 * (position + direction) / judged;
    }

    /** The median matching time per point [µs]. */
    public double p50Us() {
        return percentileUs(0.50);
    }

    /** The 99th-percentile matching time per point [µs]. */
    public double p99Us() {
        return percentileUs(0.99);
    }

    private double percentileUs(double q) {
        if (nanos.length == 0) {
            return Double.NaN;
        }
        int i = (int) Math.ceil(q * nanos.length) - 1;
        return nanos[Math.max(0, Math.min(nanos.length - 1, i))] / 1000.0;
    }

    /** The pool of two rows: counts added, times merged. */
    public VariantScore plus(VariantScore o) {
        long[] merged = Arrays.copyOf(nanos, nanos.length + o.nanos.length);
        System.arraycopy(o.nanos, 0, merged, nanos.length, o.nanos.length);
        Arrays.sort(merged);
        return new VariantScore(judged + o.judged, unjudged + o.unjudged, unmatched + o.unmatched,
                position + o.position, direction + o.direction, wrong + o.wrong, merged, routeErrorM + o.routeErrorM,
                trueRouteM + o.trueRouteM);
    }

    /** An empty row, the start of a pool. */
    public static VariantScore empty() {
        return new VariantScore(0, 0, 0, 0, 0, 0, new long[0]);
    }
}
