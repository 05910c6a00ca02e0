package io.github.stpiwc.network;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

/** The grid, whose boxes are held in floats, visits exactly the segments whose exact boxes meet the query. */
class SegmentGridTest {

    /** A longitude near 9 degrees that the nearest float overstates. */
    private static double overstatedByItsFloat() {
        for (double v = 9.1234567; ; v += 1e-7) {
            if ((float) v > v) {
                return v;
            }
        }
    }

    @Test
    void aBoxEndingExactlyAtASegmentFindsItThoughItsFloatLiesBeyond() {
        double lon = overstatedByItsFloat();
        RoadNetwork n = new RoadNetworkBuilder()
                .node(1, 45.0, lon).node(2, 45.001, lon)
                .way(1, "residential", "", Oneway.NO, 1, 2)
                .build("car");
        List<RoadEdge> seen = new ArrayList<>();
        n.visitSegments(lon - 0.001, 44.9, lon, 45.1, SegmentIndex.GRID, seen::add);
        assertEquals(n.edges(), seen);
        seen.clear();
        // and just short of it, none
        n.visitSegments(lon - 0.001, 44.9, Math.nextDown(lon), 45.1, SegmentIndex.GRID, seen::add);
        assertTrue(seen.isEmpty(), seen.toString());
    }

    @Test
    void randomBoxesVisitOnceEachSegmentAFullScanOfExactBoxesFinds() {
        Random r = new Random(12);
        RoadNetworkBuilder b = new RoadNetworkBuilder();
        for (int i = 0; i < 400; i++) {
            b.node(i, 45 + r.nextDouble() * 0.01, 9 + r.nextDouble() * 0.01);
        }
        for (int w = 0; w < 300; w++) {
            b.way(w, "residential", "", Oneway.NO, r.nextInt(400), r.nextInt(400));
        }
        RoadNetwork n = b.build("car");
        for (int q = 0; q < 2000; q++) {
            double x0 = 9 + r.nextDouble() * 0.01;
            double y0 = 45 + r.nextDouble() * 0.01;
            // some boxes end exactly on a node's coordinates
            RoadNode at = n.nodes().get(r.nextInt(n.nodes().size()));
            double x1 = q % 2 == 0 ? at.lonDeg() : x0 + r.nextDouble() * 0.002;
            double y1 = q % 3 == 0 ? at.latDeg() : y0 + r.nextDouble() * 0.002;
            double minX = Math.min(x0, x1);
            double maxX = Math.max(x0, x1);
            double minY = Math.min(y0, y1);
            double maxY = Math.max(y0, y1);
            List<Integer> grid = new ArrayList<>();
            n.visitSegments(minX, minY, maxX, maxY, SegmentIndex.GRID, e -> grid.add(e.index()));
            List<Integer> exact = new ArrayList<>();
            for (RoadEdge e : n.edges()) {
                if (Math.max(e.first().lonDeg(), e.second().lonDeg()) >= minX
                        && Math.min(e.first().lonDeg(), e.second().lonDeg()) <= maxX
                        && Math.max(e.first().latDeg(), e.second().latDeg()) >= minY
                        && Math.min(e.first().latDeg(), e.second().latDeg()) <= maxY) {
                    exact.add(e.index());
                }
            }
            assertEquals(exact.size(), grid.size(), "query " + q);
            assertTrue(grid.containsAll(exact), "query " + q);
        }
    }
}
