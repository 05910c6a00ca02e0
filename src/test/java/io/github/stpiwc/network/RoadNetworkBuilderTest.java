package io.github.stpiwc.network;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

/** Building the road graph from nodes and ways in any order. */
class RoadNetworkBuilderTest {

    @Test
    void nodesOutOfIdOrderAndAddedAfterAWayAreFound() {
        RoadNetwork n = new RoadNetworkBuilder()
                .node(30, 45.0, 9.0).node(10, 45.1, 9.1)
                .way(1, "residential", "", Oneway.NO, 30, 10)
                .node(20, 45.2, 9.2).node(5, 45.3, 9.3)
                .way(2, "residential", "", Oneway.NO, 10, 20, 5)
                .build("car");
        assertEquals(3, n.edges().size());
        assertEquals(4, n.nodes().size());
        RoadEdge last = n.edges().get(2);
        assertEquals(20, last.first().osmId());
        assertEquals(45.2, last.first().latDeg(), 0);
        assertEquals(5, last.second().osmId());
        assertEquals(9.3, last.second().lonDeg(), 0);
        // node 10 is one vertex shared by both ways
        assertEquals(n.edges().get(0).second(), n.edges().get(1).first());
    }
}
