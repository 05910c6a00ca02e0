package io.github.stpiwc.matching;

import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNode;
import io.github.stpiwc.trajectory.GpsFix;

/**
 * The outcome of one strategy for one point: the row of {@code matches.csv} (spec section 10).
 *
 * @param fix           the matched point (p_{j+2} of the thesis's step j)
 * @param windowCounter j, the thesis's "candidates number" shared by its four variants for this
 *                      point; {@value #NO_WINDOW} for strategies without an STP window step
 * @param strategy      the strategy
 * @param status        matched, or why not
 * @param candidates    k, the number of candidates (0 when none)
 * @param segment       the chosen segment; {@code null} when not matched
 * @param source        the segment's node entered, in travel direction; {@code null} when not matched
 * @param target        the segment's node left, in travel direction; {@code null} when not matched
 * @param score         the strategy's score (a cost for S0 and GV, a weight for AV and iwc, 1 for a
 *                      single candidate; TP's log-likelihood relative to the best state); {@code NaN}
 *                      when not matched
 * @param distanceM     d of the chosen segment [m]; {@code NaN} when not matched
 * @param aRad          a of the chosen segment [rad]; {@code NaN} when undefined
 * @param bRad          b of the chosen segment [rad]; {@code NaN} when undefined
 * @param distanceWeight w_d used; {@code NaN} when no weighting took place
 * @param nanos         time spent matching the point, loading excluded [ns]; set by {@link MatchLoop}
 * @param leg           the road driven from the previous match to this one, for a strategy with a
 *                      path (TP); {@code null} otherwise and when not matched
 */
public record MatchedPoint(GpsFix fix, int windowCounter, Strategy strategy, MatchStatus status, int candidates,
                           RoadEdge segment, RoadNode source, RoadNode target, double score, double distanceM,
                           double aRad, double bRad, double distanceWeight, long nanos, RouteLeg leg)
        implements SegmentChoice {

    /** The window counter of a point that no STP window step matched. */
    public static final int NO_WINDOW = -1;

    public boolean isMatched() {
        return status == MatchStatus.MATCHED;
    }

    /** Whether the point was matched in the thesis's step j of an STP window. */
    public boolean hasWindowCounter() {
        return windowCounter != NO_WINDOW;
    }

    /** A point that could not be matched. */
    public static MatchedPoint unmatched(GpsFix fix, int windowCounter, Strategy strategy, MatchStatus status) {
        return new MatchedPoint(fix, windowCounter, strategy, status, 0, null, null, null, Double.NaN, Double.NaN,
                Double.NaN, Double.NaN, Double.NaN, 0, null);
    }

    /** The same point, with the time spent on it [ns]. */
    public MatchedPoint withNanos(long n) {
        return new MatchedPoint(fix, windowCounter, strategy, status, candidates, segment, source, target, score,
                distanceM, aRad, bRad, distanceWeight, n, leg);
    }
}
