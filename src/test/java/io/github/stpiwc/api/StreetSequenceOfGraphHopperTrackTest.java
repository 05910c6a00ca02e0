package io.github.stpiwc.api;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.stpiwc.matching.MatchResult;
import io.github.stpiwc.matching.MatchStatus;
import io.github.stpiwc.matching.MatchedPoint;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.osm.OsmReader;
import io.github.stpiwc.osm.RoadProfile;
import io.github.stpiwc.trajectory.Trajectory;
import io.github.stpiwc.trajectory.TripOptions;
import io.github.stpiwc.trajectory.TripReader;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

/**
 * A real OSM extract and track from GraphHopper's map-matching tests (its issue 70, Novi Sad):
 * every matcher drives the three streets GraphHopper's test expects, in that order.
 */
class StreetSequenceOfGraphHopperTrackTest {

    private static final Path DIR = Path.of("data/graphhopper/issue-70");

    @Test
    void noviSadTrackFollowsTheThreeStreetsGraphHopperExpects() {
        RoadNetwork network = new OsmReader(RoadProfile.CAR).read(DIR.resolve("issue-70.osm"));
        Trajectory trip = new TripReader(TripOptions.defaults()).read(DIR.resolve("issue-70.gpx"));
        Map<Strategy, MatchResult> results = MapMatching.match(network, trip, Strategy.all(), MatchOptions.defaults());
        assertEquals(Strategy.all(), results.keySet());
        for (MatchResult r : results.values()) {
            List<String> streets = new ArrayList<>();
            for (MatchedPoint p : r.points()) {
                assertEquals(MatchStatus.MATCHED, p.status(), r.strategy() + " point " + p.fix().index());
                String name = p.segment().name();
                if (streets.isEmpty() || !streets.get(streets.size() - 1).equals(name)) {
                    streets.add(name);
                }
            }
            assertEquals(List.of("Милана Видака", "Бранка Радичевића", "Здравка Челара"), streets,
                    r.strategy().code());
        }
    }
}
