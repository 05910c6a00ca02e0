package io.github.stpiwc.server.osrm;

import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.network.RoadNode;
import io.github.stpiwc.network.RoutingGraph;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.Set;

/**
 * Synthetic drives over a loaded network, as {@code SyntheticDrivesTest} makes them: a random walk of
 * arcs (oneways and turn restrictions kept, no U-turn), here only on the public road classes OSRM's
 * {@code car.lua} and our car profile both drive without an access question, resampled every few
 * seconds at a steady speed (10 to 40 m apart) with a little Gaussian noise. A drive is at most
 * {@code maxPoints} points, for OSRM's default {@code --max-matching-size} of 100.
 */
final class AndorraDrives {

    /** The road classes a drive keeps to. */
    static final Set<String> CLASSES = Set.of("motorway", "motorway_link", "trunk", "trunk_link", "primary",
            "primary_link", "secondary", "secondary_link", "tertiary", "tertiary_link", "unclassified",
            "residential");

    /** Noise on each coordinate [m]. */
    static final double NOISE_M = 3;

    /**
     * One drive.
     *
     * @param lon  longitudes [deg]
     * @param lat  latitudes [deg]
     * @param time UNIX seconds, increasing
     */
    record Drive(double[] lon, double[] lat, long[] time) {
        int size() {
            return lon.length;
        }
    }

    private AndorraDrives() {
    }

    /** {@code count} drives of 40 to {@code maxPoints} points, the same for the same seed. */
    static List<Drive> make(RoadNetwork network, long seed, int count, int maxPoints) {
        Random random = new Random(seed);
        List<Drive> out = new ArrayList<>();
        for (int attempt = 0; attempt < 10_000 && out.size() < count; attempt++) {
            Drive d = one(network, random, 40 + random.nextInt(maxPoints - 40 + 1));
            if (d != null) {
                out.add(d);
            }
        }
        if (out.size() < count) {
            throw new IllegalStateException("only " + out.size() + " of " + count + " drives could be made");
        }
        return out;
    }

    private static boolean kept(RoadNetwork network, RoutingGraph g, int arc) {
        RoadEdge e = network.edges().get(g.arcSegment(arc) >>> 1);
        return CLASSES.contains(e.highway());
    }

    /** A drive of {@code points} points, or null when its walk ends before it is long enough. */
    private static Drive one(RoadNetwork network, Random random, int points) {
        RoutingGraph g = network.routingGraph();
        int arc = random.nextInt(g.arcs());
        if (!kept(network, g, arc)) {
            return null;
        }
        int step = 1 + random.nextInt(3);
        double speed = (10 + random.nextDouble() * 3.3) ;
        double spacing = speed * step;
        double needed = spacing * (points - 1);
        List<Integer> arcs = new ArrayList<>();
        double length = 0;
        for (int hops = 0; length < needed; hops++) {
            if (hops > 2000) {
                return null;
            }
            arcs.add(arc);
            length += g.arcLengthM(arc);
            int node = g.arcTarget(arc);
            int from = g.arcSegment(arc) >>> 1;
            List<Integer> next = new ArrayList<>();
            for (int b = g.firstArc(node), end = g.firstArc(node + 1); b < end; b++) {
                int to = g.arcSegment(b) >>> 1;
                if (to != from && g.turns().allows(from, node, to) && kept(network, g, b)) {
                    next.add(b);
                }
            }
            if (next.isEmpty()) {
                return null;
            }
            arc = next.get(random.nextInt(next.size()));
        }
        double[] lon = new double[points];
        double[] lat = new double[points];
        long[] time = new long[points];
        long t0 = 1_767_254_400L + random.nextInt(86_400);
        int k = 0;
        double start = 0;
        for (int a : arcs) {
            double len = g.arcLengthM(a);
            RoadNode p = network.nodes().get(g.arcSource(a));
            RoadNode q = network.nodes().get(g.arcTarget(a));
            while (k < points && k * spacing <= start + len) {
                double f = len == 0 ? 0 : (k * spacing - start) / len;
                double la = p.latDeg() + f * (q.latDeg() - p.latDeg());
                double lo = p.lonDeg() + f * (q.lonDeg() - p.lonDeg());
                LocalFrame frame = LocalFrame.at(la, lo);
                lat[k] = round6(frame.lat(frame.y(la) + NOISE_M * random.nextGaussian()));
                lon[k] = round6(frame.lon(frame.x(lo) + NOISE_M * random.nextGaussian()));
                time[k] = t0 + (long) k * step;
                k++;
            }
            start += len;
        }
        return k == points ? new Drive(lon, lat, time) : null;
    }

    private static double round6(double v) {
        return Math.round(v * 1e6) / 1e6;
    }
}
