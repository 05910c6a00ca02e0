package io.github.stpiwc.eval;

import io.github.stpiwc.iwc.Variant;
import io.github.stpiwc.matching.MatchOptions;
import io.github.stpiwc.matching.MatchResult;
import io.github.stpiwc.matching.MatchedPoint;
import io.github.stpiwc.matching.NearestRoadMatcher;
import io.github.stpiwc.matching.TripMatcher;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.trajectory.GpsFix;
import io.github.stpiwc.trajectory.Trajectory;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Automates the thesis's validation (section 4.3): matches a trip with each variant asked, and the
 * {@code nearest} reference, and scores points 2 .. n-1 against the true route (spec section 11).
 */
public final class Evaluator {

    /** The name of the nearest-segment reference row. */
    public static final String NEAREST = "nearest";

    /** The first point every matcher is judged on: the thesis variants cannot match points 0 and 1. */
    public static final int FIRST_JUDGED_INDEX = 2;

    private final MatchOptions options;

    public Evaluator(MatchOptions options) {
        this.options = options;
    }

    /** Evaluates one track. */
    public TrackReport evaluate(String track, RoadNetwork network, Trajectory trip, GroundTruth truth,
                                Collection<Variant> variants, boolean withNearest) {
        Map<Variant, MatchResult> results = variants.isEmpty() ? Map.of()
                : new TripMatcher(network, options).match(trip, variants);
        return evaluate(track, network, trip, truth, results, withNearest);
    }

    /**
     * Evaluates one track whose variants were already matched (with this evaluator's options), so
     * that the caller can reuse the match results, for instance to draw them.
     *
     * @param results the result of each variant to score, in report order
     */
    public TrackReport evaluate(String track, RoadNetwork network, Trajectory trip, GroundTruth truth,
                                Map<Variant, MatchResult> results, boolean withNearest) {
        RouteJudge judge = new RouteJudge(truth, network);
        int n = trip.size();
        int[] nearestTrue = new int[n];
        for (int i = FIRST_JUDGED_INDEX; i < n; i++) {
            nearestTrue[i] = judge.nearestTrueSegment(trip.fixes().get(i));
        }
        Map<String, VariantScore> scores = new LinkedHashMap<>();
        List<PointScore> points = new ArrayList<>();
        for (MatchResult r : results.values()) {
            int k = r.points().size();
            GpsFix[] fixes = new GpsFix[k];
            RoadEdge[] chosen = new RoadEdge[k];
            long[] nanos = new long[k];
            for (int i = 0; i < k; i++) {
                MatchedPoint p = r.points().get(i);
                fixes[i] = p.fix();
                chosen[i] = p.segment();
                nanos[i] = p.nanos();
            }
            scores.put(r.variant().code(), score(track, r.variant().code(), judge, nearestTrue, fixes, chosen,
                    nanos, points));
        }
        if (withNearest && n > FIRST_JUDGED_INDEX) {
            List<NearestRoadMatcher.Snap> snaps = new NearestRoadMatcher(network).match(trip, FIRST_JUDGED_INDEX);
            int k = snaps.size();
            GpsFix[] fixes = new GpsFix[k];
            RoadEdge[] chosen = new RoadEdge[k];
            long[] nanos = new long[k];
            for (int i = 0; i < k; i++) {
                fixes[i] = snaps.get(i).fix();
                chosen[i] = snaps.get(i).segment();
                nanos[i] = snaps.get(i).nanos();
            }
            scores.put(NEAREST, score(track, NEAREST, judge, nearestTrue, fixes, chosen, nanos, points));
        }
        return new TrackReport(track, scores, points);
    }

    /**
     * Scores the points a matcher was asked: {@code chosen[i]} is the segment of {@code fixes[i]},
     * {@code null} when unmatched.
     */
    static VariantScore score(String track, String matcher, RouteJudge judge, int[] nearestTrue, GpsFix[] fixes,
                              RoadEdge[] chosen, long[] nanos, List<PointScore> points) {
        int judged = 0;
        int unjudged = 0;
        int unmatched = 0;
        int[] counts = new int[Score.values().length];
        for (int i = 0; i < fixes.length; i++) {
            if (fixes[i].index() < FIRST_JUDGED_INDEX) {
                continue; // every matcher is judged on the same points
            }
            if (chosen[i] == null) {
                unmatched++;
            }
            int t = nearestTrue[fixes[i].index()];
            if (t < 0) {
                unjudged++;
                continue;
            }
            judged++;
            Score s = judge.score(fixes[i], t, chosen[i]);
            counts[s.ordinal()]++;
            points.add(new PointScore(track, matcher, fixes[i], chosen[i], s));
        }
        long[] sorted = nanos.clone();
        Arrays.sort(sorted);
        return new VariantScore(judged, unjudged, unmatched, counts[Score.POSITION.ordinal()],
                counts[Score.DIRECTION.ordinal()], counts[Score.WRONG.ordinal()], sorted);
    }
}
