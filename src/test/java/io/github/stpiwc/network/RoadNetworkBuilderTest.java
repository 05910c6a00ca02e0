package io.github.stpiwc.network;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;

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

    @Test
    void denseIdsWithARepeatAndAGapFindTheirNodes() {
        RoadNetworkBuilder b = new RoadNetworkBuilder()
                .node(1, 45.0, 9.0).node(2, 45.0, 9.1).node(3, 45.0, 9.2)
                .node(4, 45.1, 9.0).node(4, 45.1, 9.0).node(5, 45.1, 9.1).node(8, 45.1, 9.2)
                .way(1, "residential", "", Oneway.NO, 1, 2, 3)
                .way(2, "residential", "", Oneway.NO, 4, 5, 8);
        RoadNetwork n = b.build("car");
        assertEquals(4, n.edges().size());
        // node 4 given twice at the same place: one node, the copy counted
        assertEquals(1, b.duplicateNodes());
        assertEquals(45.1, n.edges().get(2).first().latDeg(), 0);
        assertEquals(9.0, n.edges().get(2).first().lonDeg(), 0);
        // 5 sits one slot after, and 8 one slot before, where a gapless run would put them
        assertEquals(9.1, n.edges().get(2).second().lonDeg(), 0);
        assertEquals(8, n.edges().get(3).second().osmId());
        assertEquals(9.2, n.edges().get(3).second().lonDeg(), 0);
    }

    @Test
    void aNodeIdGivenTwiceWithOtherCoordinatesIsRefusedInARowOrApart() {
        DuplicateNodeException inARow = assertThrows(DuplicateNodeException.class,
                () -> new RoadNetworkBuilder().node(4, 45.1, 9.0).node(4, 45.9, 9.9));
        assertEquals(4, inARow.nodeId());
        assertEquals(45.9, inARow.secondLat(), 0);
        RoadNetworkBuilder apart = new RoadNetworkBuilder().node(4, 45.1, 9.0).node(5, 45.1, 9.1).node(4, 45.9, 9.9)
                .node(6, 45.1, 9.2);
        DuplicateNodeException sorted = assertThrows(DuplicateNodeException.class,
                () -> apart.way(1, "residential", "", Oneway.NO, 4, 5));
        assertEquals(45.1, sorted.firstLat(), 0);
        assertEquals(9.9, sorted.secondLon(), 0);
    }

    @Test
    void aWayIdGivenTwiceKeepsItsFirstCopyInOrderOrNot() {
        RoadNetworkBuilder b = new RoadNetworkBuilder().node(1, 45.0, 9.0).node(2, 45.0, 9.1).node(3, 45.0, 9.2)
                .way(5, "residential", "a", Oneway.NO, 1, 2).way(5, "primary", "b", Oneway.NO, 2, 3)
                .way(9, "residential", "c", Oneway.NO, 2, 3).way(7, "residential", "d", Oneway.NO, 1, 3)
                .way(5, "residential", "e", Oneway.NO, 1, 3).way(9, "residential", "f", Oneway.NO, 1, 2);
        RoadNetwork n = b.build("car");
        assertEquals(3, b.duplicateWays());
        assertEquals("[way 5 segment 0 (1-2), way 9 segment 0 (2-3), way 7 segment 0 (1-3)]", n.edges().toString());
        assertEquals("a", n.edges().get(0).name());
    }

    @Test
    void segmentsOfWaysWithTheSameTagsShareThemAndABuilderBuildsOnce() {
        RoadNetworkBuilder b = new RoadNetworkBuilder()
                .node(1, 45.0, 9.0).node(2, 45.0, 9.1).node(3, 45.0, 9.2)
                .way(7, "residential", "Via Roma", Oneway.FORWARD, 1, 2)
                .way(8, "residential", "Via Roma", Oneway.FORWARD, 2, 3);
        RoadNetwork n = b.build("car");
        RoadEdge a = n.edges().get(0);
        RoadEdge c = n.edges().get(1);
        assertEquals(7, a.wayId());
        assertEquals(8, c.wayId());
        assertEquals("Via Roma", c.name());
        assertEquals(Oneway.FORWARD, c.oneway());
        assertSame(a.highway(), c.highway());
        assertThrows(IllegalStateException.class, () -> b.build("car"));
    }
}
