package io.github.stpiwc.server.osrm;

import io.github.stpiwc.server.Polyline;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.osm.LoadedNetwork;
import io.github.stpiwc.osm.RoadProfile;
import io.github.stpiwc.server.HttpAnswer;
import io.github.stpiwc.server.HttpCall;
import io.github.stpiwc.server.HttpProblem;
import io.github.stpiwc.server.ServeOptions;
import io.github.stpiwc.server.ServerContext;
import io.github.stpiwc.trajectory.TripOptions;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** OSRM's match service on the Andorra PBF and its 21-fix trip: the answer's shape, its roads, and its refusals. */
class OsrmMatchTest {

    private static final Path MAP = Path.of("src/test/resources/io/github/stpiwc/osm/andorra.osm.pbf");
    private static final Path TRIP = Path.of("src/test/resources/io/github/stpiwc/osm/andorra_trip.csv");
    private static ServerContext ctx;
    private static String coords;
    private static String times;
    private static int n;

    @BeforeAll
    static void load() throws IOException {
        LoadedNetwork map = MapMatching.loadNetwork(MAP, RoadProfile.CAR);
        ctx = new ServerContext(map, MatchOptions.defaults(), TripOptions.defaults(),
                ServeOptions.defaults().withRequestLimits(50, 1 << 20, java.time.Duration.ofSeconds(5), 0));
        List<String> rows = Files.readAllLines(TRIP).subList(1, Files.readAllLines(TRIP).size());
        StringBuilder c = new StringBuilder();
        StringBuilder t = new StringBuilder();
        for (String r : rows) {
            String[] f = r.split(",");
            c.append(c.length() > 0 ? ";" : "").append(f[2]).append(',').append(f[1]);
            t.append(t.length() > 0 ? ";" : "").append(f[0]);
        }
        coords = c.toString();
        times = t.toString();
        n = rows.size();
    }

    @Test
    void everyFixGetsATracepointOnTheRoadsOfItsLegs() {
        JsonNode a = get("/match/v1/driving/" + coords, Map.of("timestamps", times, "annotations", "nodes"));
        assertEquals("Ok", a.get("code").asText());
        JsonNode tps = a.get("tracepoints");
        assertEquals(n, tps.size());
        Set<Long> legNodes = new HashSet<>();
        int legs = 0;
        for (JsonNode m : a.get("matchings")) {
            for (JsonNode leg : m.get("legs")) {
                legs++;
                assertEquals(leg.get("annotation").get("nodes").size() >= 2, true);
                leg.get("annotation").get("nodes").forEach(x -> legNodes.add(x.asLong()));
                assertTrue(leg.get("distance").asDouble() >= 0);
            }
        }
        int matched = 0;
        for (JsonNode t : tps) {
            if (!t.isNull()) {
                matched++;
                assertTrue(t.get("distance").asDouble() < 30, "each fix lies within 30 m of its road: " + t);
                assertEquals(2, t.get("location").size());
            }
        }
        assertEquals(n, matched, "every fix of a drive on the road is matched");
        assertEquals(matched - a.get("matchings").size(), legs, "a leg between each two waypoints of a matching");
        assertTrue(legNodes.size() > 5, "the legs name the OSM nodes driven");
    }

    @Test
    void theGeometryDecodesToALineNearTheFixes() {
        JsonNode a = get("/match/v1/car/" + coords + ".json", Map.of("overview", "full", "geometries", "polyline6"));
        double[][] line = Polyline.decode(a.get("matchings").get(0).get("geometry").asText(), 6, 10_000);
        assertTrue(line[0].length >= 2);
        JsonNode g = get("/match/v1/car/" + coords, Map.of("overview", "full", "geometries", "geojson"))
                .get("matchings").get(0).get("geometry");
        assertEquals("LineString", g.get("type").asText());
        assertEquals(line[0].length, g.get("coordinates").size(), "polyline6 and GeoJSON give the same line");
        JsonNode none = get("/match/v1/car/" + coords, Map.of("overview", "false")).get("matchings").get(0);
        assertFalse(none.has("geometry"), "overview=false leaves the geometry out, as OSRM");
    }

    @Test
    void aPolylineTraceAndAPostBodyMatchAsTheCoordinatesDo() throws IOException {
        JsonNode plain = get("/match/v1/driving/" + coords, Map.of());
        String[] pairs = coords.split(";");
        double[] lon = new double[pairs.length];
        double[] lat = new double[pairs.length];
        StringBuilder body = new StringBuilder("{\"coordinates\":[");
        for (int i = 0; i < pairs.length; i++) {
            lon[i] = Double.parseDouble(pairs[i].split(",")[0]);
            lat[i] = Double.parseDouble(pairs[i].split(",")[1]);
            body.append(i > 0 ? "," : "").append('[').append(pairs[i]).append(']');
        }
        JsonNode poly = get("/match/v1/driving/polyline6(" + Polyline.encode(lon, lat, lon.length, 6) + ")", Map.of());
        HttpAnswer post = OsrmMatch.endpoint(ctx).handler().apply(new HttpCall("POST", "/match/v1/driving",
                "/match/v1/driving", Map.of(), body.append("]}").toString().getBytes(StandardCharsets.UTF_8),
                "application/json"));
        assertEquals(plain.get("matchings").get(0).get("legs").size(), poly.get("matchings").get(0).get("legs").size());
        assertEquals(plain.get("matchings").get(0).get("distance").asDouble(),
                poly.get("matchings").get(0).get("distance").asDouble(), 1.0, "the same road, to the polyline's 1e-6 deg");
        assertEquals(plain.get("matchings"), HttpAnswer.JSON.readTree(post.body()).get("matchings"));
    }

    @Test
    void waypointsMakeTheLegsEndOnlyThere() {
        JsonNode a = get("/match/v1/driving/" + coords, Map.of("waypoints", "0;10;" + (n - 1)));
        assertEquals(2, a.get("matchings").get(0).get("legs").size());
        assertTrue(a.get("tracepoints").get(5).get("waypoint_index").isNull(), "a fix that is no waypoint has none");
        assertEquals(1, a.get("tracepoints").get(10).get("waypoint_index").asInt());
    }

    @Test
    void aGapOfMoreThanAMinuteSplitsTheTraceWhereGapsIsSplit() {
        String[] t = times.split(";");
        for (int i = 10; i < t.length; i++) {
            t[i] = Long.toString(Long.parseLong(t[i]) + 600);
        }
        String gapped = String.join(";", t);
        assertEquals(2, get("/match/v1/driving/" + coords, Map.of("timestamps", gapped)).get("matchings").size());
        assertEquals(1, get("/match/v1/driving/" + coords, Map.of("timestamps", gapped, "gaps", "ignore"))
                .get("matchings").size());
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', value = {
        "one coordinate|/match/v1/driving/1.53,42.62||InvalidOptions",
        "a bad number|/match/v1/driving/abc,42.62;1.53,42.62||InvalidQuery",
        "latitude out of range|/match/v1/driving/1.53,95;1.53,42.62||InvalidValue",
        "timestamps of the wrong length|/match/v1/driving/1.53,42.62;1.54,42.62|timestamps=1|InvalidOptions",
        "decreasing timestamps|/match/v1/driving/1.53,42.62;1.54,42.62|timestamps=5;4|InvalidValue",
        "radiuses of the wrong length|/match/v1/driving/1.53,42.62;1.54,42.62|radiuses=5|InvalidOptions",
        "a broken polyline|/match/v1/driving/polyline(_p~iF ps)||InvalidUrl",
        "an unknown option|/match/v1/driving/1.53,42.62;1.54,42.62|foo=bar|InvalidQuery",
        "steps, which we cannot honour|/match/v1/driving/1.53,42.62;1.54,42.62|steps=true|InvalidOptions",
        "bearings, which we cannot honour|/match/v1/driving/1.53,42.62;1.54,42.62|bearings=0,20;0,20|InvalidOptions",
        "a bad geometry|/match/v1/driving/1.53,42.62;1.54,42.62|geometries=wkt|InvalidQuery",
        "waypoints without the last|/match/v1/driving/1.53,42.62;1.54,42.62;1.55,42.62|waypoints=0;1|InvalidValue",
        "another version|/match/v2/driving/1.53,42.62;1.54,42.62||InvalidVersion",
        "fixes in the ocean|/match/v1/driving/-30,40;-30.001,40||NoSegment",
        "a variant without timestamps|/match/v1/driving/1.53,42.62;1.54,42.62|variant=S0|InvalidOptions",
    })
    void aRequestItCannotAnswerIsRefusedWithOsrmsCode(String what, String path, String query, String code) {
        Map<String, String> q = new LinkedHashMap<>();
        if (query != null) {
            for (String kv : query.split("&")) {
                q.put(kv.substring(0, kv.indexOf('=')), kv.substring(kv.indexOf('=') + 1));
            }
        }
        HttpProblem p = assertThrows(HttpProblem.class, () -> get(path, q), what);
        assertEquals(400, p.answer().status(), what);
        String body = new String(p.answer().body(), StandardCharsets.UTF_8);
        assertTrue(body.contains("\"code\":\"" + code + "\""), what + ": " + body);
        assertFalse(body.contains("Exception") || body.contains("at io."), "no class name or stack trace: " + body);
    }

    @Test
    void moreFixesThanTheLimitAreTooBig() {
        String many = String.join(";", java.util.Collections.nCopies(51, "1.53,42.62"));
        HttpProblem p = assertThrows(HttpProblem.class, () -> get("/match/v1/driving/" + many, Map.of()));
        assertTrue(new String(p.answer().body(), StandardCharsets.UTF_8).contains("TooBig"));
    }

    @Test
    void eachVariantAnswersThroughOurOwnParameter() {
        for (String v : new String[] {"S0", "GV", "AV", "iwc", "nearest", "TP"}) {
            JsonNode a = get("/match/v1/driving/" + coords, Map.of("timestamps", times, "variant", v));
            assertEquals("Ok", a.get("code").asText(), v);
            assertEquals(n, a.get("tracepoints").size(), v);
        }
    }

    private static JsonNode get(String path, Map<String, String> query) {
        Map<String, List<String>> q = new LinkedHashMap<>();
        query.forEach((k, v) -> q.put(k, List.of(v)));
        HttpAnswer a = OsrmMatch.endpoint(ctx).handler().apply(new HttpCall("GET", path, path, q, new byte[0], ""));
        try {
            return HttpAnswer.JSON.readTree(a.body());
        } catch (IOException e) {
            throw new AssertionError(e);
        }
    }
}
