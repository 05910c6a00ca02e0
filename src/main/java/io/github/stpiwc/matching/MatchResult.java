package io.github.stpiwc.matching;

import java.util.List;

/**
 * The points one strategy matched in a trip, in trip order.
 *
 * @param strategy the strategy
 * @param points   one per point it matched (2 .. n-1 for the thesis variants, every point for TP and
 *                 nearest)
 * @param restarts times a strategy with a path restarted it (TP; 0 for the others)
 */
public record MatchResult(Strategy strategy, List<MatchedPoint> points, int restarts) {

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
