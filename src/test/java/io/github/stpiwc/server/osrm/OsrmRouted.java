package io.github.stpiwc.server.osrm;

import java.io.IOException;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;

/**
 * The real {@code osrm-routed} (MLD) on a free port of 127.0.0.1, for tests that compare our server
 * with it: started on a prepared map ({@code .ci/osrm-setup}), waited for until it answers a match,
 * killed by {@link #close()}. Its output goes to a log file next to the map.
 */
final class OsrmRouted implements AutoCloseable {

    /** A two-point match it answers once the map is loaded. */
    static final String PROBE = "/match/v1/driving/1.532909,42.623636;1.53312,42.623543";

    private final Process process;
    private final URI uri;
    private final Path log;

    private OsrmRouted(Process process, URI uri, Path log) {
        this.process = process;
        this.uri = uri;
        this.log = log;
    }

    /**
     * Starts {@code routed --algorithm mld --ip 127.0.0.1 --port P map} and waits up to
     * {@code wait} for a 200 to {@link #PROBE}.
     */
    static OsrmRouted start(Path routed, Path map, HttpClient http, Duration wait)
            throws IOException, InterruptedException {
        int port = freePort();
        Path log = map.resolveSibling("osrm-routed-" + port + ".log");
        Process p = new ProcessBuilder(List.of(routed.toString(), "--algorithm", "mld", "--ip", "127.0.0.1",
                "--port", Integer.toString(port), map.toString()))
                .redirectErrorStream(true).redirectOutput(log.toFile()).start();
        OsrmRouted r = new OsrmRouted(p, URI.create("http://127.0.0.1:" + port), log);
        long deadline = System.nanoTime() + wait.toNanos();
        while (System.nanoTime() < deadline) {
            if (!p.isAlive()) {
                throw new IOException("osrm-routed exited with " + p.exitValue() + ": " + r.logTail());
            }
            try {
                HttpResponse<String> a = http.send(HttpRequest.newBuilder(r.uri.resolve(PROBE))
                        .timeout(Duration.ofSeconds(2)).GET().build(), HttpResponse.BodyHandlers.ofString());
                if (a.statusCode() == 200) {
                    return r;
                }
            } catch (IOException notYet) {
                // not listening yet
            }
            Thread.sleep(100);
        }
        r.close();
        throw new IOException("osrm-routed did not answer within " + wait.toSeconds() + " s: " + r.logTail());
    }

    URI uri() {
        return uri;
    }

    String logTail() {
        try {
            String s = Files.readString(log);
            return s.length() > 2000 ? s.substring(s.length() - 2000) : s;
        } catch (IOException e) {
            return "(no log: " + e.getMessage() + ")";
        }
    }

    @Override
    public void close() {
        process.destroy();
        try {
            if (!process.waitFor(5, java.util.concurrent.TimeUnit.SECONDS)) {
                process.destroyForcibly();
                process.waitFor(5, java.util.concurrent.TimeUnit.SECONDS);
            }
        } catch (InterruptedException e) {
            process.destroyForcibly();
            Thread.currentThread().interrupt();
        }
    }

    private static int freePort() throws IOException {
        try (ServerSocket s = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            return s.getLocalPort();
        }
    }
}
