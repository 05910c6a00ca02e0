package io.github.stpiwc.server.live;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.matching.MatchLoop;
import io.github.stpiwc.matching.MatchResult;
import io.github.stpiwc.matching.MatchedPoint;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.osm.LoadedNetwork;
import io.github.stpiwc.osm.RoadProfile;
import io.github.stpiwc.server.HttpAnswer;
import io.github.stpiwc.server.HttpCall;
import io.github.stpiwc.server.HttpProblem;
import io.github.stpiwc.server.ServeOptions;
import io.github.stpiwc.server.ServerContext;
import io.github.stpiwc.trajectory.GpsFix;
import io.github.stpiwc.trajectory.Trajectory;
import io.github.stpiwc.trajectory.TripOptions;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * Live sessions give, call by call, exactly the matches {@link MatchLoop} gives fed the same fixes, on
 * every recorded trip of the repository (and of the shared data set when it is beside it), sent in
 * batches of random sizes; across a stop and start through the state folder too.
 */
class VehicleSessionsTest {

    /** The recorded trips: the repository's, and the shared data set's when present. */
    static Stream<Path> trips() throws IOException {
        List<Path> dirs = new ArrayList<>();
        for (Path root : List.of(Path.of("data", "kubicka"), Path.of("..", "shared", "data", "kubicka"),
                Path.of("..", "shared", "data", "kubicka-more"))) {
            if (Files.isDirectory(root)) {
                try (Stream<Path> s = Files.list(root)) {
                    s.filter(d -> Files.isRegularFile(d.resolve("track.csv")) && Files.isRegularFile(d.resolve("map.osm")))
                            .sorted().forEach(dirs::add);
                }
            }
        }
        return dirs.stream();
    }

    @ParameterizedTest
    @MethodSource("trips")
    void aSessionGivesTheMatchesOfTheMatchLoopFedTheSameFixes(Path drive) {
        LoadedNetwork map = MapMatching.loadNetwork(drive.resolve("map.osm"), RoadProfile.CAR);
        Trajectory trip = MapMatching.readTrip(drive.resolve("track.csv"), TripOptions.defaults());
        ServerContext ctx = context(map, ServeOptions.defaults());
        MatchResult expected = MatchLoop.run(MapMatching.matcher(map.network(), Strategy.TP, ctx.options()), trip);
        try (VehicleSessions sessions = new VehicleSessions(ctx)) {
            List<JsonNode> got = feed(sessions, "car", trip.fixes(), new Random(drive.hashCode()));
            got.addAll(list(call(sessions, "DELETE", "car", null).get("matches")));
            assertSame(expected.points(), got, drive.toString());
        }
    }

    @Test
    void sessionsWrittenAtAStopGoOnAfterTheStartAsIfNeverStopped(@TempDir Path state) {
        LoadedNetwork map = MapMatching.loadNetwork(Path.of("data/kubicka/00000051/map.osm"), RoadProfile.CAR);
        Trajectory trip = MapMatching.readTrip(Path.of("data/kubicka/00000051/track.csv"), TripOptions.defaults());
        ServerContext ctx = context(map, ServeOptions.defaults().withSessions(Duration.ofMinutes(10),
                Duration.ofMinutes(10), 100, state));
        MatchResult expected = MatchLoop.run(MapMatching.matcher(map.network(), Strategy.TP, ctx.options()), trip);
        int half = trip.size() / 2;
        List<JsonNode> got;
        try (VehicleSessions before = new VehicleSessions(ctx)) {
            got = feed(before, "bus-7", trip.fixes().subList(0, half), new Random(7));
            assertEquals(1, assertDoesNotThrowIo(() -> SessionStore.save(before, state)));
        }
        try (VehicleSessions after = new VehicleSessions(ctx)) {
            assertEquals(1, SessionStore.restore(after, state));
            assertEquals(1, after.live());
            got.addAll(feed(after, "bus-7", trip.fixes().subList(half, trip.size()), new Random(8)));
            got.addAll(list(call(after, "DELETE", "bus-7", null).get("matches")));
        }
        assertSame(expected.points(), got, "stopped and started at fix " + half);
        assertTrue(Files.exists(state.resolve(SessionStore.READ)), "the file read is set aside, never read twice");
    }

    @Test
    void aFixOlderThanTheSessionsLastIs409AndNothingOfTheCallIsTaken() {
        try (VehicleSessions s = new VehicleSessions(context(sample(), ServeOptions.defaults()))) {
            call(s, "POST", "v", "{\"fixes\":[{\"lat\":55.456,\"lon\":37.29,\"time\":1000}]}");
            HttpProblem p = assertThrows(HttpProblem.class, () -> call(s, "POST", "v",
                    "{\"fixes\":[{\"lat\":55.456,\"lon\":37.29,\"time\":1001},{\"lat\":55.456,\"lon\":37.29,\"time\":999}]}"));
            assertEquals(409, p.answer().status());
            assertTrue(new String(p.answer().body(), StandardCharsets.UTF_8).contains("fix 1"), "names the fix");
            assertEquals(1, call(s, "GET", "v", null).get("fixes").asInt(), "the call's first fix was not taken");
        }
    }

    @Test
    void aNewSessionPastTheMaximumIs503AndNoSessionIsDropped() {
        ServeOptions two = ServeOptions.defaults().withSessions(Duration.ofMinutes(10), Duration.ofMinutes(10), 2, null);
        try (VehicleSessions s = new VehicleSessions(context(sample(), two))) {
            String fix = "{\"fixes\":[{\"lat\":55.456,\"lon\":37.29,\"time\":\"2026-12-21T10:00:00Z\"}]}";
            call(s, "POST", "a", fix);
            call(s, "POST", "b", fix);
            HttpProblem p = assertThrows(HttpProblem.class, () -> call(s, "POST", "c", fix));
            assertEquals(503, p.answer().status());
            assertEquals(2, s.live());
            call(s, "DELETE", "a", null);
            call(s, "POST", "c", fix);
            assertEquals(2, s.live(), "a finished session frees its place");
        }
    }

    @Test
    void anIdleSessionIsFinishedByItselfAndItsLastAnswerKept() throws InterruptedException {
        ServeOptions quick = ServeOptions.defaults().withSessions(Duration.ofMillis(200), Duration.ofMinutes(1), 10, null);
        try (VehicleSessions s = new VehicleSessions(context(sample(), quick))) {
            call(s, "POST", "idle", "{\"fixes\":[{\"lat\":55.456,\"lon\":37.29,\"time\":1000},"
                    + "{\"lat\":55.4561,\"lon\":37.2901,\"time\":1001}]}");
            for (int i = 0; i < 100 && s.live() > 0; i++) {
                Thread.sleep(50);
            }
            JsonNode state = call(s, "GET", "idle", null);
            assertEquals("finished", state.get("state").asText());
            assertEquals(2, state.get("decided").asInt(), "every fix was decided when it finished");
            assertTrue(state.get("finished_by").asText().startsWith("idle"));
        }
    }

    @Test
    void aFixWithoutATimeIsRefusedWithAMessageNamingIt() {
        try (VehicleSessions s = new VehicleSessions(context(sample(), ServeOptions.defaults()))) {
            HttpProblem p = assertThrows(HttpProblem.class, () -> call(s, "POST", "v",
                    "{\"fixes\":[{\"lat\":55.456,\"lon\":37.29}]}"));
            assertEquals(400, p.answer().status());
            assertTrue(new String(p.answer().body(), StandardCharsets.UTF_8).contains("fix 0 has no \\\"time\\\""));
        }
    }

    private static List<JsonNode> feed(VehicleSessions sessions, String id, List<GpsFix> fixes, Random random) {
        List<JsonNode> got = new ArrayList<>();
        int i = 0;
        while (i < fixes.size()) {
            int n = Math.min(fixes.size() - i, 1 + random.nextInt(12));
            StringBuilder body = new StringBuilder("{\"fixes\":[");
            for (int k = i; k < i + n; k++) {
                GpsFix f = fixes.get(k);
                body.append(k > i ? "," : "").append("{\"lat\":").append(f.latDeg()).append(",\"lon\":").append(f.lonDeg())
                        .append(",\"time\":\"").append(f.time()).append('"')
                        .append(Double.isNaN(f.speedMps()) ? "" : ",\"speed\":" + f.speedMps()).append('}');
            }
            got.addAll(list(call(sessions, "POST", id, body.append("]}").toString()).get("matches")));
            i += n;
        }
        return got;
    }

    private static void assertSame(List<MatchedPoint> expected, List<JsonNode> got, String what) {
        assertEquals(expected.size(), got.size(), what + ": matches given out");
        for (int i = 0; i < expected.size(); i++) {
            MatchedPoint e = expected.get(i);
            JsonNode g = got.get(i);
            String at = what + ", match " + i;
            assertEquals(e.fix().index(), g.get("index").asInt(), at);
            assertEquals(e.status().name().toLowerCase(), g.get("status").asText(), at);
            if (e.isMatched()) {
                assertEquals(e.segment().wayId(), g.get("way_id").asLong(), at);
                assertEquals(e.segment().segmentIndex(), g.get("segment_index").asInt(), at);
                assertEquals(e.source().osmId(), g.get("source_node").asLong(), at);
                assertEquals(e.target().osmId(), g.get("target_node").asLong(), at);
            }
        }
    }

    static JsonNode call(VehicleSessions s, String method, String id, String body) {
        String path = "/v1/vehicles/" + id + (method.equals("POST") ? "/fixes" : "");
        HttpAnswer a = s.answer(new HttpCall(method, path, path, Map.of(),
                body == null ? new byte[0] : body.getBytes(StandardCharsets.UTF_8), "application/json"));
        try {
            return HttpAnswer.JSON.readTree(a.body());
        } catch (IOException e) {
            throw new AssertionError(e);
        }
    }

    private static List<JsonNode> list(JsonNode array) {
        List<JsonNode> out = new ArrayList<>();
        array.forEach(out::add);
        return out;
    }

    private static LoadedNetwork sample() {
        return MapMatching.loadNetwork(Path.of("data/kubicka/00000051/map.osm"), RoadProfile.CAR);
    }

    static ServerContext context(LoadedNetwork map, ServeOptions limits) {
        return new ServerContext(map, MatchOptions.defaults(), TripOptions.defaults(), limits);
    }

    interface IoCall {
        int run() throws IOException;
    }

    private static int assertDoesNotThrowIo(IoCall c) {
        try {
            return c.run();
        } catch (IOException e) {
            throw new AssertionError(e);
        }
    }
}
