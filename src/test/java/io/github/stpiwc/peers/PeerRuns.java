package io.github.stpiwc.peers;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.matching.MatchResult;
import io.github.stpiwc.matching.MatchedPoint;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.osm.RoadProfile;
import io.github.stpiwc.tp.TpParameters;
import io.github.stpiwc.trajectory.GpsFix;
import io.github.stpiwc.trajectory.Trajectory;
import io.github.stpiwc.trajectory.TripOptions;
import java.net.URISyntaxException;
import java.net.URL;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;

/**
 * Runs a drawn peer case through the library's way in ({@link MapMatching}) and states what the
 * peers expect in terms our matcher can show: it picks one segment per fix and routes nothing
 * between fixes, so a peer's expected road sequence is compared with the sequence of distinct
 * consecutive roads of the matched fixes.
 */
final class PeerRuns {

    /** A fix this near a road is taken to lie on it [m]. */
    static final double ON_ROAD_M = 5;

    private static final Map<Path, RoadNetwork> NETWORKS = new ConcurrentHashMap<>();
    private static final Map<Path, DrawnMap> MAPS = new ConcurrentHashMap<>();

    private PeerRuns() {
    }

    /** TP offline (the best path over the whole trip) or online (the default lag of 2 points). */
    enum Mode {
        OFFLINE, ONLINE;

        MatchOptions options() {
            return this == OFFLINE
                    ? MatchOptions.defaults().withTp(TpParameters.defaults().withLag(TpParameters.FULL_LAG))
                    : MatchOptions.defaults();
        }
    }

    /** One match of a drawn trace on its drawn map. */
    record Run(MatchResult result, DrawnMap map, Trajectory trip) {

        List<MatchedPoint> points() {
            return result.points();
        }

        /** The road names of the matched fixes, consecutive repeats dropped. */
        List<String> roads() {
            return collapse(points().stream().filter(MatchedPoint::isMatched).map(p -> p.segment().name()).toList());
        }

        /** Whether fix i is matched as driven in its way's node order. */
        boolean inWayOrder(int i) {
            MatchedPoint p = points().get(i);
            return p.source().equals(p.segment().first());
        }

        /** The matched road of fix i, or null when it was not matched. */
        String roadOf(int i) {
            MatchedPoint p = points().get(i);
            return p.isMatched() ? p.segment().name() : null;
        }
    }

    static Run run(String peer, String map, String trace, Mode mode) {
        Path osm = resource(peer + "/" + map + ".osm");
        RoadNetwork network = NETWORKS.computeIfAbsent(osm,
                p -> MapMatching.loadNetwork(p, RoadProfile.CAR).network());
        DrawnMap drawn = MAPS.computeIfAbsent(osm, DrawnMap::read);
        Trajectory trip = MapMatching.readTrip(resource(peer + "/" + trace + ".csv"), TripOptions.defaults());
        MatchResult result = MapMatching.match(network, trip, Strategy.TP, mode.options());
        assertEquals(trip.size(), result.points().size(), "TP answers every fix");
        return new Run(result, drawn, trip);
    }

    /** Dense traces: the matched roads are the peer's expected roads, in its order. */
    static void assertRoads(List<String> expected, Run run) {
        assertEquals(collapse(expected), run.roads(), "roads of the matched fixes");
    }

    /**
     * Sparse traces, whose expected path has roads no fix lies on: the matched roads appear in the
     * peer's order as a subsequence of its path, and every road of the path that a fix lies on
     * (within {@link #ON_ROAD_M}) is matched. Our matcher routes nothing between fixes, so this is
     * what it can show of the roads between them.
     */
    static void assertAlongPath(List<String> expectedPath, Run run) {
        List<String> path = collapse(expectedPath);
        List<String> matched = run.roads();
        int k = 0;
        for (String road : matched) {
            while (k < path.size() && !path.get(k).equals(road)) {
                k++;
            }
            assertTrue(k < path.size(), "matched roads " + matched + " are not a subsequence of the peer's path "
                    + path);
            k++;
        }
        Set<String> required = new LinkedHashSet<>();
        for (String road : path) {
            for (GpsFix f : run.trip().fixes()) {
                if (run.map().distanceM(road, f.latDeg(), f.lonDeg()) <= ON_ROAD_M) {
                    required.add(road);
                }
            }
        }
        assertTrue(Set.copyOf(matched).containsAll(required), "roads with a fix on them " + required
                + " are all matched, got " + matched);
    }

    static List<String> collapse(List<String> roads) {
        List<String> out = new ArrayList<>();
        for (String r : roads) {
            if (out.isEmpty() || !out.get(out.size() - 1).equals(r)) {
                out.add(r);
            }
        }
        return out;
    }

    static Path resource(String name) {
        URL url = PeerRuns.class.getResource(name);
        if (url == null) {
            throw new IllegalArgumentException("no peer fixture " + name);
        }
        try {
            return Path.of(url.toURI());
        } catch (URISyntaxException e) {
            throw new IllegalStateException(e);
        }
    }
}
