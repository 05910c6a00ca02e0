package io.github.stpiwc.server.valhalla;

import io.github.stpiwc.matching.Route;
import io.github.stpiwc.matching.RouteLeg;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.network.RoadNode;
import io.github.stpiwc.network.RoutingGraph;
import java.util.List;

/**
 * Valhalla's graph edges on our network: a graph edge is a run of consecutive segments of one OSM
 * way between two graph nodes, the way's ends and the nodes where three or more segments meet.
 * Directed segments are coded as in {@link RouteLeg} (2·index, + 1 against way order).
 */
final class WayRuns {

    private final List<RoadEdge> edges;
    private final RoutingGraph graph;

    /** The runs of a network (builds, once per network, which of its nodes are junctions). */
    WayRuns(RoadNetwork network) {
        this.edges = network.edges();
        this.graph = network.routingGraph();
        graph.prepareTurnCosts();
    }

    /** The segment of a directed segment. */
    RoadEdge segment(int directed) {
        return edges.get(RouteLeg.segmentOf(directed));
    }

    /** A directed segment's length [m]. */
    double lengthM(int directed) {
        return Route.lengthM(segment(directed));
    }

    /** The node a directed segment is entered at. */
    RoadNode from(int directed) {
        RoadEdge e = segment(directed);
        return RouteLeg.inWayOrderOf(directed) ? e.first() : e.second();
    }

    /** The node a directed segment is left at. */
    RoadNode to(int directed) {
        RoadEdge e = segment(directed);
        return RouteLeg.inWayOrderOf(directed) ? e.second() : e.first();
    }

    /**
     * The directed segment that follows {@code directed} in its run, in the same direction: the
     * way's next segment through a node that is no junction; -1 at the run's end.
     */
    int next(int directed) {
        return step(directed, true);
    }

    /** The directed segment before {@code directed} in its run; -1 at the run's start. */
    int previous(int directed) {
        return step(directed, false);
    }

    private int step(int directed, boolean ahead) {
        RoadEdge e = segment(directed);
        boolean wayOrder = RouteLeg.inWayOrderOf(directed);
        boolean up = wayOrder == ahead; // towards the way's later segments
        int j = e.index() + (up ? 1 : -1);
        if (j < 0 || j >= edges.size()) {
            return -1;
        }
        RoadEdge f = edges.get(j);
        RoadNode joint = up ? e.second() : e.first();
        RoadNode fJoint = up ? f.first() : f.second();
        if (f.wayId() != e.wayId() || fJoint.index() != joint.index() || graph.junction(joint.index())) {
            return -1;
        }
        return RouteLeg.directed(j, wayOrder);
    }

    /** Whether {@code b} directly follows {@code a} in one run: the two lie on one graph edge. */
    boolean sameRun(int a, int b) {
        return next(a) == b;
    }

    /** The length of the run before a directed segment, in its direction [m]. */
    double beforeM(int directed) {
        double sum = 0;
        for (int d = previous(directed); d >= 0; d = previous(d)) {
            sum += lengthM(d);
        }
        return sum;
    }

    /** The length of the run after a directed segment, in its direction [m]. */
    double afterM(int directed) {
        double sum = 0;
        for (int d = next(directed); d >= 0; d = next(d)) {
            sum += lengthM(d);
        }
        return sum;
    }

    /** Whether a segment may be driven in the direction of a directed segment. */
    static boolean drivable(RoadEdge e, boolean wayOrder) {
        return RoutingGraph.canDrive(e, wayOrder);
    }
}
