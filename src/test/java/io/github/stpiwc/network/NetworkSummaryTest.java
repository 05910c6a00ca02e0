package io.github.stpiwc.network;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.osm.RoadProfile;
import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Envelope;

/** The summary of a hand-made map whose figures can be counted on its drawing. */
class NetworkSummaryTest {

    private static final Path MAP = Path.of("src/test/resources/io/github/stpiwc/network/two_components.osm");

    @Test
    void aTownAndAServiceRoadCutOffByAFootwayAreTwoComponentsForCars() {
        NetworkSummary s = NetworkSummary.of(MapMatching.loadNetwork(MAP, RoadProfile.CAR).network());
        assertEquals(6, s.segments());
        assertEquals(8, s.nodes());
        assertEquals(Map.of("primary", new NetworkSummary.HighwayCount(1, 1),
                "residential", new NetworkSummary.HighwayCount(3, 0),
                "service", new NetworkSummary.HighwayCount(2, 0)), s.byHighway());
        assertEquals(1, s.onewaySegments());
        assertEquals(new Envelope(9.0, 9.011, 45.0, 45.003), s.extent());
        assertEquals(2, s.components());
        assertEquals(4, s.largestSegments());
        assertEquals(5, s.largestNodes());
        assertEquals(1, s.islands());
        assertEquals(2, s.islandSegments());
    }

    @Test
    void withEveryHighwayTheFootwayJoinsThemIntoOne() {
        NetworkSummary s = NetworkSummary.of(MapMatching.loadNetwork(MAP, RoadProfile.ALL).network());
        assertEquals(7, s.segments());
        assertEquals(1, s.byHighway().get("footway").segments());
        assertEquals(1, s.components());
        assertEquals(7, s.largestSegments());
        assertEquals(8, s.largestNodes());
        assertEquals(0, s.islands());
    }

    @Test
    void anEmptyNetworkHasNoComponent() {
        NetworkSummary s = NetworkSummary.of(new RoadNetworkBuilder().node(1, 45, 9).build("car"));
        assertEquals(0, s.segments());
        assertEquals(0, s.components());
        assertEquals(0, s.largestSegments());
        assertTrue(s.extent().isNull());
    }
}
