package io.github.stpiwc.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.osm.LoadedNetwork;
import io.github.stpiwc.osm.RoadProfile;
import io.github.stpiwc.trajectory.TripOptions;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.Socket;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CountDownLatch;
import java.util.regex.Pattern;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The server over real sockets: its health and metrics, its refusals in JSON without a trace of the
 * code, a bounded queue answering 503 with Retry-After, and clients that send garbage or trickle
 * bytes holding no matching thread.
 */
class MatchServerTest {

    private static LoadedNetwork map;
    private static final HttpClient HTTP = HttpClient.newBuilder().connectTimeout(Duration.ofSeconds(5)).build();

    @BeforeAll
    static void load() {
        map = MapMatching.loadNetwork(Path.of("data/kubicka/00000051/map.osm"), RoadProfile.CAR);
    }

    @AfterAll
    static void done() {
        map = null;
    }

    private static ServerContext context(ServeOptions limits) {
        return new ServerContext(map, MatchOptions.defaults(), TripOptions.defaults(),
                limits.withAddress("127.0.0.1", 0).withAccessLog(false));
    }

    private static Endpoint echo() {
        return new Endpoint("echo", Set.of("POST"), Pattern.compile("/echo"),
                c -> HttpAnswer.text(200, "text/plain", c.body().length + " bytes"));
    }

    @Test
    void healthIs503WhileTheMapLoadsThen200() throws Exception {
        try (MatchServer s = MatchServer.listen(context(ServeOptions.defaults()).limits(), null)) {
            assertEquals(503, get(s, "/health").statusCode());
            assertEquals(503, get(s, "/match/v1/driving/1,2;3,4").statusCode(), "nothing is answered before the map");
            s.serve(List.of(echo()), () -> 0);
            assertEquals(200, get(s, "/health").statusCode());
        }
    }

    @Test
    void metricsCountRequestsByRouteAndStatusInPrometheusText() throws Exception {
        try (MatchServer s = MatchServer.start(context(ServeOptions.defaults()), List.of(echo()))) {
            post(s, "/echo", "hello");
            get(s, "/nowhere");
            String m = get(s, "/metrics").body();
            assertTrue(m.contains("stpiwc_requests_total{route=\"echo\",status=\"200\"} 1"), m);
            assertTrue(m.contains("stpiwc_requests_total{route=\"-\",status=\"404\"} 1"), m);
            assertTrue(m.contains("stpiwc_request_seconds_bucket{route=\"echo\""), m);
            assertTrue(m.contains("stpiwc_live_sessions") && m.contains("stpiwc_heap_used_bytes"), m);
        }
    }

    @Test
    void aBodyOverMaxBodyIs413BeforeItIsRead() throws Exception {
        ServeOptions small = ServeOptions.defaults().withRequestLimits(100, 2048, Duration.ofSeconds(5), 0);
        try (MatchServer s = MatchServer.start(context(small), List.of(echo()))) {
            HttpResponse<String> r = post(s, "/echo", "x".repeat(5000));
            assertEquals(413, r.statusCode());
            assertTrue(r.body().contains("--max-body"), r.body());
            assertEquals(200, post(s, "/echo", "x".repeat(2000)).statusCode());
            assertEquals(413, raw(s, "POST /echo HTTP/1.1\r\nHost: x\r\nContent-Length: 1073741824\r\n\r\n").status,
                    "a gigabyte announced is refused at once");
        }
    }

    @Test
    void pastTheQueueARequestIs503TooBusyWithRetryAfter() throws Exception {
        CountDownLatch release = new CountDownLatch(1);
        CountDownLatch started = new CountDownLatch(1);
        Endpoint slow = new Endpoint("slow", Set.of("GET"), Pattern.compile("/slow"), c -> {
            started.countDown();
            try {
                release.await(60, java.util.concurrent.TimeUnit.SECONDS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
            return HttpAnswer.text(200, "text/plain", "done");
        });
        try (MatchServer s = MatchServer.start(context(ServeOptions.defaults().withWorkers(1, 1)), List.of(slow))) {
            List<CompletableFuture<HttpResponse<String>>> held = new ArrayList<>();
            try {
                held.add(sendAsync(s, "/slow"));
                assertTrue(started.await(30, java.util.concurrent.TimeUnit.SECONDS), "the one thread took the first");
                held.add(sendAsync(s, "/slow"));
                for (int i = 0; i < 300 && !get(s, "/metrics").body().contains("stpiwc_requests_waiting 1"); i++) {
                    Thread.sleep(20);
                }
                HttpResponse<String> busy = get(s, "/slow");
                assertEquals(503, busy.statusCode(), "a third request past one thread and a queue of one is refused");
                assertTrue(busy.body().contains("\"code\":\"TooBusy\""), busy.body());
                assertEquals("1", busy.headers().firstValue("Retry-After").orElse(""));
                assertEquals(200, get(s, "/health").statusCode(), "health is answered whatever the queue");
            } finally {
                release.countDown();
            }
            for (CompletableFuture<HttpResponse<String>> f : held) {
                assertEquals(200, f.get(60, java.util.concurrent.TimeUnit.SECONDS).statusCode(),
                        "the requests taken are answered");
            }
        }
    }

    @Test
    void garbageOnTheSocketGetsA400InJsonAndTheServerStaysHealthy() throws Exception {
        try (MatchServer s = MatchServer.start(context(ServeOptions.defaults()), List.of(echo()))) {
            Raw r = raw(s, "\u0001\u0002 GARBAGE \u00ff\r\n\r\n");
            assertEquals(400, r.status, r.text);
            assertFalse(r.text.contains("Exception") || r.text.contains("jetty") || r.text.contains(".java"), r.text);
            assertEquals(200, get(s, "/health").statusCode());
        }
    }

    @Test
    void aClientTricklingItsBodyIsCutOffAndHoldsNoMatchingThread() throws Exception {
        ServeOptions strict = ServeOptions.defaults().withWorkers(1, 0)
                .withRequestLimits(100, 1 << 20, Duration.ofMillis(800), 1024);
        try (MatchServer s = MatchServer.start(context(strict), List.of(echo()));
             Socket slow = new Socket(s.uri().getHost(), s.uri().getPort())) {
            OutputStream out = slow.getOutputStream();
            out.write("POST /echo HTTP/1.1\r\nHost: x\r\nContent-Length: 100000\r\n\r\n".getBytes(StandardCharsets.US_ASCII));
            out.flush();
            // the only matching thread is free: another request is answered while the slow one trickles
            for (int i = 0; i < 3; i++) {
                out.write('x');
                out.flush();
                assertEquals(200, post(s, "/echo", "quick").statusCode());
                Thread.sleep(300);
            }
            slow.setSoTimeout(5000);
            String answer = new String(slow.getInputStream().readNBytes(400), StandardCharsets.UTF_8);
            assertTrue(answer.startsWith("HTTP/1.1 408") || answer.isEmpty(), "cut off: " + answer);
        }
    }

    @Test
    void aBodyTrickledSlowerThanTheMinimumRateIsCutOffThoughNeverSilent() throws Exception {
        ServeOptions strict = ServeOptions.defaults().withRequestLimits(100, 1 << 20, Duration.ofSeconds(1), 50);
        try (MatchServer s = MatchServer.start(context(strict), List.of(echo()));
             Socket slow = new Socket(s.uri().getHost(), s.uri().getPort())) {
            slow.setSoTimeout(10_000);
            OutputStream out = slow.getOutputStream();
            out.write("POST /echo HTTP/1.1\r\nHost: x\r\nContent-Length: 100\r\n\r\n".getBytes(StandardCharsets.US_ASCII));
            long t0 = System.nanoTime();
            // a byte every 200 ms: never silent for the 1 s read timeout, but 5 B/s where 50 are asked
            String answer = "";
            for (int i = 0; i < 100 && answer.isEmpty(); i++) {
                try {
                    out.write('x');
                    out.flush();
                } catch (java.io.IOException closed) {
                    break;
                }
                Thread.sleep(200);
                if (slow.getInputStream().available() > 0) {
                    answer = new String(slow.getInputStream().readNBytes(slow.getInputStream().available()),
                            StandardCharsets.UTF_8);
                }
            }
            double s0 = (System.nanoTime() - t0) / 1e9;
            assertTrue(answer.startsWith("HTTP/1.1 408"), "cut off with 408 after " + s0 + " s: " + answer);
            assertTrue(s0 < 6, "within the read timeout and the body's length at the rate (3 s), took " + s0 + " s");
        }
    }

    @Test
    void anUploadSlowerThanTheReadTimeoutButAboveTheRateIsAnsweredNotBusy() throws Exception {
        ServeOptions strict = ServeOptions.defaults().withRequestLimits(100, 1 << 20, Duration.ofSeconds(1), 50);
        try (MatchServer s = MatchServer.start(context(strict), List.of(echo()));
             Socket slow = new Socket(s.uri().getHost(), s.uri().getPort())) {
            slow.setSoTimeout(10_000);
            OutputStream out = slow.getOutputStream();
            out.write("POST /echo HTTP/1.1\r\nHost: x\r\nContent-Length: 300\r\n\r\n".getBytes(StandardCharsets.US_ASCII));
            for (int i = 0; i < 10; i++) { // 30 bytes every 200 ms: 150 B/s, 2 s in all
                out.write("x".repeat(30).getBytes(StandardCharsets.US_ASCII));
                out.flush();
                Thread.sleep(200);
            }
            String answer = new String(slow.getInputStream().readNBytes(120), StandardCharsets.UTF_8);
            assertTrue(answer.startsWith("HTTP/1.1 200"), answer);
        }
    }

    private static HttpResponse<String> get(MatchServer s, String path) throws Exception {
        return HTTP.send(HttpRequest.newBuilder(URI.create(s.uri() + path.substring(1))).timeout(Duration.ofSeconds(60))
                .build(), HttpResponse.BodyHandlers.ofString());
    }

    private static CompletableFuture<HttpResponse<String>> sendAsync(MatchServer s, String path) {
        return HTTP.sendAsync(HttpRequest.newBuilder(URI.create(s.uri() + path.substring(1)))
                .timeout(Duration.ofSeconds(60)).build(), HttpResponse.BodyHandlers.ofString());
    }

    private static HttpResponse<String> post(MatchServer s, String path, String body) throws Exception {
        return HTTP.send(HttpRequest.newBuilder(URI.create(s.uri() + path.substring(1))).timeout(Duration.ofSeconds(60))
                .POST(HttpRequest.BodyPublishers.ofString(body)).build(), HttpResponse.BodyHandlers.ofString());
    }

    private record Raw(int status, String text) {
    }

    private static Raw raw(MatchServer s, String request) throws Exception {
        try (Socket sock = new Socket(s.uri().getHost(), s.uri().getPort())) {
            sock.setSoTimeout(5000);
            sock.getOutputStream().write(request.getBytes(StandardCharsets.ISO_8859_1));
            sock.getOutputStream().flush();
            InputStream in = sock.getInputStream();
            String text = new String(in.readNBytes(600), StandardCharsets.UTF_8);
            int status = text.startsWith("HTTP/1.1 ") ? Integer.parseInt(text.substring(9, 12)) : -1;
            return new Raw(status, text);
        }
    }
}
