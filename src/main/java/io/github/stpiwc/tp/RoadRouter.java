package io.github.stpiwc.tp;

import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.network.TurnRestrictions;
import java.util.Arrays;

/**
 * Shortest driving distances over the road network with oneways and turn restrictions respected:
 * the segments as arcs (two per two-way segment, one per oneway) in compressed adjacency arrays, and
 * a Dijkstra search bounded by a distance, whose buffers are reused from search to search so that a
 * search costs only what it settles. On a network without turn restrictions the search settles
 * nodes; with them it settles arcs (edge-based), so that a turn from an arc onto the next is checked
 * against the restrictions at the node they share. Not thread-safe: one router per matcher.
 */
final class RoadRouter {

    private final int[] firstArc;
    private final int[] arcTarget;
    private final double[] arcLengthM;
    /** The directed segment of each arc: 2·segment index, + 1 against way order. */
    private final int[] arcSegment;
    private final double[] segmentLengthM;
    private final int[] segmentFirst;
    private final int[] segmentSecond;

    private final double[] dist;
    /** The arc by which the last search reached each node; -1 at its source. */
    private final int[] viaArc;
    private final int[] stamp;
    private int search;
    private final TurnRestrictions turns;
    /** Edge-based search (with turn restrictions): the best distance, search stamp and arc before, per arc. */
    private final double[] arcDist;
    private final int[] arcStamp;
    private final int[] arcBefore;
    /** Arcs into each node, for the edge-based search: {@code inArc[firstIn[v] .. firstIn[v + 1])}. */
    private final int[] firstIn;
    private final int[] inArc;
    private int source;
    private int arrivedBy;
    private int[] heapNode = new int[64];
    private double[] heapKey = new double[64];
    private int heapSize;

    RoadRouter(RoadNetwork network) {
        int nodes = network.nodes().size();
        int segments = network.edges().size();
        segmentLengthM = new double[segments];
        segmentFirst = new int[segments];
        segmentSecond = new int[segments];
        int[] outDegree = new int[nodes + 1];
        for (RoadEdge e : network.edges()) {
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
        for (RoadEdge e : network.edges()) {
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
        dist = new double[nodes];
        viaArc = new int[nodes];
        stamp = new int[nodes];
        turns = network.turnRestrictions();
        if (turns.isEmpty()) {
            arcDist = null;
            arcStamp = null;
            arcBefore = null;
            firstIn = null;
            inArc = null;
        } else {
            arcDist = new double[arcs];
            arcStamp = new int[arcs];
            arcBefore = new int[arcs];
            firstIn = new int[nodes + 1];
            for (int a = 0; a < arcs; a++) {
                firstIn[arcTarget[a] + 1]++;
            }
            for (int i = 0; i < nodes; i++) {
                firstIn[i + 1] += firstIn[i];
            }
            inArc = new int[arcs];
            int[] at = Arrays.copyOf(firstIn, nodes);
            for (int a = 0; a < arcs; a++) {
                inArc[at[arcTarget[a]]++] = a;
            }
        }
    }

    /** Whether a segment may be driven in way order ({@code wayOrder}) or against it. */
    static boolean canDrive(RoadEdge e, boolean wayOrder) {
        return switch (e.oneway()) {
            case NO -> true;
            case FORWARD -> wayOrder;
            case BACKWARD -> !wayOrder;
        };
    }

    /** Length of a segment [m]. */
    double lengthM(RoadEdge e) {
        return segmentLengthM[e.index()];
    }

    /**
     * Settles everything within {@code boundM} of {@code source} by driving distance, having
     * arrived there on segment {@code arrivedBy} (-1: none, no turn is then restricted at the
     * source); afterwards {@link #distanceToEnter} and {@link #pathToEnter} answer.
     */
    void searchFrom(int from, int arrivedOn, double boundM) {
        search++;
        if (search == Integer.MAX_VALUE) {
            Arrays.fill(stamp, 0);
            if (arcStamp != null) {
                Arrays.fill(arcStamp, 0);
            }
            search = 1;
        }
        heapSize = 0;
        source = from;
        arrivedBy = arrivedOn;
        if (arcDist != null) {
            searchArcs(boundM);
            return;
        }
        searchFrom(from, boundM);
    }

    /**
     * The driving distance from the last search's source to node {@code node}, entering segment
     * {@code segment} there by an allowed turn [m]; infinite when beyond the search's bound.
     */
    double distanceToEnter(int node, int segment) {
        if (arcDist == null) {
            return distanceM(node);
        }
        int a = bestArcInto(node, segment);
        if (a == -1) {
            return node == source && turns.allows(arrivedBy, node, segment) ? 0 : Double.POSITIVE_INFINITY;
        }
        return node == source && turns.allows(arrivedBy, node, segment) ? 0 : arcDist[a];
    }

    /**
     * The directed segments of the shortest drive from the last search's source to node
     * {@code node}, to enter segment {@code segment} there by an allowed turn; null when beyond the
     * bound.
     */
    int[] pathToEnter(int node, int segment) {
        if (arcDist == null) {
            return pathTo(node);
        }
        if (node == source && turns.allows(arrivedBy, node, segment)) {
            return new int[0];
        }
        int a = bestArcInto(node, segment);
        if (a < 0) {
            return null;
        }
        int n = 0;
        for (int x = a; x >= 0; x = arcBefore[x]) {
            n++;
        }
        int[] path = new int[n];
        for (int x = a, i = n - 1; x >= 0; x = arcBefore[x], i--) {
            path[i] = arcSegment[x];
        }
        return path;
    }

    /** The settled arc into a node with the least distance from which the turn onto {@code segment} is allowed; -1 if none. */
    private int bestArcInto(int node, int segment) {
        int best = -1;
        for (int i = firstIn[node]; i < firstIn[node + 1]; i++) {
            int a = inArc[i];
            if (arcStamp[a] == search && turns.allows(arcSegment[a] >>> 1, node, segment)
                    && (best < 0 || arcDist[a] < arcDist[best])) {
                best = a;
            }
        }
        return best;
    }

    /** The edge-based search: arcs settled by distance, each turn checked at the node it is made. */
    private void searchArcs(double boundM) {
        for (int b = firstArc[source]; b < firstArc[source + 1]; b++) {
            if (arcLengthM[b] <= boundM && turns.allows(arrivedBy, source, arcSegment[b] >>> 1)) {
                setArc(b, arcLengthM[b], -1);
                push(b, arcLengthM[b]);
            }
        }
        while (heapSize > 0) {
            double d = heapKey[0];
            int a = pop();
            if (d > arcDist[a]) {
                continue; // a stale entry
            }
            int v = arcTarget[a];
            int from = arcSegment[a] >>> 1;
            for (int b = firstArc[v]; b < firstArc[v + 1]; b++) {
                double nd = d + arcLengthM[b];
                if (nd <= boundM && (arcStamp[b] != search || nd < arcDist[b])
                        && turns.allows(from, v, arcSegment[b] >>> 1)) {
                    setArc(b, nd, a);
                    push(b, nd);
                }
            }
        }
    }

    private void setArc(int arc, double d, int before) {
        arcStamp[arc] = search;
        arcDist[arc] = d;
        arcBefore[arc] = before;
    }

    /** The node-based search, without turn restrictions. */
    private void searchFrom(int source, double boundM) {
        set(source, 0, -1);
        push(source, 0);
        while (heapSize > 0) {
            double d = heapKey[0];
            int u = pop();
            if (d > dist[u]) {
                continue; // a stale entry
            }
            for (int a = firstArc[u]; a < firstArc[u + 1]; a++) {
                double nd = d + arcLengthM[a];
                int v = arcTarget[a];
                if (nd <= boundM && (stamp[v] != search || nd < dist[v])) {
                    set(v, nd, a);
                    push(v, nd);
                }
            }
        }
    }

    /** Driving distance from the last search's source [m]; infinite when beyond its bound. */
    double distanceM(int node) {
        return stamp[node] == search ? dist[node] : Double.POSITIVE_INFINITY;
    }

    /**
     * The directed segments (2·index, + 1 against way order) of the shortest path of the last search
     * from its source to a node, in travel order; null when the node is beyond the search's bound.
     */
    int[] pathTo(int node) {
        if (stamp[node] != search) {
            return null;
        }
        int n = 0;
        for (int v = node; viaArc[v] >= 0; v = leaves(viaArc[v])) {
            n++;
        }
        int[] path = new int[n];
        int v = node;
        for (int i = n - 1; i >= 0; i--) {
            int a = viaArc[v];
            path[i] = arcSegment[a];
            v = leaves(a);
        }
        return path;
    }

    /** The node an arc leaves. */
    private int leaves(int arc) {
        int code = arcSegment[arc];
        return (code & 1) == 0 ? segmentFirst[code >>> 1] : segmentSecond[code >>> 1];
    }

    private void set(int node, double d, int arc) {
        stamp[node] = search;
        dist[node] = d;
        viaArc[node] = arc;
    }

    private void push(int node, double key) {
        if (heapSize == heapNode.length) {
            heapNode = Arrays.copyOf(heapNode, heapSize * 2);
            heapKey = Arrays.copyOf(heapKey, heapSize * 2);
        }
        int i = heapSize++;
        while (i > 0) {
            int parent = (i - 1) >>> 1;
            if (heapKey[parent] <= key) {
                break;
            }
            heapNode[i] = heapNode[parent];
            heapKey[i] = heapKey[parent];
            i = parent;
        }
        heapNode[i] = node;
        heapKey[i] = key;
    }

    private int pop() {
        int top = heapNode[0];
        int lastNode = heapNode[--heapSize];
        double lastKey = heapKey[heapSize];
        int i = 0;
        while (true) {
            int child = 2 * i + 1;
            if (child >= heapSize) {
                break;
            }
            if (child + 1 < heapSize && heapKey[child + 1] < heapKey[child]) {
                child++;
            }
            if (heapKey[child] >= lastKey) {
                break;
            }
            heapNode[i] = heapNode[child];
            heapKey[i] = heapKey[child];
            i = child;
        }
        if (heapSize > 0) {
            heapNode[i] = lastNode;
            heapKey[i] = lastKey;
        }
        return top;
    }
}
