package io.github.stpiwc.network;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * Builds a {@link RoadNetwork} from ways (spec section 2): one segment per pair of consecutive
 * nodes; a way is cut where it references an unknown node, and a repeated node splits it (no
 * self-loops). Only nodes used by a segment become vertices. OSM node ids are looked up only here,
 * while loading, in primitive arrays; the network keeps each vertex's id in its {@link RoadNode}.
 *
 * <p>Each vertex and segment is made once, as its way arrives: no copy of them in arrays, and no
 * JGraphT graph ({@link RoadNetwork#graph()} builds it when asked), so that loading a region needs
 * little more heap than the network it leaves. Each combination of a way's tags is held once, in a
 * {@link WayTags} its segments share. One builder is fed from one thread.
 *
 * <p>A node id given twice is read once when both copies have the same coordinates, and refused
 * ({@link DuplicateNodeException}) when they do not; a way id given twice keeps its first copy,
 * the later ones dropped. Both are counted ({@link #duplicateNodes()}, {@link #duplicateWays()}).
 */
public final class RoadNetworkBuilder {

    /** Every node of the extract, until {@link #build} has found the last way's. */
    private NodeCoordinates coordinates = new NodeCoordinates();
    private final Map<WayTags, WayTags> tags = new HashMap<>();
    private int[] slots = new int[64];
    private final Chunks<RoadNode> nodes = new Chunks<>();
    private final Chunks<RoadEdge> edges = new Chunks<>();

    private final List<DeferredWay> deferred = new ArrayList<>();
    private WayOrigin firstWithoutSegment;
    private long waysCut;
    private long waysWithoutSegment;
    private long waysWithoutNodes;
    private long duplicateNodes;
    /** Way ids: the last one added while they come in ascending order, then the set of all of them. */
    private boolean anyWay;
    private long lastWayId;
    private LongSet wayIds;
    /** The ids of the ways added that gave no segment (no edge holds them), for {@link #wayIds}. */
    private long[] waysWithoutSegmentIds = new long[16];
    private long duplicateWays;

    /**
     * Declares a node that ways may reference.
     *
     * @throws DuplicateNodeException when the node before has the same id and other coordinates
     */
    public RoadNetworkBuilder node(long osmId, double latDeg, double lonDeg) {
        coordinates.add(osmId, latDeg, lonDeg);
        return this;
    }

    /**
     * Adds a way's segments.
     *
     * @param wayId   OSM way id
     * @param highway its highway class
     * @param name    its name, or an empty string
     * @param oneway  which directions may be driven
     * @param refs    its node ids in way order
     */
    public RoadNetworkBuilder way(long wayId, String highway, String name, Oneway oneway, long... refs) {
        return way(wayId, highway, name, oneway, refs, refs.length, 0, 0);
    }

    /**
     * The same, for a way read from a file at the given line and column, whose node ids are the
     * first {@code refCount} entries of {@code refs} (the array is not kept): where the way yields
     * no segment for want of known nodes, {@link #firstWayWithoutSegment()} names that place.
     */
    public RoadNetworkBuilder way(long wayId, String highway, String name, Oneway oneway, long[] refs, int refCount,
                                  long line, long column) {
        if (!firstCopy(wayId)) {
            duplicateWays++;
            return this;
        }
        if (slots.length < refCount) {
            slots = new int[Math.max(refCount, 2 * slots.length)];
        }
        for (int i = 0; i < refCount; i++) {
            slots[i] = coordinates.slotOf(refs[i]);
            if (slots[i] < 0) {
                // a node perhaps listed later in the file: decided when the network is built
                deferred.add(new DeferredWay(highway, name, oneway, Arrays.copyOf(refs, refCount),
                        new WayOrigin(wayId, refCount, line, column)));
                return this;
            }
        }
        addWay(wayId, highway, name, oneway, refs, refCount, line, column);
        return this;
    }

    /**
     * Whether a way id is new: compared with the last one while ids come in ascending order (as OSM
     * files list them), else looked up in the set of every id added, made when the order breaks.
     */
    private boolean firstCopy(long wayId) {
        if (wayIds == null) {
            if (!anyWay || wayId > lastWayId) {
                anyWay = true;
                lastWayId = wayId;
                return true;
            }
            if (wayId == lastWayId) {
                return false;
            }
            wayIds = new LongSet();
            for (int i = 0; i < edges.size(); i++) {
                wayIds.add(edges.get(i).wayId());
            }
            for (DeferredWay w : deferred) {
                wayIds.add(w.origin.wayId());
            }
            for (int i = 0; i < waysWithoutSegment; i++) {
                wayIds.add(waysWithoutSegmentIds[i]);
            }
            waysWithoutSegmentIds = null;
        }
        return wayIds.add(wayId);
    }

    /**
     * Where a way came from.
     *
     * @param wayId     its OSM id
     * @param nodeCount the nodes it names
     * @param line      its line in the file, 0 when not read from one
     * @param column    its column in the file, 0 when unknown
     */
    public record WayOrigin(long wayId, int nodeCount, long line, long column) {
    }

    /** A way that referenced a node not yet known. */
    private record DeferredWay(String highway, String name, Oneway oneway, long[] refs, WayOrigin origin) {
    }

    /**
     * The first way, in the order added, that gave no segment for want of two distinct known nodes;
     * null when there is none.
     */
    public WayOrigin firstWayWithoutSegment() {
        return firstWithoutSegment;
    }

    /**
     * Adds a way's segments; {@code slots[i]} holds the slot of its node i, -1 when the node is
     * missing (the way is cut there).
     */
    private void addWay(long wayId, String highway, String name, Oneway oneway, long[] refs, int refCount, long line,
                        long column) {
        boolean cut = false;
        int before = edges.size();
        WayTags wayTags = null;
        for (int i = 0; i + 1 < refCount; i++) {
            int a = slots[i];
            int b = slots[i + 1];
            if (a < 0 || b < 0) {
                cut = true;
                continue;
            }
            if (refs[i] == refs[i + 1]) {
                continue;
            }
            if (wayTags == null) {
                wayTags = tags.computeIfAbsent(new WayTags(highway, name, oneway), t -> t);
            }
            edges.add(new RoadEdge(edges.size(), wayId, i, vertex(refs[i], a), vertex(refs[i + 1], b), wayTags));
        }
        if (cut) {
            waysCut++;
        }
        if (edges.size() == before) {
            if (waysWithoutSegmentIds != null) {
                if (waysWithoutSegment == waysWithoutSegmentIds.length) {
                    waysWithoutSegmentIds = Arrays.copyOf(waysWithoutSegmentIds, 2 * waysWithoutSegmentIds.length);
                }
                waysWithoutSegmentIds[(int) waysWithoutSegment] = wayId;
            }
            waysWithoutSegment++;
            if (!twoKnownNodes(refs, refCount)) {
                waysWithoutNodes++;
                if (firstWithoutSegment == null) {
                    firstWithoutSegment = new WayOrigin(wayId, refCount, line, column);
                }
            }
        }
    }

    /** Whether a way names at least two distinct nodes known to the builder ({@code slots} filled for it). */
    private boolean twoKnownNodes(long[] refs, int refCount) {
        long first = 0;
        boolean any = false;
        for (int i = 0; i < refCount; i++) {
            if (slots[i] >= 0) {
                if (any && refs[i] != first) {
                    return true;
                }
                if (!any) {
                    first = refs[i];
                    any = true;
                }
            }
        }
        return false;
    }

    /** The vertex of a node, made on its first use by a segment. */
    private RoadNode vertex(long osmId, int slot) {
        int v = coordinates.vertex(slot);
        if (v >= 0) {
            return nodes.get(v);
        }
        RoadNode n = new RoadNode(nodes.size(), osmId, coordinates.lat(slot), coordinates.lon(slot));
        coordinates.setVertex(slot, n.index());
        nodes.add(n);
        return n;
    }

    /** Ways cut at one or more unknown nodes so far (final once {@link #build} has run). */
    public long waysCut() {
        return waysCut;
    }

    /**
     * Ways that gave no segment because fewer than two distinct nodes of theirs are known, so far
     * (final once {@link #build} has run); a subset of {@link #waysWithoutSegment()}.
     */
    public long waysWithoutNodes() {
        return waysWithoutNodes;
    }

    /** Ways that gave no segment so far (final once {@link #build} has run). */
    public long waysWithoutSegment() {
        return waysWithoutSegment;
    }

    /**
     * Node ids given more than once at the same coordinates, each extra copy counted (final once
     * {@link #build} has run; the copies of a node not yet next to each other in id order are found
     * when the nodes are first looked up).
     */
    public long duplicateNodes() {
        return coordinates == null ? duplicateNodes : coordinates.duplicates();
    }

    /** Way ids given more than once, each later copy counted: those copies are dropped, the first kept. */
    public long duplicateWays() {
        return duplicateWays;
    }

    /** Segments so far. */
    public int segmentCount() {
        return edges.size();
    }

    /** Vertices so far. */
    public int nodeCount() {
        return nodes.size();
    }

    private final List<TurnRestriction> restrictions = new ArrayList<>();
    private int restrictionsNotApplied;

    /** Counts a car turn restriction that is not applied: via a way, or without its members. */
    public RoadNetworkBuilder restrictionNotApplied() {
        restrictionsNotApplied++;
        return this;
    }

    /** Adds a turn restriction of the map; it is resolved against the segments when the network is built. */
    public RoadNetworkBuilder restriction(TurnRestriction r) {
        restrictions.add(r);
        return this;
    }

    /** The turn restrictions added. */
    public int restrictionCount() {
        return restrictions.size();
    }

    /**
     * The network of the ways added, with its spatial index built.
     *
     * @throws DuplicateNodeException when a node id was given twice with other coordinates
     */
    public RoadNetwork build(String profile) {
        RoadNetwork network = buildNetwork(profile);
        network.restrictTurns(TurnRestrictions.resolve(restrictions, restrictionsNotApplied, network.nodes(),
                network.edges()));
        return network;
    }

    private RoadNetwork buildNetwork(String profile) {
        if (coordinates == null) {
            throw new IllegalStateException("this builder has built its network: use a new builder for another");
        }
        for (DeferredWay w : deferred) {
            int n = w.refs.length;
            if (slots.length < n) {
                slots = new int[n];
            }
            for (int i = 0; i < n; i++) {
                slots[i] = coordinates.slotOf(w.refs[i]);
            }
            addWay(w.origin.wayId(), w.highway, w.name, w.oneway, w.refs, n, w.origin.line(), w.origin.column());
        }
        deferred.clear();
        // nodes added after the last look-up, out of id order, may repeat an id
        coordinates.checkDuplicates();
        // the ids are no longer needed: let the grid be built in the heap they held
        duplicateNodes = coordinates.duplicates();
        coordinates = null;
        wayIds = null;
        waysWithoutSegmentIds = null;
        tags.clear();
        List<RoadNode> vertices = nodes.drain(new RoadNode[0]);
        List<RoadEdge> segments = edges.drain(new RoadEdge[0]);
        return new RoadNetwork(vertices, segments, profile, new SegmentGrid(segments));
    }
}
