package io.github.stpiwc.server.valhalla;

import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.trajectory.GpsFix;
import java.util.List;

/**
 * Whether a shape walks the route TP matched it to, by the test of Valhalla's edge walk
 * ({@code thor/route_matcher.cc}): the route is one unbroken part on which every point was
 * matched; the shape passes through each node where one of the route's graph edges meets the next
 * (a point within {@link #NODE_TOLERANCE_M} of it, in order); and along each graph edge the shape's
 * length is the length driven within {@link #lengthToleranceM}. Between the nodes the points may lie
 * anywhere, as in Valhalla: a few fixes on one edge walk it.
 */
final class EdgeWalk {

    /** How near a point must lie to a node to pass through it [m]. */
    static final double NODE_TOLERANCE_M = 1.0;

    private EdgeWalk() {
    }

    /**
     * Valhalla's tolerance of a length in an exact edge walk: 5 % of it, at least 10 m and at most
     * 25 m [m].
     */
    static double lengthToleranceM(double lengthM) {
        return Math.max(10, Math.min(25, 0.05 * lengthM));
    }

    /** Whether the request's points walk the route. */
    static boolean holds(MatchedRoute route, List<GpsFix> fixes) {
        for (GpsFix f : fixes) {
            MatchedRoute.Placed p = route.placed(f.index());
            if (p == null || p.endsPart() || p.startsPart()) {
                return false;
            }
        }
        List<MatchedRoute.Edge> edges = route.edges();
        int from = 0; // the point the current edge is entered at
        for (int j = 0; j < edges.size(); j++) {
            int to = fixes.size() - 1;
            if (j + 1 < edges.size()) {
                double[] node = route.shape().get(edges.get(j).endShape());
                to = through(fixes, from, node);
                if (to < 0) {
                    return false;
                }
            }
            if (Math.abs(shapeM(fixes, from, to) - edges.get(j).lengthM()) > lengthToleranceM(edges.get(j).lengthM())) {
                return false;
            }
            from = to;
        }
        return true;
    }

    /** The first point from {@code from} on that lies at the node; -1 when none does. */
    private static int through(List<GpsFix> fixes, int from, double[] node) {
        for (int i = from; i < fixes.size(); i++) {
            GpsFix f = fixes.get(i);
            if (LocalFrame.distanceM(f.latDeg(), f.lonDeg(), node[0], node[1]) <= NODE_TOLERANCE_M) {
                return i;
            }
        }
        return -1;
    }

    /** The length of the shape from point {@code from} to point {@code to} [m]. */
    private static double shapeM(List<GpsFix> fixes, int from, int to) {
        double sum = 0;
        for (int i = from; i < to; i++) {
            GpsFix a = fixes.get(i);
            GpsFix b = fixes.get(i + 1);
            sum += LocalFrame.distanceM(a.latDeg(), a.lonDeg(), b.latDeg(), b.lonDeg());
        }
        return sum;
    }
}
