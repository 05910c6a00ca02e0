package io.github.stpiwc.eval;

import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.osm.OsmReader;
import io.github.stpiwc.osm.RoadProfile;
import io.github.stpiwc.trajectory.GpsFix;
import io.github.stpiwc.trajectory.Trajectory;
import io.github.stpiwc.trajectory.TripOptions;
import io.github.stpiwc.trajectory.TripReader;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.EnumSet;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * Floors on TP's share of judged points on the true route when a recorded 1 Hz trip keeps one fix
 * in K (one a minute or a minute and a half, as fleets record), as {@code ../shared/tools/subsample.py} keeps them;
 * set a little under what was measured when this test was written (in the comment of each row).
 * With the former rules (a time gap over 60 s restarted the path, a stop was followed for 60 s at
 * most) TP fell to the figures in brackets.
 */
class SparseSamplingRegressionTest {

    @ParameterizedTest(name = "track {0}, one fix in {1}")
    @CsvSource({
        // track, K, TP online, TP offline floors [%]   measured: online / offline (former rules: online / offline)
        "00000072,  60, 99, 99", // 100 / 100 (80.00 / 80.00), nearest 73.33
        "00000072,  90, 99, 99", // 100 / 100 (77.78 / 77.78 with the 60 s gap rule alone), nearest 77.78
        "00000085,  90, 99, 99", // 100 / 100 (81.82 / 81.82 with the 60 s gap rule alone), nearest 100
    })
    void tpKeepsItsPathAcrossTheGapsOfSparseSampling(String track, int k, double tpOnline, double tpOffline) {
        Path dir = Path.of("data/kubicka", track);
        RoadNetwork network = new OsmReader(RoadProfile.CAR).read(dir.resolve("map.osm"));
        Trajectory trip = everyKth(new TripReader(TripOptions.defaults()).read(dir.resolve("track.csv")), k);
        GroundTruth truth = GroundTruth.read(dir.resolve("ground_truth_route.csv"));
        MatchOptions online = MatchOptions.defaults();
        Map<String, VariantScore> s = new Evaluator(online).evaluate(track, network, trip, truth,
                EnumSet.of(Strategy.TP, Strategy.NEAREST)).scores();
        VariantScore tp = ScoreFloors.tpOffline(track, network, trip, truth);
        ScoreFloors.assertAtLeast(tpOnline, s.get("TP"), "TP online");
        ScoreFloors.assertAtLeast(tpOffline, tp, "TP offline");
        assertTrue(tp.goodnessPct() >= s.get("nearest").goodnessPct(), "TP offline never below nearest-road");
    }

    /** The trip's fixes 0, k, 2k, ... renumbered in order. */
    static Trajectory everyKth(Trajectory trip, int k) {
        List<GpsFix> kept = new ArrayList<>();
        for (int i = 0; i < trip.size(); i += k) {
            GpsFix f = trip.fixes().get(i);
            kept.add(new GpsFix(kept.size(), f.time(), f.latDeg(), f.lonDeg(), f.speedMps(), f.line()));
        }
        return new Trajectory(trip.source(), kept, trip.skippedRows());
    }
}
