package io.github.stpiwc.tp;

import static io.github.stpiwc.Plane.fix;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.Plane;
import io.github.stpiwc.network.Oneway;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import org.junit.jupiter.api.Test;

/** Fixes of a vehicle standing still (6 m minimum move, 60 s gap by default). */
class StopFilterTest {

    private final StopFilter filter = new StopFilter(TpParameters.defaults());

    @Test
    void aFixWithinTheMinimumMoveFollowsTheLastFixUsed() {
        assertTrue(filter.follows(fix(0, 0, 0, 0, 0), fix(1, 1, 3, 4, 0))); // 5 m
        assertFalse(filter.follows(fix(0, 0, 0, 0, 0), fix(1, 1, 6, 0.1, 0))); // just over 6 m
    }

    @Test
    void aFixWithinTheMinimumMoveFollowsHoweverLongAfter() {
        assertTrue(filter.follows(fix(0, 0, 0, 0, 0), fix(1, 60, 1, 0, 0)));
        assertTrue(filter.follows(fix(0, 0, 0, 0, 0), fix(1, 3600, 1, 0, 0))); // an hour parked
        assertFalse(filter.follows(fix(0, 0, 0, 0, 0), fix(1, 3600, 6.1, 0, 0)));
    }

    @Test
    void aFollowerTakesTheSegmentOnTheWayNearestToIt() {
        RoadNetwork n = new Plane().node(1, 0, 0).node(2, 100, 0).node(3, 100, 100).node(4, 200, 100)
                .way(1, Oneway.NO, 1, 2).way(2, Oneway.NO, 2, 3).way(3, Oneway.NO, 3, 4).network();
        RoadEdge east = n.edges().get(0);
        RoadEdge north = n.edges().get(1);
        RoadEdge onEast = n.edges().get(2);
        RoadEdge[] way = {east, north, onEast};
        assertEquals(1, StopFilter.nearest(fix(0, 0, 99, 20, 0), way)); // 1 m from north, 20 m from east
        assertEquals(0, StopFilter.nearest(fix(0, 0, 80, 1, 0), way));
        assertEquals(2, StopFilter.nearest(fix(0, 0, 150, 99, 0), way));
        assertEquals(0, StopFilter.nearest(fix(0, 0, 99, 20, 0), new RoadEdge[] {east}));
    }

    @Test
    void aFollowerEquallyNearTwoSegmentsStaysOnItsLeaders() {
        RoadNetwork n = new Plane().node(1, 0, 0).node(2, 100, 0).node(3, 100, 100)
                .way(1, Oneway.NO, 1, 2).way(2, Oneway.NO, 2, 3).network();
        RoadEdge east = n.edges().get(0);
        RoadEdge north = n.edges().get(1);
        // on node 2, which both segments end at
        assertEquals(0, StopFilter.nearest(fix(0, 0, 100, 0, 0), new RoadEdge[] {east, north}));
        assertEquals(0, StopFilter.nearest(fix(0, 0, 100, 0, 0), new RoadEdge[] {north, east}));
    }
}
