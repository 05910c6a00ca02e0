package io.github.stpiwc.tp;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.Fixtures;
import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.network.RoadNode;
import io.github.stpiwc.network.RoutingGraph;
import io.github.stpiwc.network.TurnRestrictions;
import io.github.stpiwc.osm.RoadProfile;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.PriorityQueue;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The router's searches, whose buffers hold only what a search reaches, against a plain Dijkstra
 * with arrays the size of the network (how the router searched before), on the sample map as it is
 * and with turn restrictions added at its junctions: the same distances, and paths that are drives
 * of that length.
 */
class RoadRouterTest {

    private static final double BOUND_M = 900;

    @Test
    void withoutTurnRestrictionsTheDistancesAreThoseOfAPlainDijkstra() {
        RoadNetwork n = MapMatching.loadNetwork(Fixtures.SAMPLE_OSM, RoadProfile.CAR).network();
        assertTrue(n.turnRestrictions().isEmpty());
        compare(n);
    }

    @Test
    void withTurnRestrictionsTheDistancesAreThoseOfAPlainEdgeBasedDijkstra(@TempDir Path tmp) throws Exception {
        RoadNetwork n = withRestrictions(tmp);
        assertTrue(n.turnRestrictions().applied() > 50, "restrictions applied: " + n.turnRestrictions().applied());
        compare(n);
    }

    @Test
    void aSearchThatReachesTheWholeMapGrowsItsBuffersAndForgetsThemForTheNext() {
        RoadNetwork n = MapMatching.loadNetwork(Fixtures.SAMPLE_OSM, RoadProfile.CAR).network();
        RoutingGraph g = n.routingGraph();
        wholeMapThenNothing(g, new RoadRouter(g)); // the thread's slots: dense on a map this size
        wholeMapThenNothing(g, new RoadRouter(g, new SearchSlots())); // hashed, as on a region's map
    }

    @Test
    void theDenseAndTheHashedSlotsFindTheSameDrives() {
        RoadNetwork n = MapMatching.loadNetwork(Fixtures.SAMPLE_OSM, RoadProfile.CAR).network();
        RoutingGraph g = n.routingGraph();
        RoadRouter dense = new RoadRouter(g, new SearchSlots(g.nodes()));
        RoadRouter hashed = new RoadRouter(g, new SearchSlots());
        int compared = 0;
        for (int source = 0; source < g.nodes(); source += 97) {
            dense.searchFrom(source, -1, BOUND_M);
            hashed.searchFrom(source, -1, BOUND_M);
            for (int v = 0; v < g.nodes(); v++) {
                assertEquals(hashed.distanceM(v), dense.distanceM(v), "node " + v + " from " + source);
                assertArrayEquals(hashed.pathTo(v), dense.pathTo(v), "node " + v + " from " + source);
                compared += hashed.pathTo(v) == null ? 0 : 1;
            }
        }
        assertTrue(compared > 1000, "drives compared: " + compared);
    }

    @Test
    void routersOnOneThreadShareItsSlotsAndEachReadsItsOwnLastSearch() {
        RoadNetwork n = MapMatching.loadNetwork(Fixtures.SAMPLE_OSM, RoadProfile.CAR).network();
        RoutingGraph g = n.routingGraph();
        RoadRouter a = new RoadRouter(g);
        RoadRouter b = new RoadRouter(g);
        a.searchFrom(0, -1, BOUND_M);
        double[] fromZero = new double[g.nodes()];
        for (int v = 0; v < g.nodes(); v++) {
            fromZero[v] = a.distanceM(v);
        }
        b.searchFrom(g.nodes() / 2, -1, BOUND_M);
        a.searchFrom(0, -1, BOUND_M);
        for (int v = 0; v < g.nodes(); v++) {
            assertEquals(fromZero[v], a.distanceM(v), "node " + v);
        }
        assertSame(SearchSlots.ofThread(g, false), SearchSlots.ofThread(g, false), "one set of slots a thread");
    }

    private static void wholeMapThenNothing(RoutingGraph g, RoadRouter r) {
        r.searchFrom(0, -1, 1e7);
        double[] whole = dijkstra(g, 0, 1e7);
        int reached = 0;
        for (int v = 0; v < g.nodes(); v++) {
            assertEquals(whole[v], r.distanceM(v), 1e-9, "node " + v);
            reached += whole[v] < Double.POSITIVE_INFINITY ? 1 : 0;
        }
        assertTrue(reached > 1000, "reached " + reached);
        r.searchFrom(0, -1, 0);
        assertEquals(0, r.distanceM(0));
        for (int v = 1; v < g.nodes(); v++) {
            if (whole[v] > 0) {
                assertEquals(Double.POSITIVE_INFINITY, r.distanceM(v), "node " + v + " beyond a bound of 0");
                assertNull(r.pathTo(v));
            }
        }
    }

    @Test
    void aUTurnAtANodeCostsItsLengthAtTheSourceAndAtTheTargetAndNoMore() {
        RoadNetwork n = MapMatching.loadNetwork(Fixtures.SAMPLE_OSM, RoadProfile.CAR).network();
        RoutingGraph g = n.routingGraph();
        RoadRouter free = new RoadRouter(g);
        RoadRouter priced = new RoadRouter(g, 25, 0);
        int dearer = 0;
        for (int k = 0; k < 40; k++) {
            RoadEdge arrivedOn = n.edges().get((int) ((long) k * 7919 % n.edges().size()));
            if (arrivedOn.isOneway()) {
                continue;
            }
            int source = arrivedOn.second().index();
            free.searchFrom(source, arrivedOn.index(), BOUND_M);
            priced.searchFrom(source, arrivedOn.index(), BOUND_M + 50);
            for (RoadEdge e : n.edges()) {
                for (RoadNode entry : new RoadNode[] {e.first(), e.second()}) {
                    double a = free.distanceToEnter(entry.index(), e.index());
                    if (a == Double.POSITIVE_INFINITY) {
                        continue;
                    }
                    double b = priced.distanceToEnter(entry.index(), e.index());
                    assertTrue(b >= a - 1e-9 && b <= a + 50 + 1e-9, "entering " + e.index() + ": " + a + " then " + b);
                    dearer += b > a + 1e-9 ? 1 : 0;
                }
            }
        }
        assertTrue(dearer > 0, "some drives turn back at a node");
    }

    /**
     * A junction J at the origin: a road from the west W (100 m) on to the east E (100 m), a side road
     * to the north N (100 m), and beyond E and N one more segment each, so E and N are no junctions.
     */
    private static RoadNetwork junctionAtTheOrigin() {
        return new io.github.stpiwc.Plane().node(1, -100, 0).node(2, 0, 0).node(3, 100, 0).node(4, 0, 100)
                .node(5, 200, 0).node(6, 0, 200)
                .way(1, io.github.stpiwc.network.Oneway.NO, 1, 2, 3, 5)
                .way(2, io.github.stpiwc.network.Oneway.NO, 2, 4, 6).network();
    }

    private static RoadEdge segment(RoadNetwork n, long a, long b) {
        for (RoadEdge e : n.edges()) {
            if ((e.first().osmId() == a && e.second().osmId() == b) || (e.first().osmId() == b && e.second().osmId() == a)) {
                return e;
            }
        }
        throw new AssertionError("no segment " + a + "-" + b);
    }

    private static int node(RoadNetwork n, long id) {
        return n.nodes().stream().filter(v -> v.osmId() == id).findFirst().orElseThrow().index();
    }

    @Test
    void aTurnAtAJunctionCostsItsAngleAndStraightOnOrOffAJunctionNothing() {
        RoadNetwork n = junctionAtTheOrigin();
        RoutingGraph g = n.routingGraph();
        int w = node(n, 1);
        int j = node(n, 2);
        int e = node(n, 3);
        int north = node(n, 4);
        double rightAngle = TpProbabilities.turnCostM(200, Math.PI / 2); // 23.4 m
        RoadRouter r = new RoadRouter(g, 10, 200);
        // at J, arrived from the west: on east straight, north by a right angle, back west by a U-turn
        r.searchFrom(j, segment(n, 1, 2).index(), 1000);
        assertEquals(0, r.distanceToEnter(j, segment(n, 2, 3).index()), 1e-9);
        assertEquals(rightAngle, r.distanceToEnter(j, segment(n, 2, 4).index()), 1e-4); // bearings are floats
        assertEquals(10, r.distanceToEnter(j, segment(n, 1, 2).index()), 1e-9, "the node U-turn's price");
        assertEquals(100, r.distanceToEnter(e, segment(n, 3, 5).index()), 1e-6, "E is no junction");
        assertEquals(100 + rightAngle, r.distanceToEnter(north, segment(n, 4, 6).index()), 1e-4);
        // from W: the turn at J priced inside the search, and the path the same
        r.searchFrom(w, -1, 1000);
        assertEquals(200 + rightAngle, r.distanceToEnter(north, segment(n, 4, 6).index()), 1e-4);
        assertEquals(200, r.distanceToEnter(e, segment(n, 3, 5).index()), 1e-6);
        assertEquals(2, r.pathToEnter(north, segment(n, 4, 6).index()).length);
        // without a turn cost the same drive costs its length
        RoadRouter free = new RoadRouter(g, 10, 0);
        free.searchFrom(w, -1, 1000);
        assertEquals(200, free.distanceToEnter(north, segment(n, 4, 6).index()), 1e-6);
    }

    @Test
    void aTurnCostMakesTheStraighterOfTwoDrivesTheShorter() {
        // from W to X (301, 0) through junctions J (0, 0) and K (300, 0): bending gently by (150, 60),
        // 323.1 m, or 10 m to the south and back, 320 m with a right angle at J and another at K
        RoadNetwork n = new io.github.stpiwc.Plane().node(1, -100, 0).node(2, 0, 0).node(8, 150, 60)
                .node(3, 300, 0).node(7, 301, 0).node(6, 400, 0).node(4, 0, -10).node(5, 300, -10)
                .way(1, io.github.stpiwc.network.Oneway.NO, 1, 2, 8, 3, 7, 6)
                .way(2, io.github.stpiwc.network.Oneway.NO, 2, 4, 5, 3).network();
        RoutingGraph g = n.routingGraph();
        int w = node(n, 1);
        int x = node(n, 7);
        int out = segment(n, 7, 6).index();
        RoadRouter free = new RoadRouter(g, 10, 0);
        free.searchFrom(w, -1, 2000);
        assertEquals(5, free.pathToEnter(x, out).length, "by the south: W-J, J-4, 4-5, 5-K, K-X");
        assertEquals(100 + 320 + 1, free.distanceToEnter(x, out), 0.01); // lengths on the sphere
        RoadRouter priced = new RoadRouter(g, 10, 200);
        priced.searchFrom(w, -1, 2000);
        assertEquals(4, priced.pathToEnter(x, out).length, "by the bend: W-J, J-8, 8-K, K-X");
        double bend = TpProbabilities.turnCostM(200, Math.atan2(60, 150)); // 2.3 m, at J and at K
        assertEquals(100 + 2 * Math.hypot(150, 60) + 1 + 2 * bend, priced.distanceToEnter(x, out), 0.01);
    }

    /** From nodes spread over the map, each arriving on one of its segments: distances and paths. */
    private static void compare(RoadNetwork n) {
        RoutingGraph g = n.routingGraph();
        compare(n, g, new RoadRouter(g)); // the thread's slots: dense on a map this size
        compare(n, g, new RoadRouter(g, new SearchSlots())); // hashed, as on a region's map
    }

    private static void compare(RoadNetwork n, RoutingGraph g, RoadRouter r) {
        List<RoadEdge> edges = n.edges();
        int checked = 0;
        for (int k = 0; k < 40; k++) {
            RoadEdge arrivedOn = edges.get((int) ((long) k * 7919 % edges.size()));
            int source = arrivedOn.second().index();
            r.searchFrom(source, arrivedOn.index(), BOUND_M);
            Map<Long, Double> expected = edgeBased(g, source, arrivedOn.index(), BOUND_M);
            for (RoadEdge e : edges) {
                for (RoadNode entry : new RoadNode[] {e.first(), e.second()}) {
                    Double want = expected.get(key(entry.index(), e.index()));
                    double got = r.distanceToEnter(entry.index(), e.index());
                    int[] path = r.pathToEnter(entry.index(), e.index());
                    if (want == null) {
                        assertEquals(Double.POSITIVE_INFINITY, got, "entering " + e.index() + " at " + entry.index());
                        assertNull(path);
                        continue;
                    }
                    assertEquals(want, got, 1e-9, "entering " + e.index() + " at " + entry.index());
                    assertNotNull(path);
                    assertIsADrive(g, source, arrivedOn.index(), path, entry.index(), e.index(), got);
                    checked++;
                }
            }
        }
        assertTrue(checked > 1000, "pairs checked: " + checked);
    }

    /** A path leaves the source, joins arc to arc by allowed turns, and enters the segment, at its length. */
    private static void assertIsADrive(RoutingGraph g, int source, int arrivedOn, int[] path, int entry, int segment,
                                       double lengthM) {
        TurnRestrictions turns = g.turns();
        int at = source;
        int from = arrivedOn;
        double sum = 0;
        for (int code : path) {
            int arc = arcOf(g, at, code);
            assertTrue(arc >= 0, "no arc " + code + " out of " + at);
            assertTrue(turns.allows(from, at, code >>> 1), "forbidden turn at " + at);
            sum += g.arcLengthM(arc);
            from = code >>> 1;
            at = g.arcTarget(arc);
        }
        assertEquals(entry, at);
        assertTrue(turns.allows(from, at, segment), "forbidden turn onto " + segment);
        assertEquals(lengthM, sum, 1e-6);
    }

    private static int arcOf(RoutingGraph g, int node, int code) {
        for (int a = g.firstArc(node); a < g.firstArc(node + 1); a++) {
            if (g.arcSegment(a) == code) {
                return a;
            }
        }
        return -1;
    }

    /**
     * The least distance to enter each (node, segment) by an allowed turn, within the bound: an
     * edge-based Dijkstra over arcs with network-sized arrays.
     */
    private static Map<Long, Double> edgeBased(RoutingGraph g, int source, int arrivedOn, double boundM) {
        TurnRestrictions turns = g.turns();
        double[] dist = new double[g.arcs()];
        Arrays.fill(dist, Double.POSITIVE_INFINITY);
        PriorityQueue<double[]> queue = new PriorityQueue<>((x, y) -> Double.compare(x[0], y[0]));
        for (int b = g.firstArc(source); b < g.firstArc(source + 1); b++) {
            if (g.arcLengthM(b) <= boundM && turns.allows(arrivedOn, source, g.arcSegment(b) >>> 1)) {
                dist[b] = g.arcLengthM(b);
                queue.add(new double[] {dist[b], b});
            }
        }
        while (!queue.isEmpty()) {
            double[] top = queue.poll();
            int a = (int) top[1];
            if (top[0] > dist[a]) {
                continue;
            }
            int v = g.arcTarget(a);
            for (int b = g.firstArc(v); b < g.firstArc(v + 1); b++) {
                double nd = top[0] + g.arcLengthM(b);
                if (nd <= boundM && nd < dist[b] && turns.allows(g.arcSegment(a) >>> 1, v, g.arcSegment(b) >>> 1)) {
                    dist[b] = nd;
                    queue.add(new double[] {nd, b});
                }
            }
        }
        // every segment at a node is entered there by an arc out of it or, for a oneway towards it, against it
        Map<Integer, List<Integer>> segmentsAt = new HashMap<>();
        for (int a = 0; a < g.arcs(); a++) {
            segmentsAt.computeIfAbsent(g.arcSource(a), k -> new ArrayList<>()).add(g.arcSegment(a) >>> 1);
            segmentsAt.computeIfAbsent(g.arcTarget(a), k -> new ArrayList<>()).add(g.arcSegment(a) >>> 1);
        }
        Map<Long, Double> enter = new HashMap<>();
        for (int s : segmentsAt.getOrDefault(source, List.of())) {
            if (turns.allows(arrivedOn, source, s)) {
                enter.put(key(source, s), 0.0);
            }
        }
        for (int a = 0; a < g.arcs(); a++) {
            if (dist[a] == Double.POSITIVE_INFINITY) {
                continue;
            }
            int v = g.arcTarget(a);
            for (int s : segmentsAt.get(v)) {
                if (turns.allows(g.arcSegment(a) >>> 1, v, s)) {
                    enter.merge(key(v, s), dist[a], Math::min);
                }
            }
        }
        return enter;
    }

    /**
     * The sample map with a {@code no_left_turn} at every third junction of two ways: from the first
     * way met there onto the second.
     */
    private static RoadNetwork withRestrictions(Path tmp) throws Exception {
        RoadNetwork plain = MapMatching.loadNetwork(Fixtures.SAMPLE_OSM, RoadProfile.CAR).network();
        Map<Integer, List<RoadEdge>> at = new HashMap<>();
        for (RoadEdge e : plain.edges()) {
            at.computeIfAbsent(e.first().index(), k -> new ArrayList<>()).add(e);
            at.computeIfAbsent(e.second().index(), k -> new ArrayList<>()).add(e);
        }
        StringBuilder relations = new StringBuilder();
        int junctions = 0;
        for (RoadNode v : plain.nodes()) {
            List<RoadEdge> here = at.getOrDefault(v.index(), List.of());
            RoadEdge from = here.isEmpty() ? null : here.get(0);
            RoadEdge to = null;
            for (RoadEdge e : here) {
                if (from != null && e.wayId() != from.wayId()) {
                    to = e;
                    break;
                }
            }
            if (to == null || junctions++ % 3 != 0) {
                continue;
            }
            relations.append(String.format(java.util.Locale.ROOT, """
                      <relation id="%d" version="1">
                        <member type="way" ref="%d" role="from"/>
                        <member type="node" ref="%d" role="via"/>
                        <member type="way" ref="%d" role="to"/>
                        <tag k="type" v="restriction"/>
                        <tag k="restriction" v="no_left_turn"/>
                      </relation>
                    """, 900000000L + junctions, from.wayId(), v.osmId(), to.wayId()));
        }
        String osm = Files.readString(Fixtures.SAMPLE_OSM);
        int end = osm.lastIndexOf("</osm>");
        Path map = Files.writeString(tmp.resolve("restricted.osm"), osm.substring(0, end) + relations + "</osm>\n");
        RoadNetwork n = MapMatching.loadNetwork(map, RoadProfile.CAR).network();
        assertFalse(n.turnRestrictions().isEmpty());
        return n;
    }

    /** Node distances within the bound by a plain Dijkstra with network-sized arrays. */
    private static double[] dijkstra(RoutingGraph g, int source, double boundM) {
        double[] dist = new double[g.nodes()];
        Arrays.fill(dist, Double.POSITIVE_INFINITY);
        dist[source] = 0;
        PriorityQueue<double[]> queue = new PriorityQueue<>((x, y) -> Double.compare(x[0], y[0]));
        queue.add(new double[] {0, source});
        while (!queue.isEmpty()) {
            double[] top = queue.poll();
            int u = (int) top[1];
            if (top[0] > dist[u]) {
                continue;
            }
            for (int a = g.firstArc(u); a < g.firstArc(u + 1); a++) {
                double nd = top[0] + g.arcLengthM(a);
                if (nd <= boundM && nd < dist[g.arcTarget(a)]) {
                    dist[g.arcTarget(a)] = nd;
                    queue.add(new double[] {nd, g.arcTarget(a)});
                }
            }
        }
        return dist;
    }

    private static long key(int node, int segment) {
        return ((long) node << 32) | segment;
    }
}
