package io.github.stpiwc.tp;

import io.github.stpiwc.network.RoutingGraph;
import io.github.stpiwc.network.TurnRestrictions;
import java.util.Arrays;

/**
 * Shortest driving distances over the road network with oneways and turn restrictions respected: a
 * Dijkstra search bounded by a distance over the network's shared {@link RoutingGraph}. The router
 * holds only its heap; a search's slots ({@link SearchSlots}) are its thread's, reused by every
 * router on that thread from search to search, so that a search costs only what it settles and a
 * router a few hundred bytes whatever the map. What a search found is read before the thread's next
 * search (a matcher reads its router within one update). On a network without turn restrictions the
 * search settles nodes; with them, or with turns priced by their angle, it settles arcs (edge-based),
 * so that a turn from an arc onto the next is checked against the restrictions, and priced, at the
 * node they share. Not thread-safe: one router per matcher.
 */
final class RoadRouter {

    private final RoutingGraph graph;
    private final TurnRestrictions turns;
    private final boolean edgeBased;
    /** Slots that no search has reached: what a router answers before its first search. */
    private static final SearchSlots NONE = new SearchSlots();
    /** The nodes (node-based) or arcs (edge-based) the last search reached: its thread's slots. */
    private SearchSlots slots = NONE;
    private int source;
    private int arrivedBy;
    /** The heap of slots by distance. */
    private int[] heapNode = new int[64];
    private double[] heapKey = new double[64];
    private int heapSize;
    /** The length charged for a U-turn at a node: leaving it by the segment it was entered by [m]. */
    private final double uTurnM;
    /** F of the cost of a turn at a junction ({@link TpProbabilities#turnCostM}); 0: none [m]. */
    private final double turnCostM;

    /** Slots of its own, for every search (tests of a layout); null: its thread's. */
    private final SearchSlots own;

    /** A router that charges nothing for a U-turn at a node, nor for a turn. */
    RoadRouter(RoutingGraph graph) {
        this(graph, 0, 0);
    }

    /**
     * @param uTurnM    the length charged for a U-turn at a node, at the search's source as at a
     *                  target entered back along the segment the drive arrived by [m]
     * @param turnCostM F of the cost of any other turn at a junction ({@link TpProbabilities#turnCostM});
     *                  0: none, and the search settles nodes unless turns are restricted [m]
     */
    RoadRouter(RoutingGraph graph, double uTurnM, double turnCostM) {
        this(graph, uTurnM, turnCostM, null);
    }

    /** A router whose every search uses the slots given, rather than its thread's. */
    RoadRouter(RoutingGraph graph, SearchSlots own) {
        this(graph, 0, 0, own);
    }

    private RoadRouter(RoutingGraph graph, double uTurnM, double turnCostM, SearchSlots own) {
        this.graph = graph;
        this.turns = graph.turns();
        this.edgeBased = !turns.isEmpty() || turnCostM > 0;
        this.uTurnM = uTurnM;
        this.turnCostM = turnCostM;
        this.own = own;
        if (turnCostM > 0) {
            graph.prepareTurnCosts();
        }
    }

    /** The graph it searches. */
    RoutingGraph graph() {
        return graph;
    }

    /**
     * Settles everything within {@code boundM} of {@code source} by driving distance, having
     * arrived there on segment {@code arrivedBy} (-1: none, no turn is then restricted at the
     * source); afterwards {@link #distanceToEnter} and {@link #pathToEnter} answer.
     */
    void searchFrom(int from, int arrivedOn, double boundM) {
        slots = own != null ? own : SearchSlots.ofThread(graph, edgeBased);
        slots.clear();
        heapSize = 0;
        source = from;
        arrivedBy = arrivedOn;
        if (edgeBased) {
            searchArcs(boundM);
            return;
        }
        searchNodes(boundM);
    }

    /**
     * The driving distance from the last search's source to node {@code node}, entering segment
     * {@code segment} there by an allowed turn [m]; infinite when beyond the search's bound.
     */
    double distanceToEnter(int node, int segment) {
        if (!edgeBased) {
            int s = slots.slotOf(node);
            if (s < 0) {
                return Double.POSITIVE_INFINITY;
            }
            return slots.arc[s] >= 0 ? slots.dist[s] + uTurnInto(slots.arc[s], segment) : slots.dist[s];
        }
        if (node == source && turns.allows(arrivedBy, node, segment)) {
            return turnM(arrivedBy, node, segment);
        }
        int s = bestArcInto(node, segment);
        return s < 0 ? Double.POSITIVE_INFINITY : slots.dist[s] + turnM(graph.arcSegment(slots.key[s]) >>> 1, node, segment);
    }

    /**
     * The directed segments of the shortest drive from the last search's source to node
     * {@code node}, to enter segment {@code segment} there by an allowed turn; null when beyond the
     * bound.
     */
    int[] pathToEnter(int node, int segment) {
        if (!edgeBased) {
            return pathTo(node);
        }
        if (node == source && turns.allows(arrivedBy, node, segment)) {
            return new int[0];
        }
        int s = bestArcInto(node, segment);
        return s < 0 ? null : pathOf(s);
    }

    /**
     * The slot of the settled arc into a node with the least distance from which the turn onto
     * {@code segment} is allowed; -1 if none.
     */
    private int bestArcInto(int node, int segment) {
        int best = -1;
        double bestM = Double.POSITIVE_INFINITY;
        for (int i = graph.firstIn(node), end = graph.firstIn(node + 1); i < end; i++) {
            int a = graph.inArc(i);
            int s = slots.slotOf(a);
            if (s >= 0 && turns.allows(graph.arcSegment(a) >>> 1, node, segment)) {
                double m = slots.dist[s] + turnM(graph.arcSegment(a) >>> 1, node, segment);
                if (best < 0 || m < bestM) {
                    best = s;
                    bestM = m;
                }
            }
        }
        return best;
    }

    /**
     * What a U-turn adds between arc {@code arc} and segment {@code segment} [m]: {@link #uTurnM} when
     * they are one segment (the drive turns back along it at the node), else 0.
     */
    private double uTurnInto(int arc, int segment) {
        return graph.arcSegment(arc) >>> 1 == segment ? uTurnM : 0;
    }

    /**
     * What turning at a node from segment {@code from} onto segment {@code to} adds [m]: {@link #uTurnM}
     * back along the same segment; at a junction, with turns priced, the cost of the turn's angle;
     * else 0, as where the drive comes from no segment ({@code from} -1).
     */
    private double turnM(int from, int node, int to) {
        if (from == to) {
            return uTurnM;
        }
        if (turnCostM == 0 || from < 0 || !graph.junction(node)) {
            return 0;
        }
        return TpProbabilities.turnCostM(turnCostM, graph.turnRad(from, node, to));
    }

    /** The edge-based search: arcs settled by distance, each turn checked at the node it is made. */
    private void searchArcs(double boundM) {
        for (int b = graph.firstArc(source), end = graph.firstArc(source + 1); b < end; b++) {
            double len = graph.arcLengthM(b) + turnM(arrivedBy, source, graph.arcSegment(b) >>> 1);
            if (len <= boundM && turns.allows(arrivedBy, source, graph.arcSegment(b) >>> 1)) {
                int s = slots.slotFor(b);
                set(s, len, b, -1);
                push(s, len);
            }
        }
        while (heapSize > 0) {
            double d = heapKey[0];
            int sa = pop();
            if (d > slots.dist[sa]) {
                continue; // a stale entry
            }
            int a = slots.key[sa];
            int v = graph.arcTarget(a);
            int from = graph.arcSegment(a) >>> 1;
            for (int b = graph.firstArc(v), end = graph.firstArc(v + 1); b < end; b++) {
                double nd = d + graph.arcLengthM(b) + turnM(from, v, graph.arcSegment(b) >>> 1);
                if (nd > boundM) {
                    continue;
                }
                int at = slots.find(b);
                if ((at < 0 || nd < slots.dist[slots.slotAt(at)]) && turns.allows(from, v, graph.arcSegment(b) >>> 1)) {
                    int sb = at < 0 ? slots.add(b, ~at) : slots.slotAt(at);
                    set(sb, nd, b, sa);
                    push(sb, nd);
                }
            }
        }
    }

    /** The node-based search, without turn restrictions. */
    private void searchNodes(double boundM) {
        int s0 = slots.slotFor(source);
        set(s0, 0, -1, -1);
        push(s0, 0);
        while (heapSize > 0) {
            double d = heapKey[0];
            int su = pop();
            if (d > slots.dist[su]) {
                continue; // a stale entry
            }
            int u = slots.key[su];
            for (int a = graph.firstArc(u), end = graph.firstArc(u + 1); a < end; a++) {
                double nd = d + graph.arcLengthM(a) + (u == source ? uTurnInto(a, arrivedBy) : 0);
                if (nd > boundM) {
                    continue;
                }
                int v = graph.arcTarget(a);
                int at = slots.find(v);
                int sv;
                if (at >= 0) {
                    sv = slots.slotAt(at);
                    if (nd >= slots.dist[sv]) {
                        continue;
                    }
                } else {
                    sv = slots.add(v, ~at);
                }
                set(sv, nd, a, su);
                push(sv, nd);
            }
        }
    }

    /** Driving distance from the last search's source to a node [m]; infinite when beyond its bound. */
    double distanceM(int node) {
        int s = slots.slotOf(node);
        return s < 0 ? Double.POSITIVE_INFINITY : slots.dist[s];
    }

    /**
     * The directed segments (2·index, + 1 against way order) of the shortest path of the last search
     * from its source to a node, in travel order; null when the node is beyond the search's bound.
     */
    int[] pathTo(int node) {
        int s = slots.slotOf(node);
        return s < 0 ? null : pathOf(s);
    }

    /** The directed segments of the arcs by which a slot was reached, from the source on. */
    private int[] pathOf(int slot) {
        int n = 0;
        for (int x = slot; x >= 0 && slots.arc[x] >= 0; x = slots.before[x]) {
            n++;
        }
        int[] path = new int[n];
        for (int x = slot, i = n - 1; i >= 0; x = slots.before[x], i--) {
            path[i] = graph.arcSegment(slots.arc[x]);
        }
        return path;
    }

    private void set(int slot, double d, int arc, int before) {
        slots.dist[slot] = d;
        slots.arc[slot] = arc;
        slots.before[slot] = before;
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
