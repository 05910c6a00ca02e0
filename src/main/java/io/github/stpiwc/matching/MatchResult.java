package io.github.stpiwc.matching;

import io.github.stpiwc.iwc.Variant;
import java.util.List;

/**
 * The points one variant was asked to match in a trip, in trip order.
 *
 * @param variant the variant
 * @param points  one per point it was asked to match (2 .. n-1 for the thesis variants, all for TP)
 * @param restarts times a strategy with memory restarted its path (TP; 0 for the thesis variants)
 */
public record MatchResult(Variant variant, List<MatchedPoint> points, int restarts) {

    public MatchResult {
        points = List.copyOf(points);
    }

    /** Points a segment was chosen for. */
    public int matched() {
        int n = 0;
        for (MatchedPoint p : points) {
            if (p.isMatched()) {
                n++;
            }
        }
        return n;
    }

    /** Points with no candidate, even after growing the window. */
    public int noCandidate() {
        return count(MatchStatus.NO_CANDIDATE);
    }

    /** Points skipped because their window's pair of fixes was not in time order. */
    public int timeNotIncreasing() {
        return count(MatchStatus.TIME_NOT_INCREASING);
    }

    private int count(MatchStatus s) {
        int n = 0;
        for (MatchedPoint p : points) {
            if (p.status() == s) {
                n++;
            }
        }
        return n;
    }

    /** Time spent matching, loading excluded [ns]. */
    public long totalNanos() {
        long n = 0;
        for (MatchedPoint p : points) {
            n += p.nanos();
        }
        return n;
    }
}
