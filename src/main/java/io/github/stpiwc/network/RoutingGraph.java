package io.github.stpiwc.network;

import io.github.stpiwc.geo.LocalFrame;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * The network as a router drives it, read-only and shared by every matcher and thread: each
 * segment as arcs (two for a two-way segment, one for a oneway) in compressed adjacency arrays,
 * out of each node ({@link #firstArc}) and, for a search that settles arcs, into each node
 * ({@link #firstIn}); the length of each segment; the network's turn restrictions. Built once per
 * network ({@link RoadNetwork#routingGraph()}). What only a search with turn costs reads (the
 * arcs into each node, each segment's direction, which nodes are junctions) is built the first time
 * one asks ({@link #prepareTurnCosts()}), so that a network matched without them never holds it. An arc's directed segment is coded 2·segment index,
 * + 1 against way order.
 */
public final class RoutingGraph {

    /** Routing graphs built in this JVM: a probe for the tests that a network builds one, whatever asks. */
    static final AtomicInteger BUILT = new AtomicInteger();

    private final int[] firstArc;
    private final int[] arcTarget;
    private final double[] arcLengthM;
    private final int[] arcSegment;
    private final double[] segmentLengthM;
    private final int[] segmentFirst;
    private final int[] segmentSecond;
    /** The arcs into each node: built with the graph where it has turn restrictions, else by {@link #prepareTurnCosts}. */
    private int[] firstIn;
    private int[] inArc;
    private final TurnRestrictions turns;
    /** The segments, for what {@link #prepareTurnCosts} builds from their nodes' positions. */
    private final List<RoadEdge> edges;
    /** Per segment, its direction from first node to second, counter-clockwise from east [rad]; null until asked. */
    private float[] segmentBearing;
    /** Per node, whether three or more segments meet there; null until asked. */
    private boolean[] junction;

    RoutingGraph(List<RoadNode> nodeList, List<RoadEdge> edges, TurnRestrictions turns) {
        int nodes = nodeList.size();
        int segments = edges.size();
        this.turns = turns;
        this.edges = edges;
        segmentLengthM = new double[segments];
        segmentFirst = new int[segments];
        segmentSecond = new int[segments];
        int[] outDegree = new int[nodes + 1];
        for (RoadEdge e : edges) {
            segmentFirst[e.index()] = e.first().index();
            segmentSecond[e.index()] = e.second().index();
            segmentLengthM[e.index()] = LocalFrame.distanceM(e.first().latDeg(), e.first().lonDeg(),
                    e.second().latDeg(), e.second().lonDeg());
            if (canDrive(e, true)) {
                outDegree[e.first().index()]++;
            }
            if (canDrive(e, false)) {
                outDegree[e.second().index()]++;
            }
        }
        firstArc = new int[nodes + 1];
        for (int i = 0; i < nodes; i++) {
            firstArc[i + 1] = firstArc[i] + outDegree[i];
        }
        int arcs = firstArc[nodes];
        arcTarget = new int[arcs];
        arcLengthM = new double[arcs];
        arcSegment = new int[arcs];
        int[] fill = Arrays.copyOf(firstArc, nodes);
        for (RoadEdge e : edges) {
            double len = segmentLengthM[e.index()];
            if (canDrive(e, true)) {
                int a = fill[e.first().index()]++;
                arcTarget[a] = e.second().index();
                arcLengthM[a] = len;
                arcSegment[a] = 2 * e.index();
            }
            if (canDrive(e, false)) {
                int a = fill[e.second().index()]++;
                arcTarget[a] = e.first().index();
                arcLengthM[a] = len;
                arcSegment[a] = 2 * e.index() + 1;
            }
        }
        if (!turns.isEmpty()) {
            buildInArcs();
        }
        BUILT.incrementAndGet();
    }

    /** The arcs into each node, which only the edge-based search reads. */
    private void buildInArcs() {
        int nodes = nodes();
        int arcs = arcs();
        int[] first = new int[nodes + 1];
        int[] in = new int[arcs];
        for (int a = 0; a < arcs; a++) {
            first[arcTarget[a] + 1]++;
        }
        for (int i = 0; i < nodes; i++) {
            first[i + 1] += first[i];
        }
        int[] at = Arrays.copyOf(first, nodes);
        for (int a = 0; a < arcs; a++) {
            in[at[arcTarget[a]]++] = a;
        }
        firstIn = first;
        inArc = in;
    }

    /**
     * Builds, once, what a search with turn costs reads beyond the arcs: the arcs into each node,
     * each segment's direction and which nodes are junctions (4 bytes an arc, 4 a segment, 5 a node).
     * Every router that prices turns calls it before its first search, so that what it builds is
     * seen by that router's thread.
     */
    public synchronized void prepareTurnCosts() {
        if (junction != null) {
            return;
        }
        if (firstIn == null) {
            buildInArcs();
        }
        float[] bearing = new float[edges.size()];
        int[] incident = new int[nodes()];
        for (RoadEdge e : edges) {
            LocalFrame f = LocalFrame.at(e.first().latDeg(), e.first().lonDeg());
            bearing[e.index()] = (float) Math.atan2(f.y(e.second().latDeg()) - f.y(e.first().latDeg()),
                    f.x(e.second().lonDeg()) - f.x(e.first().lonDeg()));
            incident[e.first().index()]++;
            incident[e.second().index()]++;
        }
        boolean[] meet = new boolean[incident.length];
        for (int i = 0; i < meet.length; i++) {
            meet[i] = incident[i] >= 3;
        }
        segmentBearing = bearing;
        junction = meet;
    }

    /**
     * The angle δ a drive turns by at a node from segment {@code from}, arrived at along it, onto
     * segment {@code to}, left along it: 0 straight on, π back the way it came [rad, 0 .. π]. Only
     * after {@link #prepareTurnCosts()}.
     */
    public double turnRad(int from, int node, int to) {
        double in = segmentBearing[from] + (segmentSecond[from] == node ? 0 : Math.PI);
        double out = segmentBearing[to] + (segmentFirst[to] == node ? 0 : Math.PI);
        return Math.abs(Math.IEEEremainder(out - in, 2 * Math.PI));
    }

    /** Whether three or more segments meet at a node: where a drive has a turn to choose. Only after {@link #prepareTurnCosts()}. */
    public boolean junction(int node) {
        return junction[node];
    }

    /** Whether a segment may be driven in way order ({@code wayOrder}) or against it. */
    public static boolean canDrive(RoadEdge e, boolean wayOrder) {
        return switch (e.oneway()) {
            case NO -> true;
            case FORWARD -> wayOrder;
            case BACKWARD -> !wayOrder;
        };
    }

    /** The first arc out of a node; the arcs out of node v are {@code firstArc(v) .. firstArc(v + 1) - 1}. */
    public int firstArc(int node) {
        return firstArc[node];
    }

    /** The node an arc leads to. */
    public int arcTarget(int arc) {
        return arcTarget[arc];
    }

    /** The length of an arc [m]. */
    public double arcLengthM(int arc) {
        return arcLengthM[arc];
    }

    /** The directed segment of an arc: 2·segment index, + 1 against way order. */
    public int arcSegment(int arc) {
        return arcSegment[arc];
    }

    /** The node an arc leaves. */
    public int arcSource(int arc) {
        int code = arcSegment[arc];
        return (code & 1) == 0 ? segmentFirst[code >>> 1] : segmentSecond[code >>> 1];
    }

    /**
     * The position of the first arc into a node in {@link #inArc}; the arcs into node v are
     * {@code inArc(firstIn(v)) .. inArc(firstIn(v + 1) - 1)}. Built with the graph when the network has
     * turn restrictions, else by {@link #prepareTurnCosts()}: only the edge-based search asks.
     */
    public int firstIn(int node) {
        return firstIn[node];
    }

    /** The arc at a position of the arcs into the nodes. */
    public int inArc(int position) {
        return inArc[position];
    }

    /** The node a segment's way lists first. */
    public int segmentFirst(int segment) {
        return segmentFirst[segment];
    }

    /** The node a segment's way lists second. */
    public int segmentSecond(int segment) {
        return segmentSecond[segment];
    }

    /** The length of a segment [m]. */
    public double segmentLengthM(int segment) {
        return segmentLengthM[segment];
    }

    /** The arcs. */
    public int arcs() {
        return arcTarget.length;
    }

    /** The nodes. */
    public int nodes() {
        return firstArc.length - 1;
    }

    /** The turns the network forbids. */
    public TurnRestrictions turns() {
        return turns;
    }
}
