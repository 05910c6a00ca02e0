package io.github.stpiwc.network;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.cli.Main;
import io.github.stpiwc.matching.MatchResult;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.osm.RoadProfile;
import io.github.stpiwc.trajectory.Trajectory;
import io.github.stpiwc.trajectory.TripOptions;
import java.io.IOException;
import java.io.InputStream;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.EnumSet;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.jgrapht.graph.Multigraph;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The JGraphT graph is built only when asked for, and is then the graph the network was once built with. */
class GraphOnDemandTest {

    private static final Path MAP = Path.of("data/kubicka/00000006/map.osm");
    private static final Path TRIP = Path.of("data/kubicka/00000006/track.csv");

    /**
     * The graph written by the loader before the network was held in arrays, for the same map:
     * vertices (OSM id, degree) and edges (way id, segment index, source and target OSM ids), in
     * the graph's own iteration order.
     */
    private static List<String> recordedGraph() throws IOException {
        try (InputStream in = GraphOnDemandTest.class.getResourceAsStream("00000006_graph.txt")) {
            return new String(in.readAllBytes(), StandardCharsets.UTF_8).lines().toList();
        }
    }

    private static List<String> describe(Multigraph<RoadNode, RoadEdge> g) {
        List<String> out = new ArrayList<>();
        out.add("# " + g.vertexSet().size() + " vertices, " + g.edgeSet().size() + " edges");
        for (RoadNode v : g.vertexSet()) {
            out.add("v " + v.osmId() + " " + g.degreeOf(v));
        }
        for (RoadEdge e : g.edgeSet()) {
            out.add("e " + e.wayId() + " " + e.segmentIndex() + " " + g.getEdgeSource(e).osmId() + " "
                    + g.getEdgeTarget(e).osmId());
        }
        return out;
    }

    @Test
    void theGraphBuiltOnDemandEqualsTheOneTheLoaderUsedToBuild() throws IOException {
        RoadNetwork n = MapMatching.loadNetwork(MAP, RoadProfile.CAR).network();
        Multigraph<RoadNode, RoadEdge> g = n.graph();
        List<String> recorded = recordedGraph();
        List<String> now = describe(g);
        for (int i = 0; i < Math.min(recorded.size(), now.size()); i++) {
            assertEquals(recorded.get(i), now.get(i), "line " + (i + 1) + " of 00000006_graph.txt");
        }
        assertEquals(recorded.size(), now.size());
        // its vertices and edges are the network's own objects, ends included
        for (RoadEdge e : n.edges()) {
            assertSame(e.first(), g.getEdgeSource(e));
            assertSame(e.second(), g.getEdgeTarget(e));
        }
        assertEquals(List.copyOf(g.vertexSet()), n.nodes());
    }

    @Test
    void matchingWithEveryStrategyNeverBuildsTheGraph() {
        RoadNetwork n = MapMatching.loadNetwork(MAP, RoadProfile.CAR).network();
        assertFalse(n.graphBuilt(), "loading built the graph");
        Trajectory trip = MapMatching.readTrip(TRIP, TripOptions.defaults());
        Map<Strategy, MatchResult> results = MapMatching.match(n, trip, EnumSet.allOf(Strategy.class),
                MatchOptions.defaults());
        assertEquals(Strategy.values().length, results.size());
        n.nearestSegment(trip.fixes().get(0).latDeg(), trip.fixes().get(0).lonDeg(), 10);
        for (SegmentIndex index : SegmentIndex.values()) {
            n.visitSegments(-180, -90, 180, 90, index, e -> { });
        }
        assertFalse(n.graphBuilt(), "matching built the graph");
        n.graph();
        assertTrue(n.graphBuilt());
    }

    @Test
    void threadsAskingAtOnceGetOneGraph() throws Exception {
        RoadNetwork n = MapMatching.loadNetwork(MAP, RoadProfile.CAR).network();
        ExecutorService pool = Executors.newFixedThreadPool(4);
        try {
            List<Callable<Multigraph<RoadNode, RoadEdge>>> asks = new ArrayList<>();
            for (int i = 0; i < 8; i++) {
                asks.add(n::graph);
            }
            List<Future<Multigraph<RoadNode, RoadEdge>>> graphs = pool.invokeAll(asks);
            for (Future<Multigraph<RoadNode, RoadEdge>> g : graphs) {
                assertSame(graphs.get(0).get(), g.get());
            }
            assertEquals(n.edges().size(), graphs.get(0).get().edgeSet().size());
        } finally {
            pool.shutdown();
        }
    }

    private static int run(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int code = Main.run(args, new PrintWriter(out), new PrintWriter(err));
        assertEquals(0, code, String.join(" ", args) + ": " + err);
        return code;
    }

    @Test
    void matchEvaluateAndBenchBuildNoGraphAndNetworkBuildsOne(@TempDir Path tmp) {
        int before = RoadNetwork.GRAPHS_BUILT.get();
        run("match", "--osm", MAP.toString(), "--trip", TRIP.toString(), "--variant", "all,nearest", "--out",
                tmp.resolve("match").toString());
        run("evaluate", "--osm", MAP.toString(), "--trip", TRIP.toString(), "--truth",
                "data/kubicka/00000006/ground_truth_route.csv");
        run("bench", "--osm", MAP.toString(), "--trip", TRIP.toString(), "--load-runs", "1", "--warmup", "0",
                "--passes", "1", "--full-scan-points", "3", "--variant", "all,nearest");
        assertEquals(before, RoadNetwork.GRAPHS_BUILT.get(), "a command other than network built the graph");
        run("network", "--osm", MAP.toString());
        assertEquals(before + 1, RoadNetwork.GRAPHS_BUILT.get());
    }
}
