package io.github.stpiwc.server.valhalla;

import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.matching.MatchResult;
import io.github.stpiwc.matching.MatchedPoint;
import io.github.stpiwc.matching.RouteLeg;
import io.github.stpiwc.matching.SnappedPosition;
import io.github.stpiwc.matching.TpDetail;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNode;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * The road TP drove over a request, as Valhalla's {@code trace_attributes} tells it: the route's
 * graph edges ({@link WayRuns}) in travel order, its shape, and where each point lies on it. The
 * pieces of a request broken by the breakage distance are added in order; each part of a route
 * (TP restarts one where nothing could be reached) begins at its first matched point and ends at
 * its last, and the shape runs on from one part to the next.
 */
final class MatchedRoute {

    /**
     * One graph edge of the route.
     *
     * @param first        its first segment, in travel order
     * @param wayOrder     whether it is driven in the way's node order (Valhalla's {@code forward})
     * @param lengthM      the length driven on it [m]
     * @param sourceFrac   where the drive enters it, as a fraction of its length; NaN unless it
     *                     is the first edge of a part
     * @param targetFrac   where the drive leaves it, as a fraction; NaN unless the last of a part
     * @param beginShape   the index in the shape of the point the drive enters it at
     * @param endShape     the index in the shape of the point the drive leaves it at
     * @param reverseOpen  whether the segment may also be driven against this direction
     */
    record Edge(RoadEdge first, boolean wayOrder, double lengthM, double sourceFrac, double targetFrac,
                int beginShape, int endShape, boolean reverseOpen) {
    }

    /**
     * Where one point of the request lies on the route.
     *
     * @param latDeg        the snapped latitude [deg]
     * @param lonDeg        the snapped longitude [deg]
     * @param distanceM     from the point to its snapped position [m]
     * @param edgeIndex     the index of its edge in {@link #edges()}
     * @param alongFrac     its place along that edge, as a fraction of the edge's length (0 at
     *                      the edge's start in travel direction, 1 at its end)
     * @param endsPart      whether it is the last matched point of a part another part follows
     * @param startsPart    whether it is the first matched point of a part after another
     */
    record Placed(double latDeg, double lonDeg, double distanceM, int edgeIndex, double alongFrac,
                  boolean endsPart, boolean startsPart) {
    }

    private final WayRuns runs;
    private final List<double[]> shape = new ArrayList<>();
    private final List<Edge> edges = new ArrayList<>();
    private final Placed[] placed;
    private int lastOfPart = -1;

    /** An empty route over {@code points} request points. */
    MatchedRoute(WayRuns runs, int points) {
        this.runs = runs;
        this.placed = new Placed[points];
    }

    /** The shape, each point {@code {lat, lon}} [deg]. */
    List<double[]> shape() {
        return shape;
    }

    /** The graph edges in travel order. */
    List<Edge> edges() {
        return edges;
    }

    /** Where request point {@code i} lies; null when it was not matched. */
    Placed placed(int i) {
        return placed[i];
    }

    /**
     * Adds TP's match of a piece of the request whose first point is request point {@code offset}:
     * its parts, in order, as {@link io.github.stpiwc.matching.Route} joins their legs.
     */
    void add(MatchResult piece, int offset) {
        int[] driven = new int[16];
        int n = 0;
        List<int[]> at = new ArrayList<>(); // {request index, position in driven}
        List<MatchedPoint> on = new ArrayList<>();
        for (MatchedPoint p : piece.points()) {
            if (!p.isMatched() || !(p.detail() instanceof TpDetail tp) || tp.leg() == null) {
                continue;
            }
            RouteLeg leg = tp.leg();
            if ((leg.startsPart() || on.isEmpty()) && n > 0) {
                part(Arrays.copyOf(driven, n), at, on);
                n = 0;
                at.clear();
                on.clear();
            }
            int[] d = leg.driven();
            if (n + d.length > driven.length) {
                driven = Arrays.copyOf(driven, Math.max(2 * driven.length, n + d.length));
            }
            System.arraycopy(d, 0, driven, n, d.length);
            int k = Math.max(0, n + d.length - 1);
            n += d.length;
            int own = RouteLeg.directed(p.segment().index(), p.source().index() == p.segment().first().index());
            while (k > 0 && driven[k] != own) {
                k--; // a leg ends with its match's segment; this guards against any that does not
            }
            at.add(new int[] {offset + p.fix().index(), k});
            on.add(p);
        }
        if (n > 0) {
            part(Arrays.copyOf(driven, n), at, on);
        }
    }

    /** Adds one part: its graph edges, its shape, and the places of its points. */
    private void part(int[] whole, List<int[]> at, List<MatchedPoint> on) {
        // a part runs from its first point's segment to its last point's (TP's legs make it so already)
        int k0 = at.get(0)[1];
        int[] driven = Arrays.copyOfRange(whole, k0, Math.max(k0, at.get(at.size() - 1)[1]) + 1);
        for (int[] x : at) {
            x[1] = Math.max(0, Math.min(driven.length - 1, x[1] - k0));
        }
        int n = driven.length;
        int base = shape.size();
        SnappedPosition first = SnappedPosition.of(on.get(0));
        SnappedPosition last = SnappedPosition.of(on.get(on.size() - 1));
        double a = Math.min(first.offsetM(), runs.lengthM(driven[0]));
        double b = Math.min(last.offsetM(), runs.lengthM(driven[n - 1]));
        boolean backOnOne = n == 1 && b < a;
        shape.add(new double[] {first.latDeg(), first.lonDeg()});
        for (int k = 0; k + 1 < n; k++) {
            RoadNode v = runs.to(driven[k]);
            shape.add(new double[] {v.latDeg(), v.lonDeg()});
        }
        shape.add(backOnOne ? new double[] {first.latDeg(), first.lonDeg()} : new double[] {last.latDeg(), last.lonDeg()});
        if (backOnOne) {
            b = a;
        }
        // the graph edges: runs of consecutive directed segments; edgeOf[k] its edge, startOf[k] where it begins [m]
        int[] edgeOf = new int[n];
        double[] startOf = new double[n];
        double[] fullOf = new double[n];
        int e0 = edges.size();
        int k1 = 0;
        while (k1 < n) {
            int k2 = k1;
            while (k2 + 1 < n && runs.sameRun(driven[k2], driven[k2 + 1])) {
                k2++;
            }
            double before = runs.beforeM(driven[k1]);
            double pos = before;
            for (int k = k1; k <= k2; k++) {
                edgeOf[k] = edges.size();
                startOf[k] = pos;
                pos += runs.lengthM(driven[k]);
            }
            double full = pos + runs.afterM(driven[k2]);
            for (int k = k1; k <= k2; k++) {
                fullOf[k] = full;
            }
            double enter = k1 == 0 ? before + a : before;
            double exit = k2 == n - 1 ? startOf[k2] + b : pos;
            RoadEdge seg = runs.segment(driven[k1]);
            boolean wayOrder = RouteLeg.inWayOrderOf(driven[k1]);
            edges.add(new Edge(seg, wayOrder, Math.max(0, exit - enter), k1 == 0 ? frac(enter, full) : Double.NaN,
                    k2 == n - 1 ? frac(exit, full) : Double.NaN, base + k1, base + k2 + 1,
                    WayRuns.drivable(seg, !wayOrder)));
            k1 = k2 + 1;
        }
        for (int i = 0; i < at.size(); i++) {
            int request = at.get(i)[0];
            int k = at.get(i)[1];
            SnappedPosition s = SnappedPosition.of(on.get(i));
            double off = Math.max(0, Math.min(s.offsetM(), runs.lengthM(driven[k])));
            placed[request] = new Placed(s.latDeg(), s.lonDeg(), LocalFrame.distanceM(on.get(i).fix().latDeg(),
                    on.get(i).fix().lonDeg(), s.latDeg(), s.lonDeg()), edgeOf[k], frac(startOf[k] + off, fullOf[k]),
                    false, i == 0 && lastOfPart >= 0);
        }
        if (e0 > 0 && lastOfPart >= 0) {
            Placed p = placed[lastOfPart];
            placed[lastOfPart] = new Placed(p.latDeg(), p.lonDeg(), p.distanceM(), p.edgeIndex(), p.alongFrac(), true,
                    p.startsPart());
        }
        lastOfPart = at.get(at.size() - 1)[0];
    }

    private static double frac(double m, double full) {
        return full > 0 ? Math.max(0, Math.min(1, m / full)) : 0;
    }

    /**
     * The heading of the shape from point {@code from} towards {@code to} (either way round), at
     * the first two points of that range that differ: degrees clockwise from north, 0 to 359.
     */
    int heading(int from, int to) {
        int step = from <= to ? 1 : -1;
        for (int i = from; i != to; i += step) {
            double[] p = shape.get(i);
            double[] q = shape.get(i + step);
            if (LocalFrame.distanceM(p[0], p[1], q[0], q[1]) > 0.01) {
                double[] s = step > 0 ? p : q;
                double[] t = step > 0 ? q : p;
                LocalFrame f = LocalFrame.at(s[0], s[1]);
                double deg = Math.toDegrees(Math.atan2(f.x(t[1]) - f.x(s[1]), f.y(t[0]) - f.y(s[0])));
                return (int) Math.round((deg + 360) % 360) % 360;
            }
        }
        return 0;
    }
}
