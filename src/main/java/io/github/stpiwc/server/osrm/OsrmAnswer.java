package io.github.stpiwc.server.osrm;

import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.matching.MatchedPoint;
import io.github.stpiwc.matching.RouteLeg;
import io.github.stpiwc.matching.SnappedPosition;
import io.github.stpiwc.matching.TpDetail;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.network.RoadNode;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Base64;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The answer of OSRM's match service, from our matches: {@code matchings} (the connected runs of
 * matched fixes, each with its legs between waypoints), and one {@code tracepoint} per fix ({@code null}
 * where it was not matched). Distances are along the matched roads [m]; a leg's duration is the time
 * between its waypoints' timestamps, or without them its length at the speeds of {@link RoadSpeeds}
 * [s]; weight is the duration ({@code weight_name} "duration"); a matching's confidence is the mean of
 * e^(−½(d/σ)²) over its fixes, d a fix's distance to its road and σ the GPS error TP assumed.
 */
final class OsrmAnswer {

    private final RoadNetwork network;
    private final OsrmQuery q;
    private final double sigmaM;

    OsrmAnswer(RoadNetwork network, OsrmQuery q, double sigmaM) {
        this.network = network;
        this.q = q;
        this.sigmaM = sigmaM;
    }

    /**
     * @param matches per fix of the request, its match; null where not matched or left out
     * @param traceOf per fix, the piece of the trace it was matched in
     */
    Map<String, Object> write(MatchedPoint[] matches, int[] traceOf) {
        List<List<Integer>> runs = runs(matches, traceOf);
        Object[] tracepoints = new Object[matches.length];
        List<Object> matchings = new ArrayList<>();
        for (int m = 0; m < runs.size(); m++) {
            List<Integer> run = runs.get(m);
            List<Integer> waypoints = waypoints(run);
            List<Object> legs = new ArrayList<>();
            List<double[]> line = new ArrayList<>();
            double distance = 0;
            double duration = 0;
            double fit = 0;
            for (int k = 0; k + 1 < waypoints.size(); k++) {
                Leg leg = leg(matches, run, waypoints.get(k), waypoints.get(k + 1));
                legs.add(leg.json(q));
                distance += leg.distanceM();
                duration += leg.durationS();
                for (double[] c : leg.coords()) {
                    if (line.isEmpty() || !java.util.Arrays.equals(line.get(line.size() - 1), c)) {
                        line.add(c);
                    }
                }
            }
            if (line.size() == 1) {
                line.add(line.get(0));
            }
            for (int i : run) {
                double d = matches[i].distanceM() / sigmaM;
                fit += Math.exp(-0.5 * d * d);
                int w = waypoints.indexOf(i);
                tracepoints[i] = tracepoint(matches[i], m, w < 0 ? null : w);
            }
            Map<String, Object> matching = new LinkedHashMap<>();
            matching.put("confidence", round(fit / run.size(), 6));
            if (q.overview() != OsrmQuery.Overview.FALSE) {
                matching.put("geometry", Geometries.write(q.overview() == OsrmQuery.Overview.SIMPLIFIED
                        ? Geometries.simplified(line) : line, q.geometry()));
            }
            matching.put("legs", legs);
            matching.put("weight_name", "duration");
            matching.put("weight", round(duration, 1));
            matching.put("duration", round(duration, 1));
            matching.put("distance", round(distance, 1));
            matchings.add(matching);
        }
        Map<String, Object> out = new LinkedHashMap<>();
        out.put("code", "Ok");
        out.put("matchings", matchings);
        out.put("tracepoints", java.util.Arrays.asList(tracepoints));
        return out;
    }

    /** The connected runs of matched fixes: a run ends at a new piece of the trace or where the road breaks. */
    private List<List<Integer>> runs(MatchedPoint[] matches, int[] traceOf) {
        List<List<Integer>> runs = new ArrayList<>();
        List<Integer> run = null;
        int prev = -1;
        for (int i = 0; i < matches.length; i++) {
            MatchedPoint p = matches[i];
            if (p == null) {
                continue;
            }
            if (run == null || traceOf[i] != traceOf[prev] || entered(matches[prev], p) == null) {
                run = new ArrayList<>();
                runs.add(run);
            }
            run.add(i);
            prev = i;
        }
        return runs;
    }

    /** A run's waypoints: every fix, or those asked that it holds, with its first and last. */
    private List<Integer> waypoints(List<Integer> run) {
        if (q.waypoints() == null) {
            return run;
        }
        List<Integer> w = new ArrayList<>();
        for (int i : run) {
            if (i == run.get(0) || i == run.get(run.size() - 1) || java.util.Arrays.binarySearch(q.waypoints(), i) >= 0) {
                w.add(i);
            }
        }
        return w;
    }

    /**
     * The directed segments ({@link RouteLeg}'s encoding) entered from one match to the next, ending
     * with the next one's; empty when it stays on the same segment in the same direction; null when the
     * road between them is not known (TP started its path anew; a strategy without a path moved to a
     * segment that does not follow on from the last one).
     */
    static int[] entered(MatchedPoint from, MatchedPoint to) {
        if (to.detail() instanceof TpDetail tp && tp.leg() != null) {
            return tp.leg().startsPart() ? null : tp.leg().driven();
        }
        if (directed(from) == directed(to)) {
            return new int[0];
        }
        boolean follows = from.target() == to.source() || from.segment() == to.segment();
        return follows ? new int[] {directed(to)} : null;
    }

    static int directed(MatchedPoint p) {
        return RouteLeg.directed(p.segment().index(), p.source() == p.segment().first());
    }

    private Leg leg(MatchedPoint[] matches, List<Integer> run, int a, int b) {
        List<Integer> driven = new ArrayList<>();
        driven.add(directed(matches[a]));
        int ia = run.indexOf(a);
        int ib = run.indexOf(b);
        for (int k = ia + 1; k <= ib; k++) {
            for (int d : entered(matches[run.get(k - 1)], matches[run.get(k)])) {
                driven.add(d);
            }
        }
        SnappedPosition sa = SnappedPosition.of(matches[a]);
        SnappedPosition sb = SnappedPosition.of(matches[b]);
        List<double[]> coords = new ArrayList<>();
        coords.add(new double[] {sa.lonDeg(), sa.latDeg()});
        for (int k = 0; k + 1 < driven.size(); k++) {
            RoadNode end = to(driven.get(k));
            coords.add(new double[] {end.lonDeg(), end.latDeg()});
        }
        coords.add(new double[] {sb.lonDeg(), sb.latDeg()});
        Double seconds = q.timestamps() == null ? null : (double) (q.timestamps()[b] - q.timestamps()[a]);
        return Leg.of(network, driven, coords, seconds);
    }

    private RoadNode to(int directed) {
        RoadEdge e = network.edges().get(RouteLeg.segmentOf(directed));
        return RouteLeg.inWayOrderOf(directed) ? e.second() : e.first();
    }

    private Map<String, Object> tracepoint(MatchedPoint p, int matching, Integer waypoint) {
        SnappedPosition s = SnappedPosition.of(p);
        Map<String, Object> t = new LinkedHashMap<>();
        t.put("alternatives_count", Math.max(0, p.candidates() - 1));
        t.put("waypoint_index", waypoint);
        t.put("matchings_index", matching);
        if (q.hints()) {
            t.put("hint", hint(p));
        }
        t.put("location", List.of(round(s.lonDeg(), 6), round(s.latDeg(), 6)));
        t.put("name", p.segment().name());
        t.put("distance", round(p.distanceM(), 6));
        return t;
    }

    /** A hint names the matched segment and direction; this server does not read hints back. */
    private static String hint(MatchedPoint p) {
        String h = "stp-iwc:" + p.segment().wayId() + ":" + p.segment().segmentIndex() + ":" + directed(p);
        return Base64.getUrlEncoder().withoutPadding().encodeToString(h.getBytes(StandardCharsets.UTF_8));
    }

    static double round(double v, int decimals) {
        double s = Math.pow(10, decimals);
        return Math.round(v * s) / s;
    }

    /** The length of a piece between two coordinates [m]. */
    static double lengthM(double[] a, double[] b) {
        return LocalFrame.distanceM(a[1], a[0], b[1], b[0]);
    }
}
