package io.github.stpiwc.report;

import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.geo.Longitude;
import io.github.stpiwc.matching.MatchResult;
import io.github.stpiwc.matching.MatchedPoint;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.network.RoadNode;
import io.github.stpiwc.network.SegmentIndex;
import io.github.stpiwc.trajectory.Trajectory;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collection;
import java.util.Collections;
import java.util.List;
import org.locationtech.jts.geom.Envelope;

/**
 * The part of a road network a report draws: every segment whose bounding box meets the trip's
 * bounding box grown by a margin, plus every segment a variant chose (wherever it lies), with the
 * nodes they use. Coordinates are given in a {@link LocalFrame} centred on the trip's bounding box.
 */
final class NetworkClip {

    private final LocalFrame frame;
    private final List<RoadEdge> edges;
    private final List<RoadNode> nodes;
    private final int[] edgeSlot;
    private final int[] nodeSlot;
    private final int segmentsInMap;

    private NetworkClip(LocalFrame frame, List<RoadEdge> edges, List<RoadNode> nodes, int[] edgeSlot, int[] nodeSlot,
                        int segmentsInMap) {
        this.frame = frame;
        this.edges = edges;
        this.nodes = nodes;
        this.edgeSlot = edgeSlot;
        this.nodeSlot = nodeSlot;
        this.segmentsInMap = segmentsInMap;
    }

    /**
     * Clips {@code network} to the bounding box of {@code trip} grown by {@code marginM} on every side.
     *
     * @param marginM the margin around the trip's bounding box [m], at least 0
     */
    static NetworkClip of(RoadNetwork network, Trajectory trip, Collection<MatchResult> results, double marginM) {
        if (!(marginM >= 0)) {
            throw new IllegalArgumentException("margin must be at least 0 m: " + marginM);
        }
        Envelope box = trip.extent();
        double minLat = box.getMinY();
        double maxLat = box.getMaxY();
        double minLon = box.getMinX();
        double maxLon = box.getMaxX();
        LocalFrame frame = trip.size() == 0 ? LocalFrame.at(0, 0)
                : LocalFrame.at((minLat + maxLat) / 2, Longitude.midpoint(minLon, maxLon));
        int[] edgeSlot = new int[network.edges().size()];
        int[] nodeSlot = new int[network.nodes().size()];
        Arrays.fill(edgeSlot, -1);
        Arrays.fill(nodeSlot, -1);
        List<RoadEdge> edges = new ArrayList<>();
        List<RoadNode> nodes = new ArrayList<>();
        if (trip.size() > 0) {
            double dLat = marginM / LocalFrame.METRES_PER_DEG_LAT;
            double dLon = marginM / frame.metresPerDegLon();
            network.visitSegments(minLon - dLon, minLat - dLat, maxLon + dLon, maxLat + dLat, SegmentIndex.GRID,
                    e -> add(e, edges, nodes, edgeSlot, nodeSlot));
        }
        for (MatchResult r : results) {
            for (MatchedPoint p : r.points()) {
                if (p.segment() != null) {
                    add(p.segment(), edges, nodes, edgeSlot, nodeSlot);
                }
            }
        }
        return new NetworkClip(frame, Collections.unmodifiableList(edges), Collections.unmodifiableList(nodes),
                edgeSlot, nodeSlot, network.edges().size());
    }

    private static void add(RoadEdge e, List<RoadEdge> edges, List<RoadNode> nodes, int[] edgeSlot, int[] nodeSlot) {
        if (edgeSlot[e.index()] >= 0) {
            return;
        }
        edgeSlot[e.index()] = edges.size();
        edges.add(e);
        for (RoadNode n : new RoadNode[] {e.first(), e.second()}) {
            if (nodeSlot[n.index()] < 0) {
                nodeSlot[n.index()] = nodes.size();
                nodes.add(n);
            }
        }
    }

    /** The frame all report coordinates are given in: x east, y north [m]. */
    LocalFrame frame() {
        return frame;
    }

    /** The segments drawn, in slot order. */
    List<RoadEdge> edges() {
        return edges;
    }

    /** The nodes the drawn segments use, in slot order. */
    List<RoadNode> nodes() {
        return nodes;
    }

    /** The slot of a segment among {@link #edges()}, or -1 when it is not drawn. */
    int slotOf(RoadEdge e) {
        return edgeSlot[e.index()];
    }

    /** The slot of a node among {@link #nodes()}, or -1 when no drawn segment uses it. */
    int slotOf(RoadNode n) {
        return nodeSlot[n.index()];
    }

    /** The number of segments in the whole map, drawn or not. */
    int segmentsInMap() {
        return segmentsInMap;
    }
}
