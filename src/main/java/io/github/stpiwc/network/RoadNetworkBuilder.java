package io.github.stpiwc.network;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.jgrapht.graph.Multigraph;

/**
 * Builds a {@link RoadNetwork} from ways (spec section 2): one segment per pair of consecutive
 * nodes; a way is cut where it references an unknown node, and a repeated node splits it (no
 * self-loops). Only nodes used by a segment become vertices.
 */
public final class RoadNetworkBuilder {

    private final NodeCoordinates coordinates = new NodeCoordinates();
    private final Map<String, String> highways = new HashMap<>();
    private final Multigraph<RoadNode, RoadEdge> graph = new Multigraph<>(null, null, false);
    private final Map<Long, RoadNode> vertices = new HashMap<>();
    private final List<RoadNode> nodes = new ArrayList<>();
    private final List<RoadEdge> edges = new ArrayList<>();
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
        boolean cut = false;
        int before = edges.size();
        String sharedHighway = highways.computeIfAbsent(highway, h -> h);
        int next = refs.length == 0 ? -1 : coordinates.slotOf(refs[0]);
        for (int i = 0; i + 1 < refs.length; i++) {
            int a = next;
            int b = coordinates.slotOf(refs[i + 1]);
            next = b;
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
            graph.addEdge(na, nb, e);
        }
        if (cut) {
            waysCut++;
        }
        if (edges.size() == before) {
            waysWithoutSegment++;
        }
        return this;
    }

    private RoadNode vertex(long osmId, int slot) {
        RoadNode n = vertices.get(osmId);
        if (n == null) {
            n = new RoadNode(nodes.size(), osmId, coordinates.lat(slot), coordinates.lon(slot));
            vertices.put(osmId, n);
            nodes.add(n);
            graph.addVertex(n);
        }
        return n;
    }

    /** Ways cut at one or more unknown nodes so far. */
    public long waysCut() {
        return waysCut;
    }

    /** Ways that gave no segment so far. */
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

    /** The network of the ways added, with its spatial index built. */
    public RoadNetwork build(String profile) {
        return new RoadNetwork(graph, nodes, edges, profile);
    }
}
