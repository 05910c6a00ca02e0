package io.github.stpiwc.eval;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.cli.Main;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.osm.OsmReader;
import io.github.stpiwc.osm.RoadProfile;
import io.github.stpiwc.trajectory.Trajectory;
import io.github.stpiwc.trajectory.TripOptions;
import io.github.stpiwc.trajectory.TripReader;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** One contract, two paths: evaluate's scores equal those of the matches.csv that match writes. */
class MatchesTableContractTest {

    @Test
    void evaluateScoresEqualTheScoresOfMatchesCsv(@TempDir Path out) {
        Path dir = Path.of("data/kubicka/00000072");
        int exit = Main.run(new String[] {"match", "--osm", dir.resolve("map.osm").toString(),
            "--trip", dir.resolve("track.csv").toString(), "--out", out.toString(), "--no-gpx"},
                new PrintWriter(new StringWriter()), new PrintWriter(new StringWriter()));
        assertEquals(0, exit);
        RoadNetwork network = new OsmReader(RoadProfile.CAR).read(dir.resolve("map.osm"));
        Trajectory trip = new TripReader(TripOptions.defaults()).read(dir.resolve("track.csv"));
        GroundTruth truth = GroundTruth.read(dir.resolve("ground_truth_route.csv"));
        Map<String, VariantScore> fromTable = MatchesTableScorer.score(out.resolve("latest").resolve("matches.csv"), network, trip, truth);
        TrackReport direct = new Evaluator(MatchOptions.defaults()).evaluate("72", network, trip, truth,
                Strategy.all());
        assertEquals(direct.scores().keySet(), fromTable.keySet());
        for (String v : direct.scores().keySet()) {
            VariantScore a = direct.scores().get(v);
            VariantScore b = fromTable.get(v);
            assertEquals(a.judged(), b.judged(), v);
            assertEquals(a.unjudged(), b.unjudged(), v);
            assertEquals(a.unmatched(), b.unmatched(), v);
            assertEquals(a.position(), b.position(), v);
            assertEquals(a.direction(), b.direction(), v);
            assertEquals(a.wrong(), b.wrong(), v);
        }
    }
}
