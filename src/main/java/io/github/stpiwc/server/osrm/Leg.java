package io.github.stpiwc.server.osrm;

import io.github.stpiwc.matching.RouteLeg;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * One leg of a matching: the road from one waypoint's snapped position to the next, as pieces, each
 * on one directed segment (the first from the first waypoint to its segment's end, the last from the
 * last segment's start to the second waypoint).
 *
 * @param pieceM    each piece's length [m]
 * @param pieceS    each piece's duration [s]
 * @param nodes     the OSM ids of the pieces' segments' nodes in travel order: pieces + 1 of them
 * @param names     each piece's road name
 * @param coords    the leg's coordinates, {@code [lon, lat]} [deg]: pieces + 1 of them
 * @param distanceM the leg's length [m]
 * @param durationS the leg's duration [s]
 */
record Leg(double[] pieceM, double[] pieceS, long[] nodes, String[] names, List<double[]> coords, double distanceM,
           double durationS) {

    /**
     * @param seconds the time between the waypoints' timestamps [s], shared out by length; null: each
     *                piece at its road's speed
     */
    static Leg of(RoadNetwork network, List<Integer> driven, List<double[]> coords, Double seconds) {
        int n = driven.size();
        double[] m = new double[n];
        double[] s = new double[n];
        long[] nodes = new long[n + 1];
        String[] names = new String[n];
        double total = 0;
        double atSpeed = 0;
        for (int k = 0; k < n; k++) {
            RoadEdge e = network.edges().get(RouteLeg.segmentOf(driven.get(k)));
            boolean forward = RouteLeg.inWayOrderOf(driven.get(k));
            if (k == 0) {
                nodes[0] = (forward ? e.first() : e.second()).osmId();
            }
            nodes[k + 1] = (forward ? e.second() : e.first()).osmId();
            m[k] = OsrmAnswer.lengthM(coords.get(k), coords.get(k + 1));
            s[k] = m[k] / RoadSpeeds.metresPerSecond(e.highway());
            names[k] = e.name();
            total += m[k];
            atSpeed += s[k];
        }
        double duration = atSpeed;
        if (seconds != null) {
            duration = seconds;
            for (int k = 0; k < n; k++) {
                s[k] = total > 0 ? seconds * m[k] / total : seconds / n;
            }
        }
        return new Leg(m, s, nodes, names, coords, total, duration);
    }

    /** The leg as OSRM writes it, with the annotations asked for. */
    Map<String, Object> json(OsrmQuery q) {
        Map<String, Object> leg = new LinkedHashMap<>();
        if (!q.annotations().isEmpty()) {
            leg.put("annotation", annotation(q));
        }
        leg.put("steps", List.of());
        leg.put("summary", "");
        leg.put("weight", OsrmAnswer.round(durationS, 1));
        leg.put("duration", OsrmAnswer.round(durationS, 1));
        leg.put("distance", OsrmAnswer.round(distanceM, 1));
        return leg;
    }

    private Map<String, Object> annotation(OsrmQuery q) {
        Map<String, Object> a = new LinkedHashMap<>();
        int n = pieceM.length;
        if (q.annotations().contains("datasources")) {
            a.put("metadata", Map.of("datasource_names", List.of("lua profile")));
            a.put("datasources", new int[n]);
        }
        if (q.annotations().contains("nodes")) {
            a.put("nodes", nodes);
        }
        if (q.annotations().contains("weight")) {
            a.put("weight", rounded(pieceS, 1));
        }
        if (q.annotations().contains("distance")) {
            a.put("distance", rounded(pieceM, 6));
        }
        if (q.annotations().contains("duration")) {
            a.put("duration", rounded(pieceS, 1));
        }
        if (q.annotations().contains("speed")) {
            List<Double> v = new ArrayList<>(n);
            for (int k = 0; k < n; k++) {
                v.add(pieceS[k] > 0 ? OsrmAnswer.round(pieceM[k] / pieceS[k], 1) : 0.0);
            }
            a.put("speed", v);
        }
        return a;
    }

    private static double[] rounded(double[] v, int decimals) {
        double[] r = new double[v.length];
        for (int k = 0; k < v.length; k++) {
            r[k] = OsrmAnswer.round(v[k], decimals);
        }
        return r;
    }
}
