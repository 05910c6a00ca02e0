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
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.EnumSet;
import java.util.Map;
import java.util.stream.Stream;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * Floors on TP's share of judged points on the true route on the 20 drives of
 * {@code ../shared/data/kubicka-more} (drives of the same dataset that no rule of TP was tuned on;
 * 50 MB, so read where the project keeps its shared data, and skipped when it is not there), set
 * a little under what was measured when they were added (in the comment of each row, with
 * Valhalla's Meili 3.9.1 with its defaults on the same judged points).
 */
class MoreDrivesRegressionTest {

    /** The shared data set, beside the checkout or beside the folder of its worktrees. */
    static final Path MORE = Stream.of(Path.of("..", "shared", "data", "kubicka-more"),
                    Path.of("..", "..", "shared", "data", "kubicka-more"))
            .filter(Files::isDirectory).findFirst().orElse(Path.of("..", "shared", "data", "kubicka-more"));

    @ParameterizedTest(name = "track {0}")
    @CsvSource({
        // track, judged, TP online, TP offline floors [%]   measured: online / offline / Valhalla / nearest
        "00000000, 2501, 98.4, 99.7", // 98.72 / 100.00 / 100.00 / 95.64
        "00000007, 1352, 99.2, 99.7", // 99.56 / 100.00 / 96.89 / 99.04
        "00000012, 1606, 99.7, 99.7", // 100.00 / 100.00 / 100.00 / 92.59
        "00000017, 1344, 99.1, 99.7", // 99.41 / 100.00 / 99.85 / 93.16
        "00000023,  456, 97.2, 99.7", // 97.59 / 100.00 / 100.00 / 93.86
        "00000024,  799, 99.5, 99.7", // 99.88 / 100.00 / 100.00 / 95.62
        "00000030,  652, 98.0, 99.7", // 98.31 / 100.00 / 97.85 / 92.79
        "00000036, 1366, 99.7, 99.7", // 100.00 / 100.00 / 100.00 / 98.32
        "00000038, 1285, 99.4, 99.7", // 99.77 / 100.00 / 100.00 / 94.55
        "00000041, 1017, 98.6, 98.7", // 98.92 / 99.02 / 99.31 / 95.67
        "00000047, 1270, 95.2, 95.2", // 95.51 / 95.59 / 95.59 / 92.13
        "00000049, 2640, 99.6, 99.7", // 99.92 / 100.00 / 100.00 / 97.73
        "00000050,  516, 98.5, 99.7", // 98.84 / 100.00 / 100.00 / 97.87
        "00000059, 1029, 99.7, 99.7", // 100.00 / 100.00 / 100.00 / 96.79
        "00000075, 1626, 99.5, 99.5", // 99.81 / 99.81 / 99.63 / 99.51
        "00000076, 1484, 97.3, 99.5", // 97.64 / 99.86 / 97.84 / 87.80
        "00000082, 4266, 89.9, 90.0", // 90.25 / 90.32 / 89.26 / 86.78
        "00000090,  534, 99.3, 99.3", // 99.62 / 99.62 / 99.25 / 94.38
        "00000096, 3125, 99.6, 99.6", // 99.94 / 99.94 / 99.49 / 98.34
        "00000099, 2288, 98.9, 99.7", // 99.21 / 100.00 / 100.00 / 96.24
    })
    void tpKeepsItsShareOnDrivesNoRuleWasTunedOn(String track, int judged, double tpOnline, double tpOffline) {
        Path dir = MORE.resolve(track);
        Assumptions.assumeTrue(Files.isDirectory(dir), "the shared data set is not here: " + dir);
        RoadNetwork network = new OsmReader(RoadProfile.CAR).read(dir.resolve("map.osm"));
        Trajectory trip = new TripReader(TripOptions.defaults()).read(dir.resolve("track.csv"));
        GroundTruth truth = GroundTruth.read(dir.resolve("ground_truth_route.csv"));
        MatchOptions online = MatchOptions.defaults();
        Map<String, VariantScore> s = new Evaluator(online).evaluate(track, network, trip, truth,
                EnumSet.of(Strategy.TP, Strategy.NEAREST)).scores();
        assertEquals(judged, s.get("TP").judged());
        VariantScore tp = ScoreFloors.tpOffline(track, network, trip, truth);
        ScoreFloors.assertAtLeast(tpOnline, s.get("TP"), "TP online");
        ScoreFloors.assertAtLeast(tpOffline, tp, "TP offline");
        assertTrue(tp.goodnessPct() >= s.get("nearest").goodnessPct(), "TP offline never below nearest-road");
    }
}
