package io.github.stpiwc.tp;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.matching.MatchLoop;
import io.github.stpiwc.matching.MatchResult;
import io.github.stpiwc.matching.MatchedPoint;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.osm.OsmReader;
import io.github.stpiwc.osm.RoadProfile;
import io.github.stpiwc.trajectory.Trajectory;
import io.github.stpiwc.trajectory.TripOptions;
import io.github.stpiwc.trajectory.TripReader;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * TP on OSRM's map-matching scenarios (data/osrm-scenarios): the node sequence of the matched
 * segments, in travel order, equals the one OSRM's test expects, online and offline.
 */
class OsrmScenariosTest {

    private static final Path SCENARIOS = Path.of("data/osrm-scenarios/scenarios");

    private static Path scenario(String prefix) throws IOException {
        try (Stream<Path> s = Files.list(SCENARIOS)) {
            return s.filter(p -> p.getFileName().toString().startsWith(prefix)).findFirst().orElseThrow();
        }
    }

    private static MatchResult tp(Path dir, String traceFile, String lag) {
        RoadNetwork n = new OsmReader(RoadProfile.CAR).read(dir.resolve("map.osm"));
        Trajectory trip = new TripReader(TripOptions.defaults()).read(dir.resolve(traceFile));
        MatchOptions o = MatchOptions.defaults();
        o = o.withTp(o.tp().withLag(lag.equals("full") ? TpParameters.FULL_LAG : Integer.parseInt(lag)));
        return MatchLoop.run(new TopologyMatcher(n, o.tp(), o.stp()), trip);
    }

    /**
     * The nodes of the matched segments in travel order: consecutive points on one segment count
     * once, and a node shared by consecutive segments once.
     */
    private static List<Long> nodeSequence(MatchResult r) {
        List<Long> out = new ArrayList<>();
        MatchedPoint previous = null;
        for (MatchedPoint p : r.points()) {
            if (p.isMatched() && (previous == null || p.segment() != previous.segment()
                    || p.source() != previous.source())) {
                previous = p;
                for (long id : new long[] {p.source().osmId(), p.target().osmId()}) {
                    if (out.isEmpty() || out.get(out.size() - 1) != id) {
                        out.add(id);
                    }
                }
            }
        }
        return out;
    }

    private static List<Long> expected(Path dir, int caseIndex) throws IOException {
        JsonNode ids = new ObjectMapper().readTree(dir.resolve("expected.json").toFile())
                .get("cases").get(caseIndex).get("expected").get("matchings_node_ids").get(0);
        List<Long> out = new ArrayList<>();
        ids.forEach(n -> out.add(n.asLong()));
        return out;
    }

    @ParameterizedTest(name = "{0} {1}, lag {3}")
    @CsvSource({
        "08_, trace_00_dcba.csv, 0, 2", "08_, trace_00_dcba.csv, 0, full",
        "09_, trace_00_dcba.csv, 0, 2", "09_, trace_00_dcba.csv, 0, full",
        "09_, trace_01_efgh.csv, 1, 2", "09_, trace_01_efgh.csv, 1, full",
        "07_, trace_00_afcde.csv, 0, 2", "07_, trace_00_afcde.csv, 0, full",
    })
    void onewaysAndDistortionGiveTheExpectedNodeSequence(String prefix, String trace, int caseIndex, String lag)
            throws IOException {
        Path dir = scenario(prefix);
        MatchResult r = tp(dir, trace, lag);
        assertTrue(r.points().stream().allMatch(MatchedPoint::isMatched), "every point matched");
        assertEquals(expected(dir, caseIndex), nodeSequence(r));
    }

    @ParameterizedTest(name = "lag {0}")
    @CsvSource({"2", "full"})
    void outlierWithNoCandidateIsUnmatchedAndTheRestFollowTheRoad(String lag) throws IOException {
        // trace a, b, 1, d: point 1 lies 200 m off the only road; OSRM matches a .. d around it
        Path dir = scenario("00_");
        MatchResult r = tp(dir, "trace_00_ab1d.csv", lag);
        List<MatchedPoint> p = r.points();
        assertEquals(4, p.size());
        assertFalse(p.get(2).isMatched(), "the outlier has no candidate");
        assertTrue(p.get(0).isMatched() && p.get(1).isMatched() && p.get(3).isMatched());
        List<Long> nodes = nodeSequence(r);
        List<Long> want = expected(dir, 0);
        assertEquals(want.get(0), nodes.get(0));
        assertEquals(want.get(want.size() - 1), nodes.get(nodes.size() - 1));
        for (MatchedPoint m : p) {
            assertTrue(!m.isMatched() || m.segment().wayId() == 1000, "on way abcd");
        }
        assertEquals(0, r.restarts(), "the path goes on around the outlier");
    }

    @ParameterizedTest(name = "lag {0}")
    @CsvSource({"2", "full"})
    void hugeGapInTheCoordinatesIsBridgedAlongTheRoad(String lag) throws IOException {
        Path dir = scenario("19_");
        MatchResult r = tp(dir, "trace_00_abcdefjk.csv", lag);
        assertTrue(r.points().stream().allMatch(MatchedPoint::isMatched));
        Set<Long> expectedNodes = Set.copyOf(expected(dir, 0));
        for (MatchedPoint m : r.points()) {
            assertTrue(expectedNodes.contains(m.source().osmId()) || expectedNodes.contains(m.target().osmId()),
                    "point " + m.fix().index() + " on " + m.segment());
        }
    }
}
