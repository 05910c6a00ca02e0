package io.github.stpiwc.eval;

import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.tp.TpParameters;
import io.github.stpiwc.trajectory.Trajectory;
import java.util.EnumSet;

/** What the regression floors share: a matcher's share on the true route against its floor, and TP offline's score. */
final class ScoreFloors {

    private ScoreFloors() {
    }

    /** Fails unless {@code s} puts at least {@code floorPct} % of its judged points on the true route. */
    static void assertAtLeast(double floorPct, VariantScore s, String variant) {
        assertTrue(s.goodnessPct() >= floorPct,
                () -> variant + " scored " + s.goodnessPct() + " % on the true route, floor " + floorPct + " %");
    }

    /** TP offline (the best path over the whole trip, the other options the defaults) scored on a trip. */
    static VariantScore tpOffline(String track, RoadNetwork network, Trajectory trip, GroundTruth truth) {
        MatchOptions online = MatchOptions.defaults();
        MatchOptions offline = online.withTp(online.tp().withLag(TpParameters.FULL_LAG));
        return new Evaluator(offline).evaluate(track, network, trip, truth, EnumSet.of(Strategy.TP)).scores().get("TP");
    }
}
