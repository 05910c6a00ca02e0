package io.github.stpiwc.network;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.jgrapht.graph.Multigraph;

/**
 * Builds a {@link RoadNetwork} from ways (spec section 2): one segment per pair of consecutive
 * nodes; a way is cut where it references an unknown node, and a repeated node splits it (no
 * self-loops). Only nodes used by a segment become vertices.
 *
 * <p>The JGraphT graph is filled on a writer thread, in batches handed over as ways arrive, so
 * that a reader that streams a file overlaps parsing with building the graph; {@link #build}
 * waits for it. One builder is fed from one thread.
 */
public final class RoadNetworkBuilder {

    /** Segments handed to the graph writer at a time. */
    private static final int BATCH = 8192;

    private final NodeCoordinates coordinates = new NodeCoordinates();
    private final Map<String, String> highways = new HashMap<>();
    private final Multigraph<RoadNode, RoadEdge> graph = new Multigraph<>(null, null, false);
    private final List<RoadNode> nodes = new ArrayList<>();
    private final List<RoadEdge> edges = new ArrayList<>();
    private List<RoadNode> newVertices = new ArrayList<>();
    private List<RoadEdge> newEdges = new ArrayList<>();
    private ExecutorService writer;
    private Future<?> written;
    private final List<DeferredWay> deferred = new ArrayList<>();
    private WayOrigin firstWithoutSegment;
    private long waysCut;
    private long waysWithoutSegment;

    /** Declares a node that ways may reference. */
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
        return way(wayId, highway, name, oneway, refs, 0, 0);
    }

    /**
     * The same, for a way read from a file at the given line and column: where the way yields no
     * segment, {@link #firstWayWithoutSegment()} names that place.
     */
    public RoadNetworkBuilder way(long wayId, String highway, String name, Oneway oneway, long[] refs, long line,
                                  long column) {
        int[] slots = slotsOf(refs);
        if (slots == null) {
            // a node perhaps listed later in the file: decided when the network is built
            deferred.add(new DeferredWay(highway, name, oneway, refs.clone(),
                    new WayOrigin(wayId, refs.length, line, column)));
            return this;
        }
        addWay(wayId, highway, name, oneway, refs, slots, line, column);
        return this;
    }

    /** The slots of every node of a way, or null when one is not known (yet). */
    private int[] slotsOf(long[] refs) {
        int[] slots = new int[refs.length];
        for (int i = 0; i < refs.length; i++) {
            slots[i] = coordinates.slotOf(refs[i]);
            if (slots[i] < 0) {
                return null;
            }
        }
        return slots;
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

    /** The first way, in the order added, that gave no segment; null when every way gave one. */
    public WayOrigin firstWayWithoutSegment() {
        return firstWithoutSegment;
    }

    /** Adds a way's segments; {@code slots[i]} is the slot of node i, -1 when missing (the way is cut). */
    private void addWay(long wayId, String highway, String name, Oneway oneway, long[] refs, int[] slots, long line,
                        long column) {
        boolean cut = false;
        int before = edges.size();
        String sharedHighway = highways.computeIfAbsent(highway, h -> h);
        for (int i = 0; i + 1 < refs.length; i++) {
            int a = slots[i];
            int b = slots[i + 1];
            if (a < 0 || b < 0) {
                cut = true;
                continue;
            }
            if (refs[i] == refs[i + 1]) {
                continue;
            }
            RoadNode na = vertex(refs[i], a);
            RoadNode nb = vertex(refs[i + 1], b);
            RoadEdge e = new RoadEdge(edges.size(), wayId, i, na, nb, sharedHighway, name, oneway);
            edges.add(e);
            newEdges.add(e);
        }
        if (newEdges.size() >= BATCH) {
            handOver();
        }
        if (cut) {
            waysCut++;
        }
        if (edges.size() == before) {
            waysWithoutSegment++;
            if (firstWithoutSegment == null) {
                firstWithoutSegment = new WayOrigin(wayId, refs.length, line, column);
            }
        }
    }

    private RoadNode vertex(long osmId, int slot) {
        RoadNode n = coordinates.vertex(slot);
        if (n == null) {
            n = new RoadNode(nodes.size(), osmId, coordinates.lat(slot), coordinates.lon(slot));
            coordinates.setVertex(slot, n);
            nodes.add(n);
            newVertices.add(n);
        }
        return n;
    }

    /** Ways cut at one or more unknown nodes so far (final once {@link #build} has run). */
    public long waysCut() {
        return waysCut;
    }

    /** Ways that gave no segment so far (final once {@link #build} has run). */
    public long waysWithoutSegment() {
        return waysWithoutSegment;
    }

    /** Segments so far. */
    public int segmentCount() {
        return edges.size();
    }

    /** Vertices so far. */
    public int nodeCount() {
        return nodes.size();
    }

    /** Hands the vertices and segments made since the last hand-over to the graph writer. */
    private void handOver() {
        if (newEdges.isEmpty() && newVertices.isEmpty()) {
            return;
        }
        if (writer == null) {
            writer = Executors.newSingleThreadExecutor(r -> {
                Thread t = new Thread(r, "road-graph-writer");
                t.setDaemon(true);
                return t;
            });
        }
        List<RoadNode> vs = newVertices;
        List<RoadEdge> es = newEdges;
        newVertices = new ArrayList<>();
        newEdges = new ArrayList<>();
        // the single writer runs batches in order: a segment's vertices are always added before it
        written = writer.submit(() -> {
            for (RoadNode v : vs) {
                graph.addVertex(v);
            }
            for (RoadEdge e : es) {
                graph.addEdge(e.first(), e.second(), e);
            }
        });
    }

    /** The network of the ways added, with its spatial index built. */
    public RoadNetwork build(String profile) {
        for (DeferredWay w : deferred) {
            int[] slots = new int[w.refs.length];
            for (int i = 0; i < slots.length; i++) {
                slots[i] = coordinates.slotOf(w.refs[i]);
            }
            addWay(w.origin.wayId(), w.highway, w.name, w.oneway, w.refs, slots, w.origin.line(), w.origin.column());
        }
        deferred.clear();
        handOver();
        // the spatial index is built here while the writer finishes the graph
        RoadNetwork network = new RoadNetwork(graph, nodes, edges, profile);
        if (writer != null) {
            try {
                written.get();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IllegalStateException("interrupted while building the road graph", e);
            } catch (ExecutionException e) {
                throw new IllegalStateException("cannot build the road graph: " + e.getCause(), e.getCause());
            } finally {
                writer.shutdown();
                writer = null;
            }
        }
        return network;
    }
}
