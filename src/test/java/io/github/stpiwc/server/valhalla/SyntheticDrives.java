package io.github.stpiwc.server.valhalla;

import com.fasterxml.jackson.databind.node.ArrayNode;
import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.network.RoadNode;
import io.github.stpiwc.network.RoutingGraph;
import io.github.stpiwc.server.HttpAnswer;
import java.util.List;
import java.util.Random;
import java.util.Set;

/**
 * Drives over the Andorra map made up from a seed: a random drive on the classified roads, through
 * junctions, never back the way it came, sampled every {@link #STEP_M} metres and 2 s with a few
 * metres of noise, as Valhalla's {@code shape}. The same seed gives the same drive.
 */
final class SyntheticDrives {

    /** Distance between two fixes along the road [m]. */
    static final double STEP_M = 25;
    private static final Set<String> ROADS = Set.of("primary", "secondary", "tertiary", "unclassified",
            "residential", "trunk");

    private SyntheticDrives() {
    }

    /** A drive of {@code points} fixes from the seed; the noise is up to {@code noiseM} on each axis [m]. */
    static ArrayNode drive(RoadNetwork net, long seed, int points, double noiseM) {
        Random rnd = new Random(seed);
        RoutingGraph g = net.routingGraph();
        List<RoadEdge> edges = net.edges();
        int arc;
        do {
            arc = rnd.nextInt(g.arcs());
        } while (!ROADS.contains(edges.get(g.arcSegment(arc) >>> 1).highway()));
        ArrayNode shape = HttpAnswer.JSON.createArrayNode();
        double along = 0; // position on the current arc [m]
        long time = 1_420_070_400L;
        while (shape.size() < points) {
            double len = g.arcLengthM(arc);
            if (along > len) {
                along -= len;
                int next = next(g, edges, arc, rnd);
                if (next < 0) {
                    break;
                }
                arc = next;
                continue;
            }
            RoadNode a = net.nodes().get(g.arcSource(arc));
            RoadNode b = net.nodes().get(g.arcTarget(arc));
            double u = len == 0 ? 0 : along / len;
            double lat = a.latDeg() + u * (b.latDeg() - a.latDeg());
            double lon = a.lonDeg() + u * (b.lonDeg() - a.lonDeg());
            LocalFrame f = LocalFrame.at(lat, lon);
            shape.addObject().put("lat", round(f.lat(f.y(lat) + noiseM * (2 * rnd.nextDouble() - 1))))
                    .put("lon", round(f.lon(f.x(lon) + noiseM * (2 * rnd.nextDouble() - 1)))).put("time", time);
            time += 2;
            along += STEP_M;
        }
        return shape;
    }

    /** A random arc out of the arc's target on a classified road, not back along the same segment; -1 at a dead end. */
    private static int next(RoutingGraph g, List<RoadEdge> edges, int arc, Random rnd) {
        int node = g.arcTarget(arc);
        int first = g.firstArc(node);
        int count = g.firstArc(node + 1) - first;
        for (int tries = 0; tries < 4 * count; tries++) {
            int cand = first + rnd.nextInt(count);
            if (g.arcSegment(cand) >>> 1 != g.arcSegment(arc) >>> 1
                    && ROADS.contains(edges.get(g.arcSegment(cand) >>> 1).highway())) {
                return cand;
            }
        }
        return -1;
    }

    private static double round(double deg) {
        return Math.round(deg * 1e6) / 1e6;
    }
}
