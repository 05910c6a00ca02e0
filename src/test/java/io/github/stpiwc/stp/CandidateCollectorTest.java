package io.github.stpiwc.stp;

import static io.github.stpiwc.Plane.fix;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.Plane;
import io.github.stpiwc.network.Oneway;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.network.SegmentIndex;
import java.util.HashSet;
import java.util.List;
import org.junit.jupiter.api.Test;

/** Candidate collection of spec section 5. */
class CandidateCollectorTest {

    /** The 5 m x 5 m window of a parked car at the origin. */
    private static StpWindow parkedAtOrigin(StpParameters p) {
        return StpWindow.between(fix(0, 0, 0, 0, 0), fix(1, 1, 0, 0, 0), p);
    }

    private static StpParameters withGrowth(int growIfEmpty, CandidateRule rule, SegmentIndex index) {
        return new StpParameters(5, 5, 300, growIfEmpty, rule, index);
    }

    @Test
    void emptyWindowGrowsUntilASegmentIsFound() {
        // a road 50 m north: half-sides 5, 10, 20, 40 miss it, 80 (the 4th doubling) finds it
        RoadNetwork n = new Plane().node(1, -100, 50).node(2, 100, 50).way(1, Oneway.NO, 1, 2).network();
        StpParameters p = withGrowth(4, CandidateRule.INTERSECTS, SegmentIndex.GRID);
        Candidates c = new CandidateCollector(n, p).collect(parkedAtOrigin(p));
        assertEquals(1, c.size());
        assertEquals(4, c.window().growths());
        assertEquals(80, c.window().halfHeightM(), 1e-6);
    }

    @Test
    void emptyWindowGivesUpAfterTheAllowedDoublings() {
        RoadNetwork n = new Plane().node(1, -100, 50).node(2, 100, 50).way(1, Oneway.NO, 1, 2).network();
        StpParameters p = withGrowth(3, CandidateRule.INTERSECTS, SegmentIndex.GRID);
        Candidates c = new CandidateCollector(n, p).collect(parkedAtOrigin(p));
        assertTrue(c.isEmpty());
        assertEquals(3, c.window().growths());
    }

    @Test
    void zeroGrowthIsTheThesisBehaviour() {
        RoadNetwork n = new Plane().node(1, -100, 50).node(2, 100, 50).way(1, Oneway.NO, 1, 2).network();
        StpParameters p = withGrowth(0, CandidateRule.INTERSECTS, SegmentIndex.GRID);
        assertTrue(new CandidateCollector(n, p).collect(parkedAtOrigin(p)).isEmpty());
    }

    @Test
    void segmentCrossingTheWindowIsACandidateOnlyWhenIntersecting() {
        // a long road through the window with both ends far outside it
        RoadNetwork n = new Plane().node(1, -500, 1).node(2, 500, 1).way(1, Oneway.NO, 1, 2).network();
        StpParameters intersects = withGrowth(0, CandidateRule.INTERSECTS, SegmentIndex.GRID);
        StpParameters endpoints = withGrowth(0, CandidateRule.ENDPOINTS, SegmentIndex.GRID);
        assertEquals(1, new CandidateCollector(n, intersects).collect(parkedAtOrigin(intersects)).size());
        assertTrue(new CandidateCollector(n, endpoints).collect(parkedAtOrigin(endpoints)).isEmpty());
    }

    @Test
    void segmentWhoseBoxMeetsTheWindowButNotItselfIsNoCandidate() {
        // a diagonal segment passing outside the window's corner
        RoadNetwork n = new Plane().node(1, 0, 12).node(2, 12, 0).way(1, Oneway.NO, 1, 2).network();
        StpParameters p = withGrowth(0, CandidateRule.INTERSECTS, SegmentIndex.GRID);
        assertTrue(new CandidateCollector(n, p).collect(parkedAtOrigin(p)).isEmpty());
    }

    @Test
    void indexAndFullScanFindTheSameCandidates() {
        Plane plane = new Plane();
        long id = 1;
        for (int i = 0; i < 20; i++) {
            plane.node(id, i * 7 - 70, (i % 5) * 6 - 12).node(id + 1, i * 7 - 60, (i % 3) * 9 - 9);
            plane.way(i + 1, Oneway.NO, id, id + 1);
            id += 2;
        }
        RoadNetwork n = plane.network();
        StpParameters scan = withGrowth(0, CandidateRule.INTERSECTS, SegmentIndex.NONE);
        StpWindow w = StpWindow.between(fix(0, 0, -20, -3, 8), fix(1, 2, 5, 4, 8), scan);
        List<RoadEdge> all = new CandidateCollector(n, scan).collect(w).segments();
        assertTrue(all.size() > 2);
        for (SegmentIndex index : new SegmentIndex[] {SegmentIndex.GRID, SegmentIndex.STRTREE}) {
            List<RoadEdge> found = new CandidateCollector(n, withGrowth(0, CandidateRule.INTERSECTS, index))
                    .collect(w).segments();
            assertEquals(new HashSet<>(all), new HashSet<>(found), index.name());
            assertEquals(all.size(), found.size(), "each segment once with " + index);
        }
    }
}
