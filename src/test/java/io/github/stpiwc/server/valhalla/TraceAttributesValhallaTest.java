package io.github.stpiwc.server.valhalla;

import static io.github.stpiwc.server.valhalla.ValhallaCalls.request;
import static io.github.stpiwc.server.valhalla.ValhallaCalls.tripShape;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.server.Endpoint;
import io.github.stpiwc.server.HttpAnswer;
import io.github.stpiwc.server.ServeOptions;
import io.github.stpiwc.server.ServerContext;
import io.github.stpiwc.server.valhalla.ValhallaCalls.Answer;
import io.github.stpiwc.trajectory.TripOptions;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/**
 * The endpoint against Valhalla itself: each request goes to pyvalhalla 3.9.1's
 * {@code Actor.trace_attributes} (through {@code src/test/scripts/valhalla/trace_attributes.py}, on
 * tiles it builds from the same Andorra map) and to the endpoint; the answers have the same keys
 * with the same JSON types at every level, but for those listed in {@link #LACKING}, and the invalid
 * requests the same error status and code. The Python is system property {@code valhalla.python}
 * (default {@code ~/.venvs/valhalla/bin/python}); without it the test is skipped.
 */
@Tag("valhalla")
class TraceAttributesValhallaTest {

    /** Valhalla's keys the endpoint leaves out on purpose, each with why: the one place they are listed. */
    static final Map<String, String> LACKING = new LinkedHashMap<>();

    static {
        String noTag = "an OSM tag or Valhalla data the car network does not keep";
        LACKING.put("osm_changeset", "Valhalla's tile build records the map's changeset; the map reader keeps none");
        LACKING.put("confidence_score", "Meili's HMM score; TP's log-likelihoods are on another scale");
        LACKING.put("raw_score", "Meili's HMM path cost; TP's log-likelihoods are on another scale");
        LACKING.put("admins", "no admin boundaries are loaded (Valhalla without its admin db sends \"None\" too)");
        LACKING.put("edges[].id", "Valhalla's GraphId of its tiles");
        LACKING.put("edges[].end_node", "Valhalla's node data: intersecting edges, its costing's elapsed time and cost");
        for (String k : List.of("speed", "speed_type", "speeds_non_faded")) {
            LACKING.put("edges[]." + k, "Valhalla's speed model of its auto costing");
        }
        LACKING.put("edges[].use", "needs service=* and Valhalla's link analysis (ramp or turn channel)");
        for (String k : List.of("surface", "unpaved", "toll", "tunnel", "bridge", "roundabout", "lane_count",
                "sidewalk", "cycle_lane", "bicycle_network", "sac_scale", "shoulder", "truck_route", "traffic_signal",
                "internal_intersection", "country_crossing", "drive_on_right", "density", "speed_limit")) {
            LACKING.put("edges[]." + k, noTag);
        }
        for (String k : List.of("max_upward_grade", "max_downward_grade", "weighted_grade")) {
            LACKING.put("edges[]." + k, "no elevation data (Valhalla without it sends -500 and 0.0)");
        }
        String notDefault = "not in Valhalla's default answer: its exclude filter turns on every attribute first";
        LACKING.put("edges[].curvature", notDefault + "; Valhalla's own curvature measure");
        LACKING.put("edges[].hov_type", notDefault + "; " + noTag);
        LACKING.put("shape_attributes", notDefault + "; per-point time, speed, speed limit, closure and congestion "
                + "of Valhalla's speed model");
    }

    /** Keys present or absent by the data (a name, a break, the route's ends): compared in type when both have them. */
    private static final Set<String> BY_DATA = Set.of("edges[].names", "edges[].names[]",
            "edges[].source_percent_along", "edges[].target_percent_along",
            "matched_points[].begin_route_discontinuity", "matched_points[].end_route_discontinuity");

    /** Made-up drives on other roads of the map, so that the way ids are compared beyond the one trip. */
    private static final int DRIVES = 8;

    private static final Path SCRIPT = Path.of("src/test/scripts/valhalla/trace_attributes.py");

    @Test
    void answersHaveValhallasKeysAndTypesAndErrorsItsStatus() throws Exception {
        String py = System.getProperty("valhalla.python",
                System.getProperty("user.home") + "/.venvs/valhalla/bin/python");
        Assumptions.assumeTrue(Files.isExecutable(Path.of(py)), "no pyvalhalla at " + py
                + " (install: python3.12 -m venv ~/.venvs/valhalla && ~/.venvs/valhalla/bin/pip install "
                + "pyvalhalla==3.9.1, or set -Dvalhalla.python)");
        Endpoint ours = TraceAttributes.endpoint(new ServerContext(ValhallaCalls.andorra(), MatchOptions.defaults(),
                TripOptions.defaults(), ServeOptions.defaults().withRequestLimits(16_000, 64L << 20,
                        Duration.ofSeconds(10), 4096)));
        Map<String, String> valid = validRequests(ours);
        Map<String, String> invalid = invalidRequests();
        List<String> all = new ArrayList<>(valid.values());
        all.addAll(invalid.values());
        List<JsonNode> theirs = valhalla(py, all);
        List<String> names = new ArrayList<>(valid.keySet());
        names.addAll(invalid.keySet());
        int agree = 0;
        int both = 0;
        List<String> problems = new ArrayList<>();
        List<String> kept = new ArrayList<>();
        for (int i = 0; i < all.size(); i++) {
            Answer a = ValhallaCalls.call(ours, ValhallaCalls.post(all.get(i)));
            kept.add(a.body().toString());
            JsonNode v = theirs.get(i);
            String name = names.get(i);
            if (i >= valid.size()) {
                assertTrue(v.has("error_code"), name + ": Valhalla answered " + v);
                assertEquals(v.get("status_code").asInt(), a.status(), name + ": " + a.body());
                assertEquals(v.get("error_code").asInt(), a.body().get("error_code").asInt(), name + ": " + a.body());
                assertEquals(KeyTrees.of(v), KeyTrees.of(a.body()), name);
                continue;
            }
            assertEquals(200, a.status(), name + ": " + a.body());
            assertTrue(!v.has("error_code"), name + ": Valhalla refused it: " + v);
            problems.addAll(compare(name, KeyTrees.of(v), KeyTrees.of(a.body())));
            int[] ways = wayAgreement(v, a.body());
            agree += ways[0];
            both += ways[1];
        }
        Files.write(Path.of("target", "valhalla", "ours.jsonl"), kept, StandardCharsets.UTF_8);
        System.out.printf("compared %d requests with pyvalhalla 3.9.1 (%d valid, %d invalid); way ids agree at %d of "
                + "%d points matched by both (%.1f%%)%n", all.size(), valid.size(), invalid.size(), agree, both,
                100.0 * agree / Math.max(1, both));
        assertEquals(List.of(), problems);
        assertTrue(valid.size() >= 10 && invalid.size() >= 5);
        assertTrue(both > 100 && agree >= 0.8 * both, agree + " of " + both + " way ids agree");
    }

    /** Where the key trees differ, beyond the keys we lack on purpose and those present by the data. */
    private static List<String> compare(String name, Map<String, Set<String>> theirs, Map<String, Set<String>> ours) {
        List<String> out = new ArrayList<>();
        Set<String> paths = new TreeSet<>(theirs.keySet());
        paths.addAll(ours.keySet());
        for (String p : paths) {
            boolean lacking = KeyTrees.under(p, LACKING.keySet());
            if (lacking && ours.containsKey(p)) {
                out.add(name + ": " + p + " is listed as lacking but sent");
            } else if (lacking) {
                continue;
            } else if (theirs.containsKey(p) && ours.containsKey(p)) {
                if (!theirs.get(p).equals(ours.get(p))) {
                    out.add(name + ": " + p + " is " + ours.get(p) + ", Valhalla's " + theirs.get(p));
                }
            } else if (!BY_DATA.contains(p)) {
                out.add(name + ": " + p + (ours.containsKey(p) ? " is ours alone" : " is Valhalla's alone"));
            }
        }
        return out;
    }

    /** {agreeing, both matched}: points both matched, and of those, on edges of the same way id. */
    private static int[] wayAgreement(JsonNode theirs, JsonNode ours) {
        JsonNode tp = theirs.path("matched_points");
        JsonNode op = ours.path("matched_points");
        int agree = 0;
        int both = 0;
        for (int i = 0; i < Math.min(tp.size(), op.size()); i++) {
            JsonNode t = tp.get(i);
            JsonNode o = op.get(i);
            if (!t.has("edge_index") || !o.has("edge_index") || !theirs.path("edges").get(0).has("way_id")) {
                continue;
            }
            both++;
            long tw = theirs.get("edges").get(t.get("edge_index").asInt()).get("way_id").asLong();
            long ow = ours.get("edges").get(o.get("edge_index").asInt()).get("way_id").asLong();
            agree += tw == ow ? 1 : 0;
        }
        return new int[] {agree, both};
    }

    /** Every answer of pyvalhalla, one request per line through the script, the Actor built once. */
    private static List<JsonNode> valhalla(String py, List<String> requests) throws IOException, InterruptedException {
        Path dir = Files.createDirectories(Path.of("target", "valhalla"));
        Path in = dir.resolve("requests.jsonl");
        Path out = dir.resolve("answers.jsonl");
        Path err = dir.resolve("stderr.log");
        Files.write(in, requests, StandardCharsets.UTF_8);
        Process p = new ProcessBuilder(py, SCRIPT.toString(), ValhallaCalls.MAP.toString(), "--lines")
                .redirectInput(in.toFile()).redirectOutput(out.toFile()).redirectError(err.toFile()).start();
        assertTrue(p.waitFor(300, TimeUnit.SECONDS), "pyvalhalla took over 5 minutes");
        Assumptions.assumeTrue(p.exitValue() == 0 || !Files.readString(err).contains("No module named 'valhalla'"),
                "no pyvalhalla module in " + py);
        assertEquals(0, p.exitValue(), "the script failed: " + Files.readString(err));
        List<JsonNode> answers = new ArrayList<>();
        for (String line : Files.readAllLines(out, StandardCharsets.UTF_8)) {
            answers.add(HttpAnswer.JSON.readTree(line));
        }
        assertEquals(requests.size(), answers.size(), "one answer per request");
        return answers;
    }

    private static ArrayNode subset(ArrayNode shape, int... idx) {
        ArrayNode out = HttpAnswer.JSON.createArrayNode();
        for (int i : idx) {
            out.add(shape.get(i));
        }
        return out;
    }

    private static ArrayNode reversed(ArrayNode shape) {
        ArrayNode out = HttpAnswer.JSON.createArrayNode();
        for (int i = shape.size() - 1; i >= 0; i--) {
            ObjectNode p = shape.get(i).deepCopy();
            if (p.has("time")) {
                p.put("time", 1420070440L - p.get("time").asLong() + 1420070400L);
            }
            out.add(p);
        }
        return out;
    }

    private static String polyline(ArrayNode shape) {
        List<double[]> pts = new ArrayList<>();
        shape.forEach(p -> pts.add(new double[] {p.get("lat").asDouble(), p.get("lon").asDouble()}));
        return Polyline6.encode(pts);
    }

    private static ObjectNode withOption(ObjectNode r, String name, double value) {
        r.putObject("trace_options").put(name, value);
        return r;
    }

    /** The valid requests: both shape forms, each trace option, each shape match, filters and units. */
    private static Map<String, String> validRequests(Endpoint ours) {
        Map<String, String> out = new LinkedHashMap<>();
        out.put("shape with times", request(tripShape(true)).toString());
        out.put("shape map_snap", request(tripShape(false)).put("shape_match", "map_snap").toString());
        out.put("shape walk_or_snap", request(tripShape(true)).put("shape_match", "walk_or_snap").toString());
        ObjectNode poly = HttpAnswer.JSON.createObjectNode().put("encoded_polyline", polyline(tripShape(false)))
                .put("costing", "auto").put("shape_match", "map_snap");
        out.put("encoded_polyline map_snap", poly.toString());
        String matched = ValhallaCalls.call(ours, ValhallaCalls.post(request(tripShape(false)).toString()))
                .body().get("shape").asText();
        out.put("encoded_polyline edge_walk of the matched shape", HttpAnswer.JSON.createObjectNode()
                .put("encoded_polyline", matched).put("costing", "auto").put("shape_match", "edge_walk").toString());
        out.put("search_radius 10", withOption(request(tripShape(true)), "search_radius", 10).toString());
        out.put("gps_accuracy 20", withOption(request(tripShape(true)), "gps_accuracy", 20).toString());
        out.put("interpolation_distance 0", withOption(request(tripShape(true)), "interpolation_distance", 0)
                .toString());
        out.put("breakage_distance 50", withOption(request(subset(tripShape(true), 0, 1, 2, 18, 19, 20)),
                "breakage_distance", 50).toString());
        ArrayNode far = tripShape(false);
        far.insert(5, HttpAnswer.JSON.createObjectNode().put("lat", 42.64).put("lon", 1.55));
        out.put("a point far from the roads", request(far).toString());
        out.put("reversed trip", request(reversed(tripShape(true))).toString());
        out.put("every third point", request(subset(tripShape(true), 0, 3, 6, 9, 12, 15, 18, 20)).toString());
        ObjectNode inc = request(tripShape(true));
        inc.putObject("filters").put("action", "include").putArray("attributes").add("edge.way_id")
                .add("edge.names").add("edge.length").add("matched.type").add("matched.edge_index").add("shape");
        out.put("filters include", inc.toString());
        ObjectNode exc = request(tripShape(true));
        exc.putObject("filters").put("action", "exclude").putArray("attributes").add("edge.names")
                .add("matched.distance_from_trace_point").add("edge.id");
        out.put("filters exclude", exc.toString());
        out.put("units miles", request(tripShape(true)).put("units", "miles").toString());
        for (long seed = 1; seed <= DRIVES; seed++) {
            // map_snap: on a noisy drive the edge walk's outcome hangs on which graph nodes the two maps have
            out.put("made-up drive " + seed, request(SyntheticDrives.drive(ValhallaCalls.andorra().network(), seed,
                    60, 4)).put("shape_match", "map_snap").toString());
        }
        return out;
    }

    /** The invalid requests, each refused by Valhalla with HTTP 400. */
    private static Map<String, String> invalidRequests() {
        Map<String, String> out = new LinkedHashMap<>();
        out.put("no shape", HttpAnswer.JSON.createObjectNode().put("costing", "auto").toString());
        ArrayNode bad = tripShape(false);
        bad.set(0, HttpAnswer.JSON.createObjectNode().put("lat", 100).put("lon", 1.5));
        out.put("a point out of range", request(bad).toString());
        ArrayNode noLon = tripShape(false);
        noLon.set(1, HttpAnswer.JSON.createObjectNode().put("lat", 42.6));
        out.put("a point without lon", request(noLon).toString());
        out.put("unknown costing", request(tripShape(false)).put("costing", "spaceship").toString());
        ObjectNode noCosting = request(tripShape(false));
        noCosting.remove("costing");
        out.put("no costing", noCosting.toString());
        out.put("not JSON", "this is not json");
        ArrayNode many = HttpAnswer.JSON.createArrayNode();
        ArrayNode trip = tripShape(false);
        for (int i = 0; i <= 16_000; i++) {
            many.add(trip.get(i % trip.size()));
        }
        out.put("16001 points", request(many).toString());
        out.put("one point", request(subset(tripShape(false), 0)).toString());
        out.put("search_radius 1000", withOption(request(tripShape(false)), "search_radius", 1000).toString());
        out.put("unknown shape_match", request(tripShape(false)).put("shape_match", "teleport").toString());
        return out;
    }
}
