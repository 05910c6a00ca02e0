package io.github.stpiwc.server.osrm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.osm.LoadedNetwork;
import io.github.stpiwc.osm.RoadProfile;
import io.github.stpiwc.server.HttpAnswer;
import io.github.stpiwc.server.MatchServer;
import io.github.stpiwc.server.ServeOptions;
import io.github.stpiwc.server.ServerContext;
import io.github.stpiwc.server.osrm.NodePairs.Pair;
import io.github.stpiwc.server.osrm.OsrmCases.Req;
import io.github.stpiwc.server.osrm.OsrmCases.Trace;
import io.github.stpiwc.server.routes.Routes;
import io.github.stpiwc.trajectory.TripOptions;
import java.io.IOException;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/**
 * Our {@code /match/v1} side by side with the real {@code osrm-routed} (26.10.0, MLD, the same Andorra
 * PBF): the same requests to both, then (1) for the valid ones the same keys and JSON types at every
 * level of the answer, (2) for the invalid ones the same HTTP status and {@code code}, (3) on synthetic
 * drives the same OSM node pair under each tracepoint on at least {@link #AGREEMENT_FLOOR} of the
 * points both matched, and (4) a client library from PyPI ({@code osrm-py}) getting a match from us.
 * Run by {@code mvn -Posrm test -Dosrm.routed=PATH -Dosrm.python=PATH}, the paths as
 * {@code bash .ci/osrm-setup} prints them; skipped without them.
 *
 * <p>Every difference the suite tolerates is named in one of three places: {@link #DELIBERATE}
 * (keys or types we write differently on purpose), {@link #BY_DESIGN} (options we refuse where OSRM
 * answers) and {@link #KNOWN_MISMATCHES} (found, reported, not yet fixed; the suite fails once one of
 * them agrees, so that the list stays true). With {@code -Dosrm.debug=1} it also prints, per valid
 * request, the matchings and null tracepoints of both answers, and every tracepoint that disagrees.
 */
@Tag("osrm")
class OsrmDifferentialTest {

    static final Path PBF = Path.of("src/test/resources/io/github/stpiwc/osm/andorra.osm.pbf");
    static final Path TRIP = Path.of("src/test/resources/io/github/stpiwc/osm/andorra_trip.csv");
    static final Path ROUTE = Path.of("src/test/resources/io/github/stpiwc/server/osrm/andorra_route.csv");
    static final Path OSRM_MAP = Path.of("target/osrm/andorra.osrm");
    static final String M = OsrmCases.M;

    /** Synthetic drives whose tracepoints are compared, and the share of them that must agree. */
    static final int DRIVES = 12;
    static final double AGREEMENT_FLOOR = 0.90;

    /**
     * The one place for the key and type differences of an Ok answer that we make on purpose: a
     * {@link JsonShape.Difference#pattern()} and the reason. Empty: our answers have OSRM's keys and
     * types everywhere the suite looks.
     */
    static final Map<String, String> DELIBERATE = Map.of();

    /** Places where a {@code null} against a value is an outcome of matching, not a shape. */
    static final Set<String> NULLABLE = Set.of("tracepoints[]");

    /**
     * Requests OSRM answers Ok that we refuse with InvalidOptions on purpose ({@code OsrmRequests}: an
     * option we cannot honour is refused by name, never ignored): case name and reason.
     */
    static final Map<String, String> BY_DESIGN = Map.of(
            "steps-true", "no turn-by-turn instructions: steps=true is refused rather than answered without them",
            "bearings", "bearings are not used by our matchers: refused rather than ignored",
            "skip-waypoints", "skip_waypoints is not honoured: refused rather than ignored",
            "tidy-with-waypoints", "tidy may leave out a waypoint: refused (OSRM tidies and keeps the waypoints)");

    /**
     * Differences found between our server and OSRM and reported, not yet fixed: case name and what
     * differs. A case here that agrees fails the suite: take it out then.
     */
    static final Map<String, String> KNOWN_MISMATCHES = known(
            // on purpose: nothing is guessed or ignored (docs/SERVE.md)
            "polyline-truncated", "a polyline cut inside a value: OSRM 200 Ok (decoded as far as it goes), ours 400 "
                    + "InvalidUrl: the cut is refused, not guessed at",
            "post-unknown-key-ignored", "POST with an unknown key: OSRM 200 Ok (ignored), ours 400 InvalidQuery: an "
                    + "unknown option is refused in a body as in a URL",
            "timestamps-all-equal", "every timestamp equal: OSRM 400 NoMatch, ours 200 Ok (legs of 0 s): a vehicle "
                    + "standing still is matched",
            // refused by both, another status or code
            "polyline-short", "polyline(abc): OSRM 400 InvalidOptions (fewer than two points), ours 400 InvalidUrl",
            "service-matchx", "/matchx/v1/…: OSRM 400 InvalidService, ours 404 NotFound (the server has other services)");

    private static Map<String, String> known(String... nameAndWhat) {
        Map<String, String> m = new LinkedHashMap<>();
        for (int i = 0; i < nameAndWhat.length; i += 2) {
            m.put(nameAndWhat[i], nameAndWhat[i + 1]);
        }
        return m;
    }

    static HttpClient http;
    static OsrmRouted osrm;
    static MatchServer server;
    static Routes routes;
    static LoadedNetwork map;
    static String ours;
    static String theirs;
    static Trace trip;
    static Trace route;

    static final Map<String, Integer> counts = new TreeMap<>();
    static final Map<String, Integer> classes = new TreeMap<>();
    static final List<String> notes = new ArrayList<>();

    /** One answer: status and body, parsed when it is JSON. */
    record Answer(int status, String text, JsonNode json) {
        String code() {
            return json != null && json.has("code") ? json.get("code").asText() : null;
        }

        @Override
        public String toString() {
            return status + " " + (text.length() > 300 ? text.substring(0, 300) + "…" : text);
        }
    }

    @BeforeAll
    static void start() throws Exception {
        String routed = System.getProperty("osrm.routed", "");
        skipUnless(!routed.isBlank() && !routed.equals("UNAVAILABLE") && Files.isExecutable(Path.of(routed)),
                "no osrm-routed: run bash .ci/osrm-setup and pass the path it prints as -Dosrm.routed=PATH");
        skipUnless(Files.exists(OSRM_MAP.resolveSibling("andorra.osrm.ready")),
                "no prepared OSRM map in target/osrm: run bash .ci/osrm-setup");
        http = HttpClient.newBuilder().version(HttpClient.Version.HTTP_1_1).connectTimeout(Duration.ofSeconds(5)).build();
        osrm = OsrmRouted.start(Path.of(routed), OSRM_MAP, http, Duration.ofSeconds(30));
        theirs = "http://127.0.0.1:" + osrm.uri().getPort();
        map = MapMatching.loadNetwork(PBF, RoadProfile.CAR);
        ServerContext ctx = new ServerContext(map, MatchOptions.defaults(), TripOptions.defaults(),
                ServeOptions.defaults().withAddress("127.0.0.1", 0).withAccessLog(false));
        routes = Routes.standard(ctx);
        server = MatchServer.start(ctx, routes.endpoints(), routes::liveSessions);
        ours = "http://127.0.0.1:" + server.uri().getPort();
        trip = Trace.read(TRIP);
        route = Trace.read(ROUTE);
    }

    /** Skips the class, and says why on the console too (surefire shows a class skipped in @BeforeAll as 0 tests). */
    static void skipUnless(boolean ok, String why) {
        if (!ok) {
            System.out.println("OSRM differential: skipped: " + why);
        }
        Assumptions.assumeTrue(ok, why);
    }

    @AfterAll
    static void stop() {
        if (server != null) {
            server.close();
            routes.stop();
        }
        if (osrm != null) {
            osrm.close();
        }
        int valid = counts.getOrDefault("valid", 0);
        int invalid = counts.getOrDefault("invalid", 0);
        int drives = counts.getOrDefault("drives", 0);
        int byDesign = counts.getOrDefault("by design", 0);
        int methods = counts.getOrDefault("other methods", 0);
        int client = counts.getOrDefault("client", 0);
        int all = valid + invalid + drives + byDesign + methods + client;
        int tp = counts.getOrDefault("tracepoints compared", 0);
        int agree = counts.getOrDefault("agreeing", 0);
        if (all > 0) {
            System.out.printf(Locale.ROOT, "OSRM differential: %d requests compared (%d valid, %d invalid, %d drives, "
                            + "%d refused by design, %d HEAD/OPTIONS, %d from osrm-py), %d known mismatches; "
                            + "%d tracepoints compared, %d agreeing (%.1f %%)%n",
                    all, valid, invalid, drives, byDesign, methods, client, counts.getOrDefault("known mismatches", 0),
                    tp, agree, tp == 0 ? 0 : 100.0 * agree / tp);
            if (!classes.isEmpty()) {
                System.out.println("OSRM differential, tracepoints: " + classes);
            }
            notes.forEach(n -> System.out.println("OSRM differential: " + n));
        }
    }

    /** The comparison itself, on two small trees: it must see a missing key, a type and a null where one is allowed. */
    @Test
    void shapeComparisonSeesKeysAndTypes() throws Exception {
        JsonNode a = HttpAnswer.JSON.readTree("{\"code\":\"Ok\",\"n\":52.0,\"tracepoints\":[null,{\"x\":1}],"
                + "\"legs\":[{\"steps\":[],\"d\":\"1\"}]}");
        JsonNode b = HttpAnswer.JSON.readTree("{\"code\":\"Ok\",\"n\":52,\"tracepoints\":[{\"x\":1},{\"x\":1}],"
                + "\"legs\":[{\"steps\":[],\"d\":1,\"e\":[]}],\"extra\":true}");
        List<String> d = JsonShape.compare(a, b, NULLABLE).stream().map(JsonShape.Difference::toString).toList();
        assertEquals(List.of("extra: only OSRM's answer has it (boolean)", "legs[0].d: ours is string, OSRM's is number",
                "legs[0].e: only OSRM's answer has it (array)"), d);
    }

    // --- (1) valid requests: the same keys and types -----------------------------------------------

    @Test
    void validRequestsGetAnswersOfTheSameShape() throws Exception {
        List<Req> cases = OsrmCases.valid(trip, route);
        assertTrue(cases.size() >= 30, "valid cases: " + cases.size());
        List<String> failures = new ArrayList<>();
        for (Req r : cases) {
            Answer a = send(ours, r);
            Answer b = send(theirs, r);
            count("valid");
            String problem = null;
            if (a.status() != 200 || b.status() != 200 || !"Ok".equals(a.code()) || !"Ok".equals(b.code())) {
                problem = "ours " + a + " | OSRM " + b;
            } else {
                List<String> d = shapeDifferences(a.json(), b.json());
                if (!d.isEmpty()) {
                    problem = String.join("; ", d);
                }
                if (System.getProperty("osrm.debug") != null) {
                    notes.add("DBG " + r.name() + ": matchings " + a.json().get("matchings").size() + " vs "
                            + b.json().get("matchings").size() + ", null tracepoints " + nulls(a.json()) + " vs "
                            + nulls(b.json()));
                }
            }
            judge(r, problem, failures);
        }
        assertTrue(failures.isEmpty(), failures.size() + " of " + cases.size() + " valid requests differ:\n"
                + String.join("\n", failures));
    }

    /** The differences of shape, less the deliberate ones. */
    static List<String> shapeDifferences(JsonNode a, JsonNode b) {
        List<String> out = new ArrayList<>();
        for (JsonShape.Difference d : JsonShape.compare(a, b, NULLABLE)) {
            if (!DELIBERATE.containsKey(d.pattern())) {
                out.add(d.toString());
            }
        }
        return out;
    }

    /** Records a case's outcome: a problem fails it unless it is a known mismatch; a known one that agrees fails too. */
    static void judge(Req r, String problem, List<String> failures) {
        boolean known = KNOWN_MISMATCHES.containsKey(r.name());
        if (problem != null && known) {
            count("known mismatches");
            notes.add("known mismatch " + r.name() + ": " + problem);
        } else if (problem != null) {
            failures.add(r.name() + " " + r.method() + " " + r.target() + (r.body() == null ? "" : " " + r.body())
                    + ": " + problem);
        } else if (known) {
            failures.add(r.name() + " agrees with OSRM now: take it out of KNOWN_MISMATCHES ("
                    + KNOWN_MISMATCHES.get(r.name()) + ")");
        }
    }

    // --- (2) invalid requests: the same status and code --------------------------------------------

    @Test
    void invalidRequestsGetTheSameStatusAndCode() throws Exception {
        List<Req> cases = OsrmCases.invalid(trip);
        assertTrue(cases.size() >= 20, "invalid cases: " + cases.size());
        assertSameStatusAndCode(cases, "invalid");
    }

    /** HEAD and OPTIONS, which OSRM answers without a JSON body: the same status. */
    @Test
    void otherMethodsGetTheSameStatus() throws Exception {
        String two = M + "1.532909,42.623636;1.53312,42.623543";
        assertSameStatusAndCode(List.of(new Req("method-head", "HEAD", two, null, null),
                new Req("method-options", "OPTIONS", two, null, null)), "other methods");
    }

    static void assertSameStatusAndCode(List<Req> cases, String kind) throws Exception {
        List<String> failures = new ArrayList<>();
        for (Req r : cases) {
            Answer a = send(ours, r);
            Answer b = send(theirs, r);
            count(kind);
            String problem = null;
            if (a.status() != b.status() || !java.util.Objects.equals(a.code(), b.code())) {
                problem = "ours " + a + " | OSRM " + b;
            } else if (a.json() != null && b.json() != null) {
                List<String> d = shapeDifferences(a.json(), b.json());
                if (!d.isEmpty()) {
                    problem = String.join("; ", d);
                }
            }
            judge(r, problem, failures);
        }
        assertTrue(failures.isEmpty(), failures.size() + " of " + cases.size() + " " + kind + " requests differ:\n"
                + String.join("\n", failures));
    }

    // --- options we refuse by design ----------------------------------------------------------------

    @Test
    void optionsRefusedByDesignAreOkForOsrm() throws Exception {
        List<Req> cases = OsrmCases.byDesign(trip);
        List<String> failures = new ArrayList<>();
        for (Req r : cases) {
            Answer a = send(ours, r);
            Answer b = send(theirs, r);
            count("by design");
            if (a.status() != 400 || !"InvalidOptions".equals(a.code()) || b.status() != 200 || !"Ok".equals(b.code())) {
                failures.add(r.name() + " (" + BY_DESIGN.get(r.name()) + "): expected ours 400 InvalidOptions and "
                        + "OSRM 200 Ok, got ours " + a + " | OSRM " + b);
            }
        }
        assertEquals(BY_DESIGN.keySet(), Set.copyOf(cases.stream().map(Req::name).toList()));
        assertTrue(failures.isEmpty(), String.join("\n", failures));
    }

    // --- (3) synthetic drives: the same node pair under each tracepoint ----------------------------

    @Test
    void syntheticDrivesMatchTheSameSegments() throws Exception {
        List<AndorraDrives.Drive> drives = AndorraDrives.make(map.network(), 20260101L, DRIVES, 100);
        NodePairs segments = new NodePairs(map.network());
        List<String> failures = new ArrayList<>();
        int compared = 0;
        int agreeing = 0;
        for (int d = 0; d < drives.size(); d++) {
            AndorraDrives.Drive drive = drives.get(d);
            Trace t = new Trace(drive.lon(), drive.lat(), drive.time());
            Req r = OsrmCases.get("drive-" + d, M + OsrmCases.coords(t) + "?timestamps=" + OsrmCases.join(t.time())
                    + "&annotations=nodes&overview=false&generate_hints=false");
            Answer a = send(ours, r);
            Answer b = send(theirs, r);
            count("drives");
            if (!"Ok".equals(a.code()) || !"Ok".equals(b.code())) {
                failures.add(r.name() + ": ours " + a + " | OSRM " + b);
                continue;
            }
            List<String> shape = shapeDifferences(a.json(), b.json());
            if (!shape.isEmpty()) {
                failures.add(r.name() + ": " + String.join("; ", shape));
            }
            Pair[] x = NodePairs.of(a.json());
            Pair[] y = NodePairs.of(b.json());
            for (int i = 0; i < t.size(); i++) {
                String k = segments.classify(x[i], y[i], a.json().get("tracepoints").get(i),
                        b.json().get("tracepoints").get(i));
                classes.merge(k, 1, Integer::sum);
                if (!k.equals("agree") && System.getProperty("osrm.debug") != null) {
                    notes.add("DBG " + r.name() + " #" + i + "/" + t.size() + " " + k + " ours " + x[i] + " "
                            + a.json().get("tracepoints").get(i) + " OSRM " + y[i] + " " + b.json().get("tracepoints").get(i));
                }
                if (x[i] != null && y[i] != null) {
                    compared++;
                    if (x[i].equals(y[i])) {
                        agreeing++;
                    }
                }
            }
        }
        counts.merge("tracepoints compared", compared, Integer::sum);
        counts.merge("agreeing", agreeing, Integer::sum);
        assertTrue(failures.isEmpty(), String.join("\n", failures));
        assertTrue(compared > 0, "no tracepoint matched by both");
        assertTrue(agreeing >= AGREEMENT_FLOOR * compared, agreeing + " of " + compared
                + " tracepoints agree, under " + AGREEMENT_FLOOR + ": " + classes);
    }

    // --- (4) a client library from PyPI against our server -----------------------------------------

    @Test
    void osrmPyClientGetsAMatchFromUs() throws Exception {
        String python = System.getProperty("osrm.python", "");
        Assumptions.assumeTrue(!python.isBlank() && Files.isExecutable(Path.of(python)),
                "no python with osrm-py: run bash .ci/osrm-setup and pass the path it prints as -Dosrm.python=PATH");
        String script = String.join("\n",
                "import json, sys, osrm",
                "client = osrm.Client(host=sys.argv[1], profile='driving', timeout=30, max_retries=1)",
                "pts = json.loads(sys.argv[2])",
                "res = client.match(coordinates=pts['c'], timestamps=pts['t'], radiuses=[10] * len(pts['c']))",
                "print(json.dumps(res))");
        ObjectNode pts = HttpAnswer.JSON.createObjectNode();
        ArrayNode cs = pts.putArray("c");
        ArrayNode tss = pts.putArray("t");
        for (int i = 0; i < trip.size(); i++) {
            cs.addArray().add(trip.lon()[i]).add(trip.lat()[i]);
            tss.add(trip.time()[i]);
        }
        JsonNode a = python(python, script, ours, pts.toString());
        JsonNode b = python(python, script, theirs, pts.toString());
        count("client");
        count("client");
        assertEquals("Ok", a.get("code").asText(), a.toString());
        assertEquals(trip.size(), a.get("tracepoints").size(), a.toString());
        assertTrue(a.get("matchings").size() >= 1, a.toString());
        assertTrue(a.get("matchings").get(0).get("geometry").isObject(), "osrm-py asks for geojson: " + a);
        List<String> d = shapeDifferences(a, b);
        assertTrue(d.isEmpty(), "osrm-py's answer from us and from OSRM differ: " + d);
    }

    static JsonNode python(String python, String script, String base, String arg) throws Exception {
        Process p = new ProcessBuilder(python, "-c", script, base, arg).redirectErrorStream(false).start();
        p.getOutputStream().close();
        byte[] err;
        byte[] out;
        try (var o = p.getInputStream(); var e = p.getErrorStream()) {
            if (!p.waitFor(60, TimeUnit.SECONDS)) {
                p.destroyForcibly();
                fail("osrm-py took more than 60 s against " + base);
            }
            out = o.readAllBytes();
            err = e.readAllBytes();
        }
        assertEquals(0, p.exitValue(), "osrm-py against " + base + ": " + new String(err, StandardCharsets.UTF_8));
        return HttpAnswer.JSON.readTree(out);
    }

    // --- requests and traces ------------------------------------------------------------------------

    static Answer send(String base, Req r) throws IOException, InterruptedException {
        HttpRequest.Builder b = HttpRequest.newBuilder(URI.create(base + r.target())).timeout(Duration.ofSeconds(30));
        HttpRequest.BodyPublisher body = r.body() == null ? HttpRequest.BodyPublishers.noBody()
                : HttpRequest.BodyPublishers.ofString(r.body());
        if (r.contentType() != null) {
            b.header("Content-Type", r.contentType());
        }
        HttpResponse<String> a = http.send(b.method(r.method(), body).build(), HttpResponse.BodyHandlers.ofString());
        JsonNode json = null;
        try {
            json = a.body().isEmpty() ? null : HttpAnswer.JSON.readTree(a.body());
        } catch (IOException notJson) {
            // compared by status only
        }
        return new Answer(a.statusCode(), a.body(), json);
    }

    static String nulls(JsonNode answer) {
        List<Integer> out = new ArrayList<>();
        for (int i = 0; i < answer.get("tracepoints").size(); i++) {
            if (answer.get("tracepoints").get(i).isNull()) {
                out.add(i);
            }
        }
        return out.toString();
    }

    static void count(String what) {
        counts.merge(what, 1, Integer::sum);
    }
}
