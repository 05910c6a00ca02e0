package io.github.stpiwc.server.page;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.server.Endpoint;
import io.github.stpiwc.server.HttpAnswer;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** {@code GET /v1/map} and {@code GET /v1/roads} on the Andorra map, called as functions. */
class MapRoadsTest {

    /** A box of about 1.6 km by 1.7 km around the Andorra trip [deg]. */
    private static final double[] BOX = {1.527, 42.615, 1.547, 42.630};
    /** Positions are rounded to 1e-7 degree in the answer. */
    private static final double ROUNDING = 1e-7;

    private final List<Endpoint> page = MatchPage.endpoints(Andorra.context());

    @Test
    void mapGivesItsBoxAndSize() {
        HttpAnswer a = Andorra.get(page, "/v1/map");
        assertEquals(200, a.status());
        assertTrue(a.contentType().startsWith("application/json"), a.contentType());
        JsonNode m = Andorra.json(a);
        RoadNetwork n = Andorra.map().network();
        assertEquals(n.edges().size(), m.get("segments").asInt());
        assertEquals(n.extent().getMinX(), m.get("bbox").get(0).asDouble());
        assertEquals(n.extent().getMaxY(), m.get("bbox").get(3).asDouble());
        assertTrue(m.get("bbox").get(0).asDouble() > 1.3 && m.get("bbox").get(2).asDouble() < 1.9, m.toString());
        assertEquals(MapRoads.MAX_SEGMENTS, m.get("max_segments").asInt());
        assertEquals(10_000, m.get("max_points").asInt());
        assertEquals("car", m.get("profile").asText());
    }

    @Test
    void roadsAreTheSegmentsInTheBoxJoinedByWay() {
        HttpAnswer a = Andorra.get(page, "/v1/roads", "bbox", BOX[0] + "," + BOX[1] + "," + BOX[2] + "," + BOX[3]);
        assertEquals(200, a.status(), new String(a.body()));
        JsonNode geo = Andorra.json(a);
        assertEquals("FeatureCollection", geo.get("type").asText());
        long inBox = Andorra.map().network().edges().stream().filter(MapRoadsTest::meetsBox).count();
        assertTrue(inBox > 100, "the box holds roads: " + inBox);
        assertEquals(inBox, geo.get("segments").asLong());
        int segments = 0;
        for (JsonNode f : geo.get("features")) {
            assertEquals("LineString", f.get("geometry").get("type").asText());
            assertTrue(f.get("properties").get("way_id").asLong() > 0);
            assertFalse(f.get("properties").get("highway").asText().isEmpty());
            assertTrue(f.get("properties").has("name"));
            JsonNode c = f.get("geometry").get("coordinates");
            assertTrue(c.size() >= 2);
            for (int i = 1; i < c.size(); i++) {
                double lon0 = c.get(i - 1).get(0).asDouble();
                double lat0 = c.get(i - 1).get(1).asDouble();
                double lon1 = c.get(i).get(0).asDouble();
                double lat1 = c.get(i).get(1).asDouble();
                assertTrue(Math.max(lon0, lon1) >= BOX[0] - ROUNDING && Math.min(lon0, lon1) <= BOX[2] + ROUNDING
                        && Math.max(lat0, lat1) >= BOX[1] - ROUNDING && Math.min(lat0, lat1) <= BOX[3] + ROUNDING,
                        "segment " + c.get(i - 1) + "-" + c.get(i) + " meets the box");
                segments++;
            }
        }
        assertEquals(inBox, segments, "every segment once");
        assertTrue(geo.get("features").size() < segments, "runs of a way are one LineString");
    }

    @Test
    void aBoxWithTooManySegmentsIsRefusedWithZoomIn() {
        List<Endpoint> small = MatchPage.endpoints(Andorra.context(), 100);
        HttpAnswer a = Andorra.get(small, "/v1/roads", "bbox", BOX[0] + "," + BOX[1] + "," + BOX[2] + "," + BOX[3]);
        assertEquals(400, a.status());
        JsonNode e = Andorra.json(a);
        assertTrue(e.get("message").asText().contains("more than the 100"), e.toString());
        assertTrue(e.get("message").asText().contains("zoom in"), e.toString());
        assertTrue(e.get("segments").asInt() > 100);
        assertEquals(100, e.get("max_segments").asInt());
        assertEquals("TooBig", e.get("code").asText());
    }

    @Test
    void theWholeMapIsOverTheDefaultBound() {
        int segments = Andorra.map().network().edges().size();
        assertTrue(segments > MapRoads.MAX_SEGMENTS, "Andorra's car roads: " + segments);
        HttpAnswer a = Andorra.get(page, "/v1/roads", "bbox", "-180,-90,180,90");
        assertEquals(400, a.status());
        assertEquals(segments, Andorra.json(a).get("segments").asInt());
        assertTrue(Andorra.json(a).get("message").asText().contains("more than the 20000"));
    }

    @Test
    void aBoxWithoutRoadsIsAnEmptyCollection() {
        HttpAnswer a = Andorra.get(page, "/v1/roads", "bbox", "10,10,10.01,10.01");
        assertEquals(200, a.status());
        assertEquals(0, Andorra.json(a).get("features").size());
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
        "''                     | bbox is missing",
        "1.5,42.5,1.6           | four numbers minLon,minLat,maxLon,maxLat, got 3 values",
        "1.5,42.5,1.6,42.6,1    | got 5 values",
        "1.5,north,1.6,42.6     | bbox minLat is not a number: 'north'",
        "1.5,42.5,NaN,42.6      | bbox maxLon NaN is outside -180 .. 180 degrees",
        "1.5,42.5,1.6,95        | bbox maxLat 95 is outside -90 .. 90 degrees",
        "1.6,42.5,1.5,42.6      | bbox minLon 1.6 is east of maxLon 1.5",
        "1.5,42.6,1.6,42.5      | bbox minLat 42.6 is north of maxLat 42.5"})
    void aBadBoxIsRefusedNamingTheProblem(String bbox, String message) {
        HttpAnswer a = Andorra.get(page, "/v1/roads", "bbox", bbox);
        assertEquals(400, a.status());
        String error = Andorra.json(a).get("message").asText();
        assertTrue(error.contains(message), error);
        assertEquals("InvalidQuery", Andorra.json(a).get("code").asText());
    }

    @Test
    void aMissingBoxIsRefused() {
        HttpAnswer a = Andorra.get(page, "/v1/roads");
        assertEquals(400, a.status());
        assertTrue(Andorra.json(a).get("message").asText().startsWith("bbox is missing"));
    }

    private static boolean meetsBox(RoadEdge e) {
        return Math.max(e.first().lonDeg(), e.second().lonDeg()) >= BOX[0]
                && Math.min(e.first().lonDeg(), e.second().lonDeg()) <= BOX[2]
                && Math.max(e.first().latDeg(), e.second().latDeg()) >= BOX[1]
                && Math.min(e.first().latDeg(), e.second().latDeg()) <= BOX[3];
    }
}
