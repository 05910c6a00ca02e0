package io.github.stpiwc.network;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * The turns a network forbids: pairs of segments (from, to) that meet at a node, resolved from the
 * map's turn restrictions. A {@code no_*} restriction forbids its turn; an {@code only_*} one every
 * other turn out of its from-segment at its node. Looked up in sorted primitive arrays.
 */
public final class TurnRestrictions {

    /** A network without turn restrictions. */
    public static final TurnRestrictions NONE = new TurnRestrictions(new long[0], new boolean[0], 0, 0, 0);

    private final long[] forbidden;
    private final boolean[] viaVertex;
    private final int applied;
    private final int unresolved;
    private final int notApplied;

    private TurnRestrictions(long[] forbidden, boolean[] viaVertex, int applied, int unresolved, int notApplied) {
        this.forbidden = forbidden;
        this.viaVertex = viaVertex;
        this.applied = applied;
        this.unresolved = unresolved;
        this.notApplied = notApplied;
    }

    /** Car turn restrictions of the map left out as not expressible: via a way, or without their members. */
    public int notApplied() {
        return notApplied;
    }

    /** Whether any turn is forbidden. */
    public boolean isEmpty() {
        return forbidden.length == 0;
    }

    /** Restrictions applied to the network. */
    public int applied() {
        return applied;
    }

    /** Restrictions read whose ways or node are not (all) in the network, or do not meet: not applied. */
    public int unresolved() {
        return unresolved;
    }

    /** Forbidden turns, as (from, to) segment pairs. */
    public int forbiddenTurns() {
        return forbidden.length;
    }

    /**
     * Whether driving from segment {@code from} onto segment {@code to} at vertex {@code via} is
     * allowed; a {@code from} of -1 (nothing driven yet) is always allowed.
     */
    public boolean allows(int from, int via, int to) {
        if (from < 0 || via >= viaVertex.length || !viaVertex[via]) {
            return true;
        }
        return Arrays.binarySearch(forbidden, key(from, to)) < 0;
    }

    private static long key(int from, int to) {
        return ((long) from << 32) | (to & 0xffffffffL);
    }

    /** The turns the restrictions of a map forbid among the segments of a network. */
    public static TurnRestrictions resolve(List<TurnRestriction> read, int notApplied, List<RoadNode> nodes,
                                           List<RoadEdge> edges) {
        if (read.isEmpty()) {
            return notApplied == 0 ? NONE : new TurnRestrictions(new long[0], new boolean[0], 0, 0, notApplied);
        }
        Set<Long> ways = new HashSet<>();
        Set<Long> vias = new HashSet<>();
        for (TurnRestriction r : read) {
            ways.add(r.fromWay());
            ways.add(r.toWay());
            vias.add(r.viaNode());
        }
        Map<Long, List<RoadEdge>> byWay = new HashMap<>();
        Map<Long, List<RoadEdge>> atVia = new HashMap<>();
        for (RoadEdge e : edges) {
            if (ways.contains(e.wayId())) {
                byWay.computeIfAbsent(e.wayId(), k -> new ArrayList<>()).add(e);
            }
            for (RoadNode n : new RoadNode[] {e.first(), e.second()}) {
                if (vias.contains(n.osmId())) {
                    atVia.computeIfAbsent(n.osmId(), k -> new ArrayList<>()).add(e);
                }
            }
        }
        Set<Long> pairs = new HashSet<>();
        boolean[] via = new boolean[nodes.size()];
        int applied = 0;
        int unresolved = 0;
        for (TurnRestriction r : read) {
            List<RoadEdge> from = touching(byWay.get(r.fromWay()), r.viaNode());
            List<RoadEdge> to = touching(byWay.get(r.toWay()), r.viaNode());
            if (from.isEmpty() || to.isEmpty()) {
                unresolved++;
                continue;
            }
            applied++;
            via[vertexOf(from.get(0), r.viaNode())] = true;
            for (RoadEdge f : from) {
                if (r.only()) {
                    for (RoadEdge other : atVia.get(r.viaNode())) {
                        if (!to.contains(other)) {
                            pairs.add(key(f.index(), other.index()));
                        }
                    }
                } else {
                    for (RoadEdge t : to) {
                        pairs.add(key(f.index(), t.index()));
                    }
                }
            }
        }
        long[] sorted = pairs.stream().mapToLong(Long::longValue).sorted().toArray();
        return new TurnRestrictions(sorted, via, applied, unresolved, notApplied);
    }

    private static List<RoadEdge> touching(List<RoadEdge> segments, long viaNode) {
        List<RoadEdge> out = new ArrayList<>();
        if (segments != null) {
            for (RoadEdge e : segments) {
                if (e.first().osmId() == viaNode || e.second().osmId() == viaNode) {
                    out.add(e);
                }
            }
        }
        return out;
    }

    private static int vertexOf(RoadEdge e, long osmId) {
        return e.first().osmId() == osmId ? e.first().index() : e.second().index();
    }
}
