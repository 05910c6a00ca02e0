package io.github.stpiwc.network;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.ThreadPoolExecutor;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.Future;

/**
 * Builds a {@link RoadNetwork} from ways (spec section 2): one segment per pair of consecutive
 * nodes; a way is cut where it references an unknown node, and a repeated node splits it (no
 * self-loops). Only nodes used by a segment become vertices. OSM node ids are looked up only here,
 * while loading; the network keeps each vertex's id in its {@link RoadNode}.
 *
 * <p>The thread that feeds the builder only decides: which nodes become vertices and which pairs
 * become segments, written to primitive arrays, from which it also builds the spatial grid. A
 * writer thread makes the {@link RoadNode} and {@link RoadEdge} objects (each combination of a
 * way's tags once, in a {@link WayTags} its segments share), in batches handed over as ways arrive, so that a reader
 * that streams a file overlaps parsing with making them; {@link #build} waits for it. No JGraphT
 * graph is built: {@link RoadNetwork#graph()} builds it when asked. One builder is fed from one
 * thread.
 */
public final class RoadNetworkBuilder {

    /** Segments handed to the graph writer at a time. */
    private static final int BATCH = 8192;

    private final NodeCoordinates coordinates = new NodeCoordinates();
    private final Map<String, String> highways = new HashMap<>();

    // what the feeding thread has decided; the writer reads entries below a hand-over's bounds only
    private long[] vertexOsmId = new long[1024];
    private double[] vertexLat = new double[1024];
    private double[] vertexLon = new double[1024];
    private int vertexCount;
    private int[] segmentFirst = new int[1024];
    private int[] segmentSecond = new int[1024];
    private int[] segmentPosition = new int[1024];
    private int[] segmentWay = new int[1024];
    private int segmentCount;
    private long[] wayIds = new long[256];
    private String[] wayHighway = new String[256];
    private String[] wayName = new String[256];
    private Oneway[] wayOneway = new Oneway[256];
    private int wayCount;
    private int handedVertices;
    private int handedSegments;
    private int[] slots = new int[64];

    // the writer's side
    private final List<RoadNode> nodes = new ArrayList<>();
    private final List<RoadEdge> edges = new ArrayList<>();
    private final Map<WayTags, WayTags> tags = new HashMap<>();
    /** The tags of way w, made with its first segment. */
    private final List<WayTags> ways = new ArrayList<>();
    private ExecutorService writer;
    private final List<Future<?>> written = new ArrayList<>();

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
        return way(wayId, highway, name, oneway, refs, refs.length, 0, 0);
    }

    /**
     * The same, for a way read from a file at the given line and column, whose node ids are the
     * first {@code refCount} entries of {@code refs} (the array is not kept): where the way yields
     * no segment, {@link #firstWayWithoutSegment()} names that place.
     */
    public RoadNetworkBuilder way(long wayId, String highway, String name, Oneway oneway, long[] refs, int refCount,
                                  long line, long column) {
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

    /**
     * Adds a way's segments; {@code slots[i]} holds the slot of its node i, -1 when the node is
     * missing (the way is cut there).
     */
    private void addWay(long wayId, String highway, String name, Oneway oneway, long[] refs, int refCount, long line,
                        long column) {
        boolean cut = false;
        int before = segmentCount;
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
            if (segmentCount == before) {
                addWayTags(wayId, highway, name, oneway);
            }
            addSegment(vertex(refs[i], a), vertex(refs[i + 1], b), i);
        }
        if (segmentCount - handedSegments >= BATCH) {
            handOver();
        }
        if (cut) {
            waysCut++;
        }
        if (segmentCount == before) {
            waysWithoutSegment++;
            if (firstWithoutSegment == null) {
                firstWithoutSegment = new WayOrigin(wayId, refCount, line, column);
            }
        }
    }

    private void addWayTags(long wayId, String highway, String name, Oneway oneway) {
        if (wayCount == wayIds.length) {
            int n = 2 * wayCount;
            wayIds = Arrays.copyOf(wayIds, n);
            wayHighway = Arrays.copyOf(wayHighway, n);
            wayName = Arrays.copyOf(wayName, n);
            wayOneway = Arrays.copyOf(wayOneway, n);
        }
        wayIds[wayCount] = wayId;
        wayHighway[wayCount] = highways.computeIfAbsent(highway, h -> h);
        wayName[wayCount] = name;
        wayOneway[wayCount] = oneway;
        wayCount++;
    }

    private void addSegment(int first, int second, int position) {
        if (segmentCount == segmentFirst.length) {
            int n = 2 * segmentCount;
            segmentFirst = Arrays.copyOf(segmentFirst, n);
            segmentSecond = Arrays.copyOf(segmentSecond, n);
            segmentPosition = Arrays.copyOf(segmentPosition, n);
            segmentWay = Arrays.copyOf(segmentWay, n);
        }
        segmentFirst[segmentCount] = first;
        segmentSecond[segmentCount] = second;
        segmentPosition[segmentCount] = position;
        segmentWay[segmentCount] = wayCount - 1;
        segmentCount++;
    }

    /** The vertex index of a node, made a vertex on its first use by a segment. */
    private int vertex(long osmId, int slot) {
        int v = coordinates.vertex(slot);
        if (v < 0) {
            if (vertexCount == vertexOsmId.length) {
                int n = 2 * vertexCount;
                vertexOsmId = Arrays.copyOf(vertexOsmId, n);
                vertexLat = Arrays.copyOf(vertexLat, n);
                vertexLon = Arrays.copyOf(vertexLon, n);
            }
            v = vertexCount++;
            vertexOsmId[v] = osmId;
            vertexLat[v] = coordinates.lat(slot);
            vertexLon[v] = coordinates.lon(slot);
            coordinates.setVertex(slot, v);
        }
        return v;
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
        return segmentCount;
    }

    /** Vertices so far. */
    public int nodeCount() {
        return vertexCount;
    }

    /**
     * Hands the vertices and segments decided since the last hand-over to the graph writer. The
     * task holds the arrays of this moment: entries below its bounds were written before it was
     * submitted and are never written again, so the writer reads them safely while this thread
     * appends further entries or moves on to larger arrays.
     */
    private void handOver() {
        if (segmentCount == handedSegments && vertexCount == handedVertices) {
            return;
        }
        if (writer == null) {
            // one thread runs the batches in order; it ends when idle, should a read fail and never build
            ThreadPoolExecutor single = new ThreadPoolExecutor(1, 1, 1, TimeUnit.SECONDS, new LinkedBlockingQueue<>(),
                    r -> {
                        Thread t = new Thread(r, "road-network-writer");
                        t.setDaemon(true);
                        return t;
                    });
            single.allowCoreThreadTimeOut(true);
            writer = single;
        }
        Batch batch = new Batch(handedVertices, handedSegments);
        handedVertices = vertexCount;
        handedSegments = segmentCount;
        // the single writer runs batches in order: a segment's vertices are always made before it
        written.add(writer.submit(batch::write));
    }

    /** Vertices {@code [fromVertex, toVertex)} and segments {@code [fromSegment, toSegment)}, for the writer. */
    private final class Batch {
        private final int fromVertex;
        private final int toVertex;
        private final long[] osmId;
        private final double[] lat;
        private final double[] lon;
        private final int fromSegment;
        private final int toSegment;
        private final int[] first;
        private final int[] second;
        private final int[] position;
        private final int[] way;
        private final long[] wayId;
        private final String[] highway;
        private final String[] name;
        private final Oneway[] oneway;

        /** What was decided from the given vertex and segment on, in the arrays of this moment. */
        Batch(int fromVertex, int fromSegment) {
            this.fromVertex = fromVertex;
            this.toVertex = vertexCount;
            this.osmId = vertexOsmId;
            this.lat = vertexLat;
            this.lon = vertexLon;
            this.fromSegment = fromSegment;
            this.toSegment = segmentCount;
            this.first = segmentFirst;
            this.second = segmentSecond;
            this.position = segmentPosition;
            this.way = segmentWay;
            this.wayId = wayIds;
            this.highway = wayHighway;
            this.name = wayName;
            this.oneway = wayOneway;
        }

        void write() {
            for (int v = fromVertex; v < toVertex; v++) {
                RoadNode n = new RoadNode(v, osmId[v], lat[v], lon[v]);
                nodes.add(n);
            }
            for (int s = fromSegment; s < toSegment; s++) {
                int w = way[s];
                // a way's segments are consecutive: its tags are made with its first segment
                if (w == ways.size()) {
                    WayTags t = new WayTags(highway[w], name[w], oneway[w]);
                    ways.add(tags.computeIfAbsent(t, k -> k));
                }
                edges.add(new RoadEdge(s, wayId[w], position[s], nodes.get(first[s]), nodes.get(second[s]),
                        ways.get(w)));
            }
        }
    }

    /** The network of the ways added, with its spatial index built. */
    public RoadNetwork build(String profile) {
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
        handOver();
        // the grid is built from the arrays here while the writer finishes the objects
        SegmentGrid grid = new SegmentGrid(segmentCount, Arrays.copyOf(segmentFirst, segmentCount),
                Arrays.copyOf(segmentSecond, segmentCount), Arrays.copyOf(vertexLat, vertexCount),
                Arrays.copyOf(vertexLon, vertexCount));
        if (writer != null) {
            try {
                for (Future<?> batch : written) {
                    batch.get();
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IllegalStateException("interrupted while building the road network", e);
            } catch (ExecutionException e) {
                throw new IllegalStateException("cannot build the road network: " + e.getCause(), e.getCause());
            } finally {
                writer.shutdown();
                writer = null;
            }
        }
        ways.clear();
        tags.clear();
        return new RoadNetwork(nodes, edges, profile, grid);
    }
}
