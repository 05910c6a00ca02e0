package io.github.stpiwc.tp;

import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import java.util.Arrays;

/**
 * Shortest driving distances over the road network with oneways respected: the segments as arcs
 * (two per two-way segment, one per oneway) in compressed adjacency arrays, and a Dijkstra search
 * bounded by a distance, whose buffers are reused from search to search so that a search costs
 * only the nodes it settles. Not thread-safe: one router per matcher.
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
     * Settles every node within {@code boundM} of {@code source} by driving distance; afterwards
     * {@link #distanceM(int)} answers for any node.
     */
    void searchFrom(int source, double boundM) {
        search++;
        if (search == Integer.MAX_VALUE) {
            Arrays.fill(stamp, 0);
            search = 1;
        }
        heapSize = 0;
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
