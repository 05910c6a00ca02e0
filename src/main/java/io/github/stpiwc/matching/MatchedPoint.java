package io.github.stpiwc.matching;

import io.github.stpiwc.iwc.Variant;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNode;
import io.github.stpiwc.trajectory.GpsFix;

/**
 * The outcome of one variant for one point: the row of {@code matches.csv} (spec section 10).
 *
 * @param fix           the matched point p_{j+2}
 * @param windowCounter j, the "candidates number" shared by all variants for this point
 * @param variant       the variant
 * @param status        matched, or why not
 * @param candidates    k, the number of candidates in the window (0 when none)
 * @param segment       the chosen segment; {@code null} when not matched
 * @param source        the segment's node entered, in travel direction; {@code null} when not matched
 * @param target        the segment's node left, in travel direction; {@code null} when not matched
 * @param score         the variant's score (a cost for S0 and GV, a weight for AV and iwc; 1 for a
 *                      single candidate); {@code NaN} when not matched
 * @param distanceM     d of the chosen segment [m]; {@code NaN} when not matched
 * @param aRad          a of the chosen segment [rad]; {@code NaN} when undefined
 * @param bRad          b of the chosen segment [rad]; {@code NaN} when undefined
 * @param distanceWeight w_d used; {@code NaN} when no weighting took place
 * @param nanos         time spent matching the point with this variant, loading excluded [ns]
 */
public record MatchedPoint(GpsFix fix, int windowCounter, Variant variant, MatchStatus status, int candidates,
                           RoadEdge segment, RoadNode source, RoadNode target, double score, double distanceM,
                           double aRad, double bRad, double distanceWeight, long nanos) implements SegmentChoice {

    public boolean isMatched() {
        return status == MatchStatus.MATCHED;
    }

    /** A point that could not be matched. */
    static MatchedPoint unmatched(GpsFix fix, int windowCounter, Variant variant, MatchStatus status, long nanos) {
        return new MatchedPoint(fix, windowCounter, variant, status, 0, null, null, null, Double.NaN, Double.NaN,
                Double.NaN, Double.NaN, Double.NaN, nanos);
    }
}
