package io.github.stpiwc.report;

import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.eval.Evaluator;
import io.github.stpiwc.eval.GroundTruth;
import io.github.stpiwc.eval.TrackReport;
import io.github.stpiwc.matching.MatchResult;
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

/** A recorded trip of the Kubička data set, matched with every variant and evaluated, as the tests share it. */
final class RecordedTrip {

    /** The bundled track folder the report tests use. */
    static final Path TRACK_51 = Path.of("data", "kubicka", "00000051");

    final String name;
    final RoadNetwork network;
    final Trajectory trip;
    final GroundTruth truth;
    final Map<Strategy, MatchResult> results;
    final TrackReport evaluation;

    private RecordedTrip(Path folder) {
        name = folder.getFileName().toString();
        network = new OsmReader(RoadProfile.CAR).read(folder.resolve("map.osm"));
        trip = new TripReader(TripOptions.defaults()).read(folder.resolve("track.csv"));
        truth = GroundTruth.read(folder.resolve("ground_truth_route.csv"));
        MatchOptions options = MatchOptions.defaults();
        Map<Strategy, MatchResult> scored = MapMatching.match(network, trip, EnumSet.allOf(Strategy.class), options);
        evaluation = new Evaluator(options).evaluate(name, network, trip, truth, scored);
        scored.remove(Strategy.NEAREST);
        results = scored;
    }

    private static RecordedTrip track51;

    /** Track 00000051 (984 points, 3,699 segments), loaded once. */
    static synchronized RecordedTrip track51() {
        if (track51 == null) {
            track51 = new RecordedTrip(TRACK_51);
        }
        return track51;
    }

    /** A recorded track folder, loaded afresh. */
    static RecordedTrip load(Path folder) {
        return new RecordedTrip(folder);
    }

    private ReportPage pageWithTruth;

    /** The report with ground truth, rendered once. */
    synchronized ReportPage pageWithTruth() {
        if (pageWithTruth == null) {
            pageWithTruth = ReportPage.render(withTruth());
        }
        return pageWithTruth;
    }

    /** The report input with ground truth, as {@code evaluate --html} builds it. */
    ReportInput withTruth() {
        return new ReportInput(name, network, trip, results, new Evaluation(truth, evaluation));
    }

    /** The report input without ground truth, as {@code match --html} builds it. */
    ReportInput withoutTruth() {
        return new ReportInput(name, network, trip, results, null);
    }
}
