package io.github.stpiwc.report;

import io.github.stpiwc.matching.MatchResult;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.trajectory.Trajectory;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Objects;

/**
 * What one HTML report shows: a trip, the map it was matched on, each variant's result and, when
 * the true route is known, its evaluation.
 *
 * @param title      the report's heading, e.g. the trip's file or track name
 * @param network    the road network the trip was matched on
 * @param trip       the trip, every fix in file order
 * @param results    the result of each variant, in layer order
 * @param evaluation the scores against the true route; {@code null} when there is no ground truth
 */
public record ReportInput(String title, RoadNetwork network, Trajectory trip, Map<Strategy, MatchResult> results,
                          Evaluation evaluation) {

    public ReportInput {
        Objects.requireNonNull(title, "title");
        Objects.requireNonNull(network, "network");
        Objects.requireNonNull(trip, "trip");
        results = Collections.unmodifiableMap(new LinkedHashMap<>(results));
    }

    /** Whether the report carries ground truth: the true route, point scores and the evaluation table. */
    public boolean hasTruth() {
        return evaluation != null;
    }
}
