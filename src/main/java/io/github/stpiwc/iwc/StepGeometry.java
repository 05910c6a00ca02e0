package io.github.stpiwc.iwc;

import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.geo.Planar;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNode;
import io.github.stpiwc.stp.Candidates;
import io.github.stpiwc.trajectory.GpsFix;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * The parameters that every IWC variant reads for one step (spec section 6): the matched point
 * P = p_{j+2}, for each candidate e_i its distance d_i and angles a_i and b_i, and the window
 * nodes (the end nodes of the candidates). Computed once per step and shared by the variants, in
 * the local frame of the STP window. Values are immutable once built.
 */
public final class StepGeometry {

    private final List<RoadEdge> candidates;
    private final double px;
    private final double py;
    private final double headingRad;
    private final double fittedRad;
    private final double[] firstX;
    private final double[] firstY;
    private final double[] secondX;
    private final double[] secondY;
    private final double[] distanceM;
    private final double[] headingAngleRad;
    private final double[] fittedAngleRad;
    private final double[] nodeX;
    private final double[] nodeY;
    /** The window-node number of the first and second end of each candidate. */
    private final int[] firstNode;
    private final int[] secondNode;

    /**
     * @param candidates the candidates of the window of (p_j, p_{j+1}); at least one
     * @param pj         p_j
     * @param pj1        p_{j+1}
     * @param pj2        p_{j+2}, the point to match
     * @param headingRad h of spec section 6, {@code NaN} when undefined
     */
    public StepGeometry(Candidates candidates, GpsFix pj, GpsFix pj1, GpsFix pj2, double headingRad) {
        this.candidates = candidates.segments();
        LocalFrame f = candidates.window().frame();
        this.px = f.x(pj2.lonDeg());
        this.py = f.y(pj2.latDeg());
        this.headingRad = headingRad;
        this.fittedRad = Double.isNaN(headingRad) ? Double.NaN : Directions.fittedRad(
                f.x(pj.lonDeg()), f.y(pj.latDeg()), f.x(pj1.lonDeg()), f.y(pj1.latDeg()), px, py, headingRad);
        int k = this.candidates.size();
        firstX = new double[k];
        firstY = new double[k];
        secondX = new double[k];
        secondY = new double[k];
        distanceM = new double[k];
        headingAngleRad = new double[k];
        fittedAngleRad = new double[k];
        double[] nx = new double[2 * k];
        double[] ny = new double[2 * k];
        firstNode = new int[k];
        secondNode = new int[k];
        Map<Integer, Integer> slotOfNode = new HashMap<>(4 * k);
        int nodes = 0;
        for (int i = 0; i < k; i++) {
            RoadEdge e = this.candidates.get(i);
            RoadNode a = e.first();
            RoadNode b = e.second();
            firstX[i] = f.x(a.lonDeg());
            firstY[i] = f.y(a.latDeg());
            secondX[i] = f.x(b.lonDeg());
            secondY[i] = f.y(b.latDeg());
            distanceM[i] = Planar.pointSegmentDistance(px, py, firstX[i], firstY[i], secondX[i], secondY[i]);
            double road = e.drivingSource() == a
                    ? Math.atan2(secondY[i] - firstY[i], secondX[i] - firstX[i])
                    : Math.atan2(firstY[i] - secondY[i], firstX[i] - secondX[i]);
            headingAngleRad[i] = Double.isNaN(headingRad) ? Double.NaN
                    : Planar.angleToRoad(headingRad, road, e.isOneway());
            fittedAngleRad[i] = Double.isNaN(fittedRad) ? Double.NaN
                    : Planar.angleToRoad(fittedRad, road, e.isOneway());
            nodes = addNode(a, firstX[i], firstY[i], slotOfNode, nx, ny, nodes);
            firstNode[i] = slotOfNode.get(a.index());
            nodes = addNode(b, secondX[i], secondY[i], slotOfNode, nx, ny, nodes);
            secondNode[i] = slotOfNode.get(b.index());
        }
        nodeX = Arrays.copyOf(nx, nodes);
        nodeY = Arrays.copyOf(ny, nodes);
    }

    /** Adds a window node unless already there; returns the new count. */
    private static int addNode(RoadNode n, double x, double y, Map<Integer, Integer> slotOfNode,
                               double[] nx, double[] ny, int count) {
        if (slotOfNode.putIfAbsent(n.index(), count) != null) {
            return count;
        }
        nx[count] = x;
        ny[count] = y;
        return count + 1;
    }

    /** k, the number of candidates. */
    public int size() {
        return candidates.size();
    }

    public RoadEdge candidate(int i) {
        return candidates.get(i);
    }

    /** x of the matched point P in the window frame [m]. */
    public double px() {
        return px;
    }

    /** y of the matched point P in the window frame [m]. */
    public double py() {
        return py;
    }

    /** Whether the heading h is defined (else the a and b terms are dropped). */
    public boolean headingDefined() {
        return !Double.isNaN(headingRad);
    }

    /** h [rad], {@code NaN} when undefined. */
    public double headingRad() {
        return headingRad;
    }

    /** d_i: distance from P to segment i [m]. */
    public double distanceM(int i) {
        return distanceM[i];
    }

    /** a_i: angle between h and segment i (eq. 2-11) [rad]; {@code NaN} when h is undefined. */
    public double a(int i) {
        return headingAngleRad[i];
    }

    /** b_i: angle between the fitted direction f and segment i (eq. 2-12 as its text reads) [rad]. */
    public double b(int i) {
        return fittedAngleRad[i];
    }

    /** The number of window nodes. */
    public int nodeCount() {
        return nodeX.length;
    }

    public double nodeX(int n) {
        return nodeX[n];
    }

    public double nodeY(int n) {
        return nodeY[n];
    }

    /**
     * Whether travel on segment i goes in way order: the driving direction of a oneway road; for
     * a two-way road the orientation closer to h; way order when h is undefined (spec section 10).
     */
    public boolean travelsInWayOrder(int i) {
        RoadEdge e = candidates.get(i);
        if (e.isOneway()) {
            return e.drivingSource() == e.first();
        }
        if (!headingDefined()) {
            return true;
        }
        double vx = secondX[i] - firstX[i];
        double vy = secondY[i] - firstY[i];
        return vx * Math.cos(headingRad) + vy * Math.sin(headingRad) >= 0;
    }

    /**
     * The end of segment i that lies ahead in the direction of travel (spec section 7, the centre
     * O_i of the classic variant): the end E with (E - other end) · h > 0; the way's second node when
     * h is undefined or exactly perpendicular. Returns 0 for the first node, 1 for the second.
     */
    public int aheadEnd(int i) {
        if (headingDefined()) {
            double dot = (secondX[i] - firstX[i]) * Math.cos(headingRad) + (secondY[i] - firstY[i]) * Math.sin(headingRad);
            if (dot < 0) {
                return 0;
            }
        }
        return 1;
    }

    /** The window-node number (see {@link #nodeX}) of an end of segment i (0 first, 1 second). */
    public int endNode(int i, int end) {
        return end == 0 ? firstNode[i] : secondNode[i];
    }

    /** x of an end of segment i (0 first, 1 second) [m]. */
    public double endX(int i, int end) {
        return end == 0 ? firstX[i] : secondX[i];
    }

    /** y of an end of segment i (0 first, 1 second) [m]. */
    public double endY(int i, int end) {
        return end == 0 ? firstY[i] : secondY[i];
    }
}
