package io.github.stpiwc.server.page;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import io.github.stpiwc.InputException;
import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.server.Endpoint;
import io.github.stpiwc.server.HttpAnswer;
import io.github.stpiwc.server.ServeOptions;
import io.github.stpiwc.trajectory.TripOptions;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.time.Duration;
import java.time.Instant;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/** {@code POST /v1/trips/match} on the Andorra map and trip, called as a function. */
class TripMatchTest {

    private final List<Endpoint> page = MatchPage.endpoints(Andorra.context());

    @Test
    void theAndorraTripIsMatchedWithTpOverTheWholeTrip() throws IOException {
        HttpAnswer a = Andorra.post(page, "/v1/trips/match", Files.readString(Andorra.TRIP), "name",
                "andorra_trip.csv");
        assertEquals(200, a.status(), new String(a.body(), StandardCharsets.UTF_8));
        assertTrue(a.contentType().startsWith("application/json"));
        assertEquals("no-store", a.headers().get("Cache-Control"));
        JsonNode m = Andorra.json(a);
        assertEquals("TP", m.get("variant").asText());
        assertEquals(21, m.get("trip").get("fixes").asInt());
        assertEquals(21, m.get("fixes").size());
        assertEquals(21, m.get("points").size());
        assertEquals(21, a.points(), "the points matched, for the access log");
        JsonNode s = m.get("summary");
        assertEquals(21, s.get("matched").asInt(), "every fix of the drive is on a road");
        assertEquals(1, s.get("route_parts").asInt());
        assertTrue(s.get("route_length_m").asDouble() > 500, s.toString());
        JsonNode route = m.get("route").get("features").get(0);
        assertEquals("LineString", route.get("geometry").get("type").asText());
        JsonNode coords = route.get("geometry").get("coordinates");
        assertEquals(s.get("route_points").asInt(), coords.size());
        JsonNode box = Andorra.json(Andorra.get(page, "/v1/map")).get("bbox");
        for (JsonNode c : coords) {
            assertTrue(c.get(0).asDouble() >= box.get(0).asDouble() && c.get(0).asDouble() <= box.get(2).asDouble()
                    && c.get(1).asDouble() >= box.get(1).asDouble() && c.get(1).asDouble() <= box.get(3).asDouble(),
                    "route position " + c + " in the map's box " + box);
        }
        for (JsonNode p : m.get("points")) {
            assertEquals("matched", p.get("status").asText());
            assertTrue(p.get("way_id").asLong() > 0 && p.get("source").asLong() > 0 && p.get("target").asLong() > 0);
            JsonNode fix = m.get("fixes").get(p.get("point").asInt());
            double dLat = (p.get("lat").asDouble() - fix.get("lat").asDouble()) * 111_195;
            assertTrue(Math.abs(dLat) <= p.get("distance_m").asDouble() + 0.05, "snapped within d of its fix: " + p);
            assertTrue(p.get("distance_m").asDouble() < 50, p.toString());
        }
        assertEquals("2015-01-01T00:00:00Z", m.get("fixes").get(0).get("time").asText());
        assertTrue(m.get("matched_segments").get("features").size() > 1);
    }

    @ParameterizedTest
    @ValueSource(strings = {"S0", "GV", "AV", "iwc", "nearest", "tp", "IWC"})
    void everyVariantMatchesTheTrip(String variant) throws IOException {
        HttpAnswer a = Andorra.post(page, "/v1/trips/match", Files.readString(Andorra.TRIP), "variant", variant);
        assertEquals(200, a.status(), new String(a.body(), StandardCharsets.UTF_8));
        JsonNode m = Andorra.json(a);
        assertTrue(m.get("variant").asText().equalsIgnoreCase(variant));
        boolean thesis = !variant.equalsIgnoreCase("nearest") && !variant.equalsIgnoreCase("tp");
        assertEquals(thesis ? 19 : 21, m.get("points").size(), "the thesis's window matches points 2 .. n-1");
        assertEquals(variant.equalsIgnoreCase("tp") ? 1 : 0, m.get("route").get("features").size(),
                "only TP drives a route");
        assertTrue(m.get("summary").get("matched").asInt() > 15);
    }

    @Test
    void aGpxTripIsMatchedAsItsCsv() throws IOException {
        StringBuilder gpx = new StringBuilder("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<gpx version=\"1.1\" "
                + "creator=\"test\" xmlns=\"http://www.topografix.com/GPX/1/1\"><trk><trkseg>\n");
        List<String> rows = Files.readAllLines(Andorra.TRIP);
        for (String row : rows.subList(1, rows.size())) {
            String[] f = row.split(",");
            gpx.append("<trkpt lat=\"").append(f[1]).append("\" lon=\"").append(f[2]).append("\"><time>")
                    .append(Instant.ofEpochSecond(Long.parseLong(f[0]))).append("</time></trkpt>\n");
        }
        gpx.append("</trkseg></trk></gpx>\n");
        JsonNode csv = Andorra.json(Andorra.post(page, "/v1/trips/match", Files.readString(Andorra.TRIP)));
        HttpAnswer a = Andorra.post(page, "/v1/trips/match", gpx.toString(), "name", "drive.gpx");
        assertEquals(200, a.status(), new String(a.body(), StandardCharsets.UTF_8));
        JsonNode m = Andorra.json(a);
        assertEquals(21, m.get("fixes").size());
        assertEquals(csv.get("points"), m.get("points"), "the same matches as the CSV's");
        assertEquals(csv.get("route"), m.get("route"));
    }

    @Test
    void pastedLonLatLinesAreMatchedWithoutTimes() throws IOException {
        StringBuilder text = new StringBuilder("# lon,lat\n");
        List<String> rows = Files.readAllLines(Andorra.TRIP);
        for (String row : rows.subList(1, rows.size())) {
            String[] f = row.split(",");
            text.append(f[2]).append(", ").append(f[1]).append("\r\n");
        }
        HttpAnswer a = Andorra.post(page, "/v1/trips/match", text + "\n\n", "input", "coordinates");
        assertEquals(200, a.status(), new String(a.body(), StandardCharsets.UTF_8));
        JsonNode m = Andorra.json(a);
        assertFalse(m.get("trip").get("timed").asBoolean());
        assertTrue(m.get("fixes").get(0).get("time").isNull());
        assertEquals(21, m.get("summary").get("matched").asInt());
        assertEquals(1.532909, m.get("fixes").get(0).get("lon").asDouble());
        HttpAnswer iwc = Andorra.post(page, "/v1/trips/match", text.toString(), "input", "coordinates", "variant",
                "iwc");
        assertEquals(400, iwc.status());
        assertTrue(error(iwc).startsWith("trip: no times: nothing to match for iwc"), error(iwc));
    }

    @Test
    void pastedLatLonIsRefusedNamingTheLine() {
        HttpAnswer a = Andorra.post(page, "/v1/trips/match", "1.5329,42.6236\n42.6235,95.1\n", "input",
                "coordinates", "name", "pasted");
        assertEquals(400, a.status());
        assertEquals("pasted:2: latitude 95.1 is outside -90 .. 90 (lon,lat: longitude first)", error(a));
        HttpAnswer words = Andorra.post(page, "/v1/trips/match", "1.5 42.6 7\n", "input", "coordinates");
        assertEquals("trip:1: 3 values, not two: give one fix a line as lon,lat (longitude first, degrees)",
                error(words));
    }

    @Test
    void aBadFileIsRefusedWithTheReadersOneLineMessage() {
        String bad = "timestamp,latitude,longitude\n1420070400,42.623636,1.532909\n1420070402,north,1.53312\n";
        HttpAnswer a = Andorra.post(page, "/v1/trips/match", bad, "name", "/home/someone/trips/bad.csv");
        assertEquals(400, a.status());
        String expected;
        try {
            MapMatching.readTrips(new ByteArrayInputStream(bad.getBytes(StandardCharsets.UTF_8)), "bad.csv",
                    TripOptions.defaults());
            throw new AssertionError("the reader takes the bad file");
        } catch (InputException e) {
            assertEquals(InputException.Remedy.SKIP_BAD_ROWS, e.remedy());
            expected = e.messageWithRemedy(" (or skip bad rows: skip_bad_rows=true)");
        }
        assertEquals(expected, error(a));
        assertEquals("InvalidInput", Andorra.json(a).get("code").asText());
        assertTrue(error(a).startsWith("bad.csv:3: "), "the file's name, never the client's path: " + error(a));
        assertFalse(new String(a.body(), StandardCharsets.UTF_8).contains("Exception"));
        HttpAnswer skipped = Andorra.post(page, "/v1/trips/match", bad, "skip_bad_rows", "true");
        assertEquals(200, skipped.status(), "the bad row skipped");
        assertEquals(1, Andorra.json(skipped).get("fixes").size());
    }

    @Test
    void aBrokenGpxIsRefusedWithItsLine() {
        HttpAnswer a = Andorra.post(page, "/v1/trips/match", "<?xml version=\"1.0\"?>\n<gpx><trk><trkseg>\n"
                + "<trkpt lat=\"42.6\" lon=\"1.5\"></trkseg>\n", "name", "broken.gpx");
        assertEquals(400, a.status());
        assertTrue(error(a).startsWith("broken.gpx:3"), error(a));
        assertFalse(error(a).contains("\n"));
    }

    @Test
    void aMapGivenAsTheTripIsRefused() throws IOException {
        HttpAnswer a = Andorra.call(page, "POST", "/v1/trips/match", Files.readAllBytes(Andorra.MAP),
                "application/octet-stream", "name", "andorra.osm.pbf");
        assertEquals(400, a.status());
        assertTrue(error(a).startsWith("andorra.osm.pbf: this is an OSM map (PBF), not a trip"), error(a));
    }

    @Test
    void moreFixesThanTheServerTakesAreRefused() throws IOException {
        ServeOptions five = ServeOptions.defaults().withRequestLimits(5, ServeOptions.DEFAULT_MAX_BODY,
                Duration.ofSeconds(10), 4096);
        HttpAnswer a = Andorra.post(MatchPage.endpoints(Andorra.context(five)), "/v1/trips/match",
                Files.readString(Andorra.TRIP), "name", "andorra_trip.csv");
        assertEquals(400, a.status());
        assertEquals("andorra_trip.csv: 21 fixes, more than the 5 this server matches in one request: split the trip",
                error(a));
        assertEquals("TooBig", Andorra.json(a).get("code").asText());
    }

    @Test
    void badParametersAndAnEmptyBodyAreRefused() throws IOException {
        String trip = Files.readString(Andorra.TRIP);
        assertEquals("unknown variant 'all': choose one of TP, S0, GV, AV, iwc, nearest",
                error(Andorra.post(page, "/v1/trips/match", trip, "variant", "all")));
        assertEquals("input must be file or coordinates, got 'json'",
                error(Andorra.post(page, "/v1/trips/match", trip, "input", "json")));
        assertEquals("skip_bad_rows must be true or false, got 'yes'",
                error(Andorra.post(page, "/v1/trips/match", trip, "skip_bad_rows", "yes")));
        assertEquals("the request has no body: send a trip file (CSV or GPX) or lon,lat lines",
                error(Andorra.post(page, "/v1/trips/match", "")));
        assertTrue(error(Andorra.post(page, "/v1/trips/match", "timestamp,latitude,longitude\n"))
                .startsWith("trip: 0 points"), "a header alone: nothing to match");
    }

    @Test
    void theNameKeepsItsLastPartInPlainCharacters() {
        assertEquals("trip.csv", TripMatch.fileName("C:\\Users\\me\\trip.csv"));
        assertEquals("trip.gpx", TripMatch.fileName("../../etc/trip.gpx"));
        assertEquals("trip", TripMatch.fileName(".."));
        assertEquals("trip", TripMatch.fileName("\n\u0000"));
        assertEquals("dr ive1.csv", TripMatch.fileName("dr ive<1>.csv"));
        assertEquals("trip", TripMatch.fileName(null));
    }

    private static String error(HttpAnswer a) {
        assertEquals(400, a.status(), new String(a.body(), StandardCharsets.UTF_8));
        return Andorra.json(a).get("message").asText();
    }
}
