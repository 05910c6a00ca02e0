package io.github.stpiwc.eval;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.osm.OsmReader;
import io.github.stpiwc.osm.RoadProfile;
import io.github.stpiwc.trajectory.Trajectory;
import io.github.stpiwc.trajectory.TripOptions;
import io.github.stpiwc.trajectory.TripReader;
import java.nio.file.Path;
import java.util.EnumSet;
import java.util.Map;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * Floors on the share of judged points on the true route (spec section 11), per recorded trip and
 * variant, set a little under what the variants measured when this test was written (the measured
 * value is in the comment of each row), so that a regression fails the build. TP's rose on 00000006,
 * 00000072 and 00000085 (from 99.59 / 99.86, 81.18 / 81.18 and 99.08 / 99.63) when its fixed 60 s
 * limits gave way: a stop is followed however long it lasts, a gap restarts only what cannot be driven.
 */
class RecordedTripsRegressionTest {

    @ParameterizedTest(name = "track {0}")
    @CsvSource({
        // track, judged, S0, GV, AV, iwc, TP online, TP offline floors [%]
        //                                measured: S0 / GV / AV / iwc / TP online / TP offline
        "00000006, 1448, 98.4, 98.6, 98.7, 98.9, 99.5, 99.9", // 98.69 / 98.90 / 99.03 / 99.17 / 99.72 / 100
        "00000026,  359, 95.2, 96.6, 97.2, 97.4, 98.8, 99.7", // 95.54 / 96.94 / 97.49 / 97.77 / 99.16 / 100
        "00000051,  982, 97.5, 98.2, 99.0, 98.7, 99.7, 99.7", // 97.86 / 98.57 / 99.29 / 99.08 / 100 / 100
        "00000072,  967, 75.1, 74.8, 80.8, 74.2, 99.7, 99.7", // 75.49 / 75.18 / 81.18 / 74.56 / 100 / 100
        "00000085, 1084, 96.0, 96.1, 95.5, 95.1, 98.9, 99.5", // 96.31 / 96.40 / 95.85 / 95.48 / 99.17 / 99.72
    })
    void variantsKeepTheirShareOnTheTrueRoute(String track, int judged, double s0, double gv, double av, double iwc,
                                              double tpOnline, double tpOffline) {
        Path dir = Path.of("data/kubicka", track);
        RoadNetwork network = new OsmReader(RoadProfile.CAR).read(dir.resolve("map.osm"));
        Trajectory trip = new TripReader(TripOptions.defaults()).read(dir.resolve("track.csv"));
        GroundTruth truth = GroundTruth.read(dir.resolve("ground_truth_route.csv"));
        MatchOptions online = MatchOptions.defaults();
        Map<String, VariantScore> s = new Evaluator(online).evaluate(track, network, trip, truth,
                EnumSet.allOf(Strategy.class)).scores();
        assertEquals(judged, s.get("iwc").judged());
        assertEquals(judged, s.get("TP").judged(), "every matcher is judged on the same points");
        ScoreFloors.assertAtLeast(s0, s.get("S0"), "S0");
        ScoreFloors.assertAtLeast(gv, s.get("GV"), "GV");
        ScoreFloors.assertAtLeast(av, s.get("AV"), "AV");
        ScoreFloors.assertAtLeast(iwc, s.get("iwc"), "iwc");
        ScoreFloors.assertAtLeast(tpOnline, s.get("TP"), "TP online");
        assertTrue(s.get("TP").goodnessPct() >= s.get("nearest").goodnessPct(), "TP never below nearest-road");
        VariantScore tp = ScoreFloors.tpOffline(track, network, trip, truth);
        ScoreFloors.assertAtLeast(tpOffline, tp, "TP offline");
    }
}
