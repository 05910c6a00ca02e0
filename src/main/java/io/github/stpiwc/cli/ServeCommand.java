package io.github.stpiwc.cli;

import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.api.MatchParameter;
import io.github.stpiwc.flags.ParameterFlags;
import io.github.stpiwc.osm.LoadedNetwork;
import io.github.stpiwc.osm.RoadProfile;
import io.github.stpiwc.server.MatchServer;
import io.github.stpiwc.server.ServeOptions;
import io.github.stpiwc.server.ServerContext;
import io.github.stpiwc.server.routes.Routes;
import java.io.PrintStream;
import java.io.PrintWriter;
import java.net.InetAddress;
import java.net.UnknownHostException;
import java.nio.file.Path;
import java.time.Duration;
import java.util.EnumSet;
import java.util.Locale;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import picocli.CommandLine.Command;
import picocli.CommandLine.IModelTransformer;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Spec;

/**
 * {@code serve}: reads the map once and answers matching over HTTP (docs/SERVE.md): OSRM's match
 * service, Valhalla's trace_attributes, live vehicle sessions, and a page to see a match.
 */
@Command(name = "serve", mixinStandardHelpOptions = true, sortOptions = false, modelTransformer = ServeCommand.Parameters.class,
        description = {"Read a map once and serve map matching over HTTP: GET/POST /match/v1/{profile}/... (OSRM's v5 "
                + "match service), POST /trace_attributes (Valhalla's), POST /v1/vehicles/{id}/fixes (live sessions: "
                + "each match as soon as it is decided), GET / (a page to see a match), GET /health, GET /metrics "
                + "(Prometheus). The matching options below are the defaults of every request.",
                "Stops on SIGTERM or Ctrl-C: takes no new request, answers those in flight (at most --drain-timeout), "
                        + "writes the live sessions to --state-dir, and exits 0."})
final class ServeCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Option(names = "--osm", required = true, paramLabel = "FILE",
            description = "Road map: OSM XML (.osm, .osm.gz) or OSM PBF (.osm.pbf), read once at start.")
    Path osm;

    @Option(names = "--profile", paramLabel = "car|all", defaultValue = "car",
            description = "Which OSM ways are roads: car (default) or all (every highway, footways included).")
    RoadProfile profile;

    @Option(names = "--host", paramLabel = "ADDRESS", defaultValue = "127.0.0.1",
            description = "Address to listen on (default ${DEFAULT-VALUE}: this machine only; another address "
                    + "exposes the server to the network, with a warning).")
    String host;

    @Option(names = "--port", paramLabel = "N", defaultValue = "5000",
            description = "TCP port (default ${DEFAULT-VALUE}; 0 picks a free one, printed in the ready line).")
    int port;

    @Option(names = "--threads", paramLabel = "N", description = "Matching threads (default: one per core).")
    Integer threads;

    @Option(names = "--queue", paramLabel = "N", defaultValue = "64",
            description = "Requests that may wait for a matching thread (default ${DEFAULT-VALUE}); past it 503 "
                    + "TooBusy with Retry-After.")
    int queue;

    @Option(names = "--max-points", paramLabel = "N", defaultValue = "" + ServeOptions.DEFAULT_MAX_POINTS,
            description = "Fixes one request may carry (default ${DEFAULT-VALUE}); more is 400 TooBig.")
    int maxPoints;

    @Option(names = "--max-body", paramLabel = "BYTES", defaultValue = "" + ServeOptions.DEFAULT_MAX_BODY,
            description = "Bytes one request body may carry (default ${DEFAULT-VALUE}, 8 MiB); more is 413.")
    long maxBody;

    @Option(names = "--read-timeout", paramLabel = "S", defaultValue = "10",
            description = "Seconds a connection may stay silent while its request is read, and the longest a "
                    + "request waits in the queue (default ${DEFAULT-VALUE}) [s].")
    double readTimeoutS;

    @Option(names = "--min-data-rate", paramLabel = "B/S", defaultValue = "4096",
            description = "The slowest a request body may arrive once begun (default ${DEFAULT-VALUE}) [bytes/s].")
    long minDataRate;

    @Option(names = "--drain-timeout", paramLabel = "S", defaultValue = "10",
            description = "On SIGTERM, the longest the requests in flight are waited for (default ${DEFAULT-VALUE}) [s].")
    double drainS;

    @Option(names = "--session-idle", paramLabel = "S", defaultValue = "600",
            description = "A live session without a fix for this long is finished by itself (default "
                    + "${DEFAULT-VALUE}) [s].")
    double idleS;

    @Option(names = "--session-keep", paramLabel = "S", defaultValue = "600",
            description = "How long a finished session's last answer is kept for GET (default ${DEFAULT-VALUE}) [s].")
    double keepS;

    @Option(names = "--max-sessions", paramLabel = "N", defaultValue = "100000",
            description = "Live sessions at once (default ${DEFAULT-VALUE}); a new one past it is 503, none dropped.")
    int maxSessions;

    @Option(names = "--state-dir", paramLabel = "DIR",
            description = "Folder where SIGTERM writes the live sessions and start reads them back (default: none, "
                    + "sessions end with the server).")
    Path stateDir;

    @Option(names = "--no-access-log", description = "Print no line per request (default: one line each: "
            + "address, method, route, status, points, ms).")
    boolean noAccessLog;

    @Override
    public Integer call() throws Exception {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        ServeOptions limits;
        try {
            limits = ServeOptions.defaults().withAddress(host, port)
                    .withWorkers(threads == null ? ServeOptions.defaults().threads() : threads, queue)
                    .withRequestLimits(maxPoints, maxBody, seconds(readTimeoutS, "--read-timeout"), minDataRate)
                    .withDrainTimeout(seconds(drainS, "--drain-timeout"))
                    .withSessions(seconds(idleS, "--session-idle"), seconds(keepS, "--session-keep"), maxSessions,
                            stateDir)
                    .withAccessLog(!noAccessLog);
        } catch (IllegalArgumentException e) {
            throw new ParameterException(spec.commandLine(), e.getMessage());
        }
        MatchOptions options = ParameterFlags.matchOptions(spec);
        if (!loopback(host)) {
            err.println("stp-iwc serve: warning: listening on " + host + ", not loopback: anyone who reaches this "
                    + "machine can use the server");
        }
        PrintStream log = limits.accessLog() ? System.out : null;
        MatchServer server = MatchServer.listen(limits, log);
        long t0 = System.nanoTime();
        Routes routes;
        try {
            LoadedNetwork map = MapMatching.loadNetwork(osm, profile, ParameterFlags.loadOptions(spec));
            ServerContext ctx = new ServerContext(map, options, ParameterFlags.tripOptions(spec), limits);
            routes = Routes.standard(ctx);
            server.serve(routes.endpoints(), routes::liveSessions);
            out.printf(Locale.ROOT, "stp-iwc serve: ready at %s (map %s: %d segments, read in %.1f s%s)%n",
                    server.uri(), osm, map.report().segments(), (System.nanoTime() - t0) / 1e9, routes.restoredLine());
            out.flush();
        } catch (RuntimeException | Error e) {
            server.close();
            throw e;
        }
        CountDownLatch stopped = new CountDownLatch(1);
        Thread hook = new Thread(() -> {
            err.println("stp-iwc serve: stopping: answering the requests in flight");
            err.flush();
            server.close();
            String saved = routes.stop();
            err.println("stp-iwc serve: stopped" + saved);
            err.flush();
            stopped.countDown();
            Runtime.getRuntime().halt(ExitCodes.OK);
        }, "serve-stop");
        Runtime.getRuntime().addShutdownHook(hook);
        stopped.await();
        return ExitCodes.OK;
    }

    private Duration seconds(double s, String flag) {
        if (!(s > 0) || s > 365 * 86400.0) {
            throw new ParameterException(spec.commandLine(), flag + " must be more than 0 and at most a year of "
                    + "seconds, got " + s);
        }
        return Duration.ofMillis(Math.max(1, Math.round(s * 1000)));
    }

    private static boolean loopback(String host) {
        try {
            return InetAddress.getByName(host).isLoopbackAddress();
        } catch (UnknownHostException e) {
            return false;
        }
    }

    /** Adds the options of every matching parameter and the map's budgets after the server's own. */
    static final class Parameters implements IModelTransformer {
        @Override
        public CommandSpec transform(CommandSpec spec) {
            return ParameterFlags.addTo(spec, EnumSet.allOf(MatchParameter.Group.class));
        }
    }
}
