package io.github.stpiwc.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import io.github.stpiwc.Fixtures;
import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.matching.MatchLoop;
import io.github.stpiwc.matching.MatchResult;
import io.github.stpiwc.matching.MatchedPoint;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.osm.RoadProfile;
import io.github.stpiwc.trajectory.GpsFix;
import io.github.stpiwc.trajectory.Trajectory;
import io.github.stpiwc.trajectory.TripOptions;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code serve} as a process: it prints its URL once the map is read, SIGTERM stops it with exit 0 and
 * writes the live sessions to {@code --state-dir}, and the next start reads them back, so that a
 * vehicle's matches across the restart are those of a session never interrupted.
 */
class ServeCliTest {

    private static final Pattern READY = Pattern.compile("ready at (http://\\S+/) ");
    private static final HttpClient HTTP = HttpClient.newHttpClient();
    private static final ObjectMapper JSON = new ObjectMapper();

    @Test
    void aSessionGoesOnAcrossSigtermAndRestartAsIfNeverStopped(@TempDir Path dir) throws Exception {
        Path state = dir.resolve("state");
        Trajectory trip = MapMatching.readTrip(Fixtures.SAMPLE_TRIP, TripOptions.defaults());
        MatchResult expected = MatchLoop.run(MapMatching.matcher(MapMatching.loadNetwork(Fixtures.SAMPLE_OSM,
                RoadProfile.CAR).network(), Strategy.TP, MatchOptions.defaults()), trip);
        int half = trip.size() / 2;
        List<JsonNode> got = new ArrayList<>();

        Path run1 = dir.resolve("run1");
        Process first = ChildCli.start(run1, 512, "serve", "--osm", Fixtures.SAMPLE_OSM.toString(), "--port", "0",
                "--state-dir", state.toString(), "--no-access-log");
        URI uri = ready(first, run1);
        got.addAll(post(uri, trip.fixes().subList(0, half)));
        first.destroy(); // SIGTERM
        assertTrue(first.waitFor(30, TimeUnit.SECONDS));
        assertEquals(0, first.exitValue(), String.join("\n", ChildCli.stderr(run1)));
        assertTrue(String.join("\n", ChildCli.stderr(run1)).contains("1 live session written to " + state),
                String.join("\n", ChildCli.stderr(run1)));

        Path run2 = dir.resolve("run2");
        Process second = ChildCli.start(run2, 512, "serve", "--osm", Fixtures.SAMPLE_OSM.toString(), "--port", "0",
                "--state-dir", state.toString(), "--no-access-log");
        try {
            URI uri2 = ready(second, run2);
            assertTrue(Files.readString(run2.resolve("stdout.txt")).contains("1 live session restored"));
            got.addAll(post(uri2, trip.fixes().subList(half, trip.size())));
            JsonNode last = JSON.readTree(HTTP.send(HttpRequest.newBuilder(uri2.resolve("/v1/vehicles/van-1")).DELETE()
                    .build(), HttpResponse.BodyHandlers.ofString()).body());
            last.get("matches").forEach(got::add);
        } finally {
            second.destroy();
            second.waitFor(30, TimeUnit.SECONDS);
        }
        assertEquals(expected.points().size(), got.size());
        for (int i = 0; i < got.size(); i++) {
            MatchedPoint e = expected.points().get(i);
            assertEquals(e.fix().index(), got.get(i).get("index").asInt());
            assertEquals(e.isMatched() ? e.segment().wayId() : -1, got.get(i).get("way_id").asLong(-1), "match " + i);
            assertEquals(e.isMatched() ? e.target().osmId() : -1, got.get(i).get("target_node").asLong(-1), "match " + i);
        }
    }

    @Test
    void aBadMapIsExit3WithOneLineAndNoServerLeft(@TempDir Path dir) throws Exception {
        Path bad = Files.writeString(dir.resolve("bad.osm"), "<osm><node id='1' lat='x' lon='2'/></osm>");
        Process p = ChildCli.start(dir, 256, "serve", "--osm", bad.toString(), "--port", "0");
        assertTrue(p.waitFor(60, TimeUnit.SECONDS));
        assertEquals(ExitCodes.BAD_INPUT, p.exitValue());
        List<String> err = ChildCli.stderr(dir);
        assertEquals(1, err.size(), err.toString());
        assertTrue(err.get(0).startsWith("stp-iwc: " + bad), err.toString());
    }

    private static URI ready(Process p, Path dir) throws Exception {
        for (int i = 0; i < 600; i++) {
            Matcher m = READY.matcher(Files.readString(dir.resolve("stdout.txt")));
            if (m.find()) {
                return URI.create(m.group(1));
            }
            if (!p.isAlive()) {
                throw new AssertionError("serve exited " + p.exitValue() + ": " + ChildCli.stderr(dir));
            }
            Thread.sleep(100);
        }
        throw new AssertionError("serve printed no ready line in 60 s");
    }

    private static List<JsonNode> post(URI uri, List<GpsFix> fixes) throws Exception {
        List<JsonNode> out = new ArrayList<>();
        for (int i = 0; i < fixes.size(); i += 25) {
            StringBuilder b = new StringBuilder("{\"fixes\":[");
            for (int k = i; k < Math.min(fixes.size(), i + 25); k++) {
                GpsFix f = fixes.get(k);
                b.append(k > i ? "," : "").append("{\"lat\":").append(f.latDeg()).append(",\"lon\":").append(f.lonDeg())
                        .append(",\"time\":\"").append(f.time()).append("\"}");
            }
            HttpResponse<String> r = HTTP.send(HttpRequest.newBuilder(uri.resolve("/v1/vehicles/van-1/fixes"))
                    .POST(HttpRequest.BodyPublishers.ofString(b.append("]}").toString())).build(),
                    HttpResponse.BodyHandlers.ofString());
            assertEquals(200, r.statusCode(), r.body());
            JSON.readTree(r.body()).get("matches").forEach(out::add);
        }
        return out;
    }
}
