package io.github.stpiwc.network;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.geo.Longitude;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Random;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Envelope;

/**
 * A network across the antimeridian: its segments are as long as they are, its index finds them from
 * either side and from boxes across it, and its extent is a few hundred metres wide.
 */
class AntimeridianNetworkTest {

    /** The road of {@code bad-input/osm/antimeridian.osm}: 179.998 to -179.998 at latitude -16.8, and a side road. */
    private static RoadNetwork taveuni() {
        return new RoadNetworkBuilder()
                .node(1, -16.8, 179.998).node(2, -16.8, 179.999).node(3, -16.8, -179.999).node(4, -16.8, -179.998)
                .node(5, -16.799, 179.998)
                .way(10, "secondary", "", Oneway.NO, 1, 2, 3, 4)
                .way(11, "residential", "", Oneway.NO, 5, 1)
                .build("car");
    }

    private static final double MILLI_DEG_M = 0.001 * LocalFrame.METRES_PER_DEG_LAT * Math.cos(Math.toRadians(-16.8));

    @Test
    void aSegmentAcrossTheAntimeridianIsAsLongAsItIsAndARouteAlongTheRoadToo() {
        RoutingGraph g = taveuni().routingGraph();
        assertEquals(MILLI_DEG_M, g.segmentLengthM(0), 1e-6);
        assertEquals(2 * MILLI_DEG_M, g.segmentLengthM(1), 1e-6);
        assertEquals(MILLI_DEG_M, g.segmentLengthM(2), 1e-6);
    }

    @Test
    void theExtentOfAMapAcrossTheAntimeridianIsItsOwnWidthNotTheWorlds() {
        Envelope box = taveuni().extent();
        assertEquals(179.998, box.getMinX(), 1e-12);
        assertEquals(180.002, box.getMaxX(), 1e-9);
        assertTrue(Longitude.within(-179.999, box.getMinX(), box.getMaxX()));
        assertTrue(!Longitude.within(179.9, box.getMinX(), box.getMaxX()));
    }

    @Test
    void theNearestSegmentToAFixOnEitherSideIsTheOneAcrossTheAntimeridian() {
        RoadNetwork n = taveuni();
        for (double lon : new double[] {179.9995, 180.0, -180.0, -179.9995}) {
            RoadNetwork.Nearest near = n.nearest(-16.79998, lon, 5);
            assertEquals(1, near.segment().segmentIndex(), "at " + lon);
            assertEquals(0.00002 * LocalFrame.METRES_PER_DEG_LAT, near.distanceM(), 1e-6, "at " + lon);
        }
    }

    @Test
    void boxesAcrossOrPastTheAntimeridianFindTheSegmentsOnEitherSideWithEveryIndex() {
        RoadNetwork n = taveuni();
        for (SegmentIndex index : SegmentIndex.values()) {
            // across, as GeoJSON writes it: west edge above east edge
            assertEquals("[1]", segments(n, 179.9995, -179.9995, index), index.cliName());
            // grown about a point past 180, or below -180
            assertEquals("[1]", segments(n, 179.9995, 180.0005, index), index.cliName());
            assertEquals("[1]", segments(n, -180.0005, -179.9995, index), index.cliName());
            // one side only
            assertEquals("[2]", segments(n, -179.9985, -179.9983, index), index.cliName());
            assertEquals("[0]", segments(n, 179.9983, 179.9985, index), index.cliName());
        }
    }

    /** The indices in way 10 of the segments of way 10 a box over the road meets (the NONE index: every segment). */
    private static String segments(RoadNetwork n, double minLon, double maxLon, SegmentIndex index) {
        List<Integer> found = new ArrayList<>();
        n.visitSegments(minLon, -16.8001, maxLon, -16.7999, index, e -> {
            if (index != SegmentIndex.NONE && e.wayId() == 10) {
                found.add(e.segmentIndex());
            }
        });
        if (index == SegmentIndex.NONE) {
            // every segment is visited: keep the expected to compare
            return segments(n, minLon, maxLon, SegmentIndex.GRID);
        }
        return found.toString();
    }

    @Test
    void randomBoxesAroundTheAntimeridianVisitOnceEachSegmentTheyMeet() {
        Random r = new Random(26);
        // a map around the antimeridian, one around it and Greenwich (its seam between), and one of
        // every longitude (the planet: no band is free)
        for (double spread : new double[] {0.02, 10, 180}) {
            RoadNetworkBuilder b = new RoadNetworkBuilder();
            for (int i = 0; i < 400; i++) {
                double centre = spread == 10 && i >= 200 ? 0 : 180;
                b.node(i, -16.8 + r.nextDouble() * 0.02, Longitude.normalize(centre + (r.nextDouble() - 0.5) * 2 * spread));
            }
            for (int w = 0; w < 300; w++) {
                int a = r.nextInt(400);
                // near nodes only: segments of a few km at most, many across the antimeridian
                b.way(w, "residential", "", Oneway.NO, a, a / 200 * 200 + (a % 200 + 1 + r.nextInt(3)) % 200);
            }
            RoadNetwork n = b.build("car");
            for (int q = 0; q < 1000; q++) {
                double west = Longitude.normalize((q % 2 == 0 ? 180 : 0) + (r.nextDouble() - 0.5) * 2 * spread);
                double width = r.nextDouble() * (spread < 1 ? 0.01 : 30);
                double east = q % 3 == 0 ? west + width : Longitude.normalize(west + width);
                double south = -16.8 + r.nextDouble() * 0.02;
                double north = south + r.nextDouble() * 0.01;
                Set<RoadEdge> expected = new HashSet<>();
                for (RoadEdge e : n.edges()) {
                    if (meets(e, west, width, south, north)) {
                        expected.add(e);
                    }
                }
                for (SegmentIndex index : new SegmentIndex[] {SegmentIndex.GRID, SegmentIndex.STRTREE}) {
                    List<RoadEdge> seen = new ArrayList<>();
                    n.visitSegments(west, south, east, north, index, seen::add);
                    assertEquals(seen.size(), new HashSet<>(seen).size(), "each once: " + index.cliName());
                    assertEquals(expected, new HashSet<>(seen), index.cliName() + " box " + west + " +" + width);
                }
            }
        }
    }

    /** Whether a segment's box, the short way round, meets a box running {@code width} east of {@code west}. */
    private static boolean meets(RoadEdge e, double west, double width, double south, double north) {
        double a = e.first().lonDeg();
        double d = Longitude.delta(a, e.second().lonDeg());
        double w = Longitude.normalize(d >= 0 ? a : a + d);
        double l = Math.abs(d);
        double lat0 = Math.min(e.first().latDeg(), e.second().latDeg());
        double lat1 = Math.max(e.first().latDeg(), e.second().latDeg());
        if (lat1 < south || lat0 > north) {
            return false;
        }
        for (int k = -1; k <= 1; k++) {
            double q0 = west + 360 * k;
            if (w + l >= q0 && w <= q0 + width) {
                return true;
            }
        }
        return false;
    }
}
