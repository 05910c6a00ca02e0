package io.github.stpiwc.network;

import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.geo.Planar;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.Consumer;
import org.jgrapht.graph.Multigraph;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.index.strtree.STRtree;

/**
 * The road network of spec section 2: its nodes and segments in dense lists, and the segments in a
 * spatial index (a uniform grid over their bounding boxes in degrees, or on request a JTS
 * {@link STRtree}) so that the candidates of a window are found without scanning the whole graph.
 * The JGraphT {@link Multigraph} of the thesis is built from the lists when first asked for
 * ({@link #graph()}); matching never asks for it, so a region's map holds no graph.
 */
public final class RoadNetwork {

    /** Graphs built by {@link #graph()} in this JVM: a probe for the tests that only {@code network} builds one. */
    static final AtomicInteger GRAPHS_BUILT = new AtomicInteger();

    private volatile Multigraph<RoadNode, RoadEdge> graph;
    private final List<RoadNode> nodes;
    private final List<RoadEdge> edges;
    private final String profile;
    private final SegmentGrid grid;
    private volatile STRtree strTree;
    private volatile TurnRestrictions turns = TurnRestrictions.NONE;
    private volatile RoutingGraph routing;

    /**
     * @param graph   the road graph, built from {@code nodes} and {@code edges}
     * @param nodes   every vertex, at its {@link RoadNode#index()}
     * @param edges   every segment, at its {@link RoadEdge#index()}
     * @param profile the road profile the network was read with
     */
    public RoadNetwork(Multigraph<RoadNode, RoadEdge> graph, List<RoadNode> nodes, List<RoadEdge> edges,
                       String profile) {
        this(graph, nodes, edges, profile, SegmentGrid.of(nodes, edges));
    }

    /** The same, with the grid of the segments already built and the graph built on first use. */
    RoadNetwork(List<RoadNode> nodes, List<RoadEdge> edges, String profile, SegmentGrid grid) {
        this(null, nodes, edges, profile, grid);
    }

    private RoadNetwork(Multigraph<RoadNode, RoadEdge> graph, List<RoadNode> nodes, List<RoadEdge> edges,
                        String profile, SegmentGrid grid) {
        this.graph = graph;
        this.nodes = Collections.unmodifiableList(nodes);
        this.edges = Collections.unmodifiableList(edges);
        this.profile = profile;
        this.grid = grid;
    }

    private STRtree strTree() {
        STRtree t = strTree;
        if (t == null) {
            synchronized (this) {
                t = strTree;
                if (t == null) {
                    t = new STRtree();
                    for (RoadEdge e : edges) {
                        t.insert(envelopeOf(e), e);
                    }
                    t.build();
                    strTree = t;
                }
            }
        }
        return t;
    }

    /** A segment's box, its longitudes unwrapped as the grid's ({@link SegmentGrid#unwrap}). */
    private Envelope envelopeOf(RoadEdge e) {
        return new Envelope(grid.minLon(e), grid.maxLon(e), e.first().latDeg(), e.second().latDeg());
    }

    /** The turns the map's turn restrictions forbid; {@link TurnRestrictions#NONE} when it has none. */
    public TurnRestrictions turnRestrictions() {
        return turns;
    }

    /** Sets the turn restrictions, once, while the network is built. */
    void restrictTurns(TurnRestrictions resolved) {
        synchronized (this) {
            this.turns = resolved;
            this.routing = null;
        }
    }

    /**
     * The network as a router drives it, with its turn restrictions: built on the first call (once,
     * whichever thread asks), then kept and shared by every matcher and thread.
     */
    public RoutingGraph routingGraph() {
        RoutingGraph r = routing;
        if (r == null) {
            synchronized (this) {
                r = routing;
                if (r == null) {
                    r = new RoutingGraph(nodes, edges, turns);
                    routing = r;
                }
            }
        }
        return r;
    }

    /**
     * The JGraphT graph: undirected, parallel segments allowed, no self-loops; its vertices are
     * {@link #nodes()} and its edges {@link #edges()}, each in index order. Built on the first call
     * (once, whichever thread asks), then kept: on a region's map it costs over 200 bytes a segment.
     */
    public Multigraph<RoadNode, RoadEdge> graph() {
        Multigraph<RoadNode, RoadEdge> g = graph;
        if (g == null) {
            synchronized (this) {
                g = graph;
                if (g == null) {
                    g = new Multigraph<>(null, null, false);
                    for (RoadNode n : nodes) {
                        g.addVertex(n);
                    }
                    for (RoadEdge e : edges) {
                        g.addEdge(e.first(), e.second(), e);
                    }
                    graph = g;
                    GRAPHS_BUILT.incrementAndGet();
                }
            }
        }
        return g;
    }

    /** Whether {@link #graph()} has been built: a probe for the tests that matching never builds it. */
    boolean graphBuilt() {
        return graph != null;
    }

    /** Every vertex, indexed by {@link RoadNode#index()}. */
    public List<RoadNode> nodes() {
        return nodes;
    }

    /** Every segment, indexed by {@link RoadEdge#index()}. */
    public List<RoadEdge> edges() {
        return edges;
    }

    /**
     * The bounding box of the roads, x longitude and y latitude [deg]; empty without segments. On a
     * map across the antimeridian its east edge is past 180 (the edge's longitude plus 360): test a
     * longitude against it with {@link io.github.stpiwc.geo.Longitude#within}.
     */
    public Envelope extent() {
        return grid.extent();
    }

    /** The road profile the network was read with ({@code car} or {@code all}). */
    public String profile() {
        return profile;
    }

    /**
     * Visits every segment whose bounding box meets the given box (degrees), each once; the
     * visitor then decides with exact geometry. With {@link SegmentIndex#NONE} every segment of the
     * graph is visited, as the thesis's Algorithm 1 (lines 14-20) does. The box runs east from
     * {@code minLon} to {@code maxLon}: across the antimeridian when {@code maxLon} is the smaller
     * (as GeoJSON's boxes do), and either may lie past ±180 (a box grown about a point near it).
     */
    public void visitSegments(double minLon, double minLat, double maxLon, double maxLat, SegmentIndex index,
                              Consumer<RoadEdge> visitor) {
        switch (index) {
            case NONE -> {
                for (RoadEdge e : edges) {
                    visitor.accept(e);
                }
            }
            case GRID -> grid.query(minLon, minLat, maxLon, maxLat, edges, visitor);
            case STRTREE -> {
                if (!edges.isEmpty() && maxLat >= minLat) {
                    queryTree(minLon, minLat, maxLon, maxLat, visitor);
                }
            }
        }
    }

    /**
     * The STR-tree's segments in a box, its longitudes unwrapped as the grid's: the box itself, and
     * where it runs past the seam (or the map has segments across the seam) the box a turn west and
     * east, each segment visited in the first of those boxes that its own meets.
     */
    private void queryTree(double minLon, double minLat, double maxLon, double maxLat, Consumer<RoadEdge> visitor) {
        double q0 = grid.queryWest(minLon, maxLon);
        double q1 = grid.queryEast(minLon, maxLon);
        STRtree tree = strTree();
        tree.query(new Envelope(q0, q1, minLat, maxLat), item -> visitor.accept((RoadEdge) item));
        boolean pastSeam = q1 > grid.seam() + 360;
        if (pastSeam) {
            tree.query(new Envelope(q0 - 360, q1 - 360, minLat, maxLat), item -> {
                RoadEdge e = (RoadEdge) item;
                if (!SegmentGrid.overlaps(grid.minLon(e), grid.maxLon(e), q0, q1, false)) {
                    visitor.accept(e);
                }
            });
        }
        if (grid.anyAcrossSeam()) {
            tree.query(new Envelope(q0 + 360, q1 + 360, minLat, maxLat), item -> {
                RoadEdge e = (RoadEdge) item;
                double lon0 = grid.minLon(e);
                double lon1 = grid.maxLon(e);
                if (!SegmentGrid.overlaps(lon0, lon1, q0, q1, false)
                        && !(pastSeam && SegmentGrid.overlaps(lon0, lon1, q0 - 360, q1 - 360, false))) {
                    visitor.accept(e);
                }
            });
        }
    }

    /**
     * The segment nearest to a point, by distance in metres to the segment (not its line), looked
     * up in boxes that grow from {@code firstRadiusM} until one holds a segment; ties go to the lower
     * (way id, segment index). Empty network: {@code null}.
     */
    public RoadEdge nearestSegment(double latDeg, double lonDeg, double firstRadiusM) {
        Nearest n = nearest(latDeg, lonDeg, firstRadiusM);
        return n == null ? null : n.segment();
    }

    /**
     * The nearest segment and its distance.
     *
     * @param segment   the segment
     * @param distanceM the distance from the point to it, in a frame at the point [m]
     */
    public record Nearest(RoadEdge segment, double distanceM) {
    }

    /** {@link #nearestSegment}, with the distance the search measured. Empty network: {@code null}. */
    public Nearest nearest(double latDeg, double lonDeg, double firstRadiusM) {
        if (edges.isEmpty()) {
            return null;
        }
        LocalFrame frame = LocalFrame.at(latDeg, lonDeg);
        NearestVisitor visitor = new NearestVisitor(frame);
        for (double r = firstRadiusM; ; r *= 2) {
            double dLat = r / LocalFrame.METRES_PER_DEG_LAT;
            double dLon = r / frame.metresPerDegLon();
            visitSegments(lonDeg - dLon, latDeg - dLat, lonDeg + dLon, latDeg + dLat, SegmentIndex.GRID, visitor);
            // only a segment within r is sure to be the nearest: one outside may be beaten by
            // a segment whose box lies outside this query
            if ((visitor.best != null && visitor.bestDistanceM <= r) || r > 4.0e7) {
                return visitor.best == null ? null : new Nearest(visitor.best, visitor.bestDistanceM);
            }
        }
    }

    /** Distance from a geographic point to a segment, in a frame at the point [m]. */
    public static double distanceM(LocalFrame frame, double latDeg, double lonDeg, RoadEdge e) {
        return Planar.pointSegmentDistance(frame.x(lonDeg), frame.y(latDeg),
                frame.x(e.first().lonDeg()), frame.y(e.first().latDeg()),
                frame.x(e.second().lonDeg()), frame.y(e.second().latDeg()));
    }

    private static final class NearestVisitor implements Consumer<RoadEdge> {
        private final LocalFrame frame;
        RoadEdge best;
        double bestDistanceM = Double.POSITIVE_INFINITY;

        NearestVisitor(LocalFrame frame) {
            this.frame = frame;
        }

        @Override
        public void accept(RoadEdge e) {
            double d = distanceM(frame, frame.lat0Deg(), frame.lon0Deg(), e);
            if (d < bestDistanceM || (d == bestDistanceM && best != null && e.compareTieOrder(best) < 0)) {
                best = e;
                bestDistanceM = d;
            }
        }
    }
}
