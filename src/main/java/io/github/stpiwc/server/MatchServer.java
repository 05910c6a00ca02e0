package io.github.stpiwc.server;

import java.io.PrintStream;
import java.net.URI;
import java.nio.ByteBuffer;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.RejectedExecutionException;
import java.util.concurrent.SynchronousQueue;
import java.util.concurrent.ThreadPoolExecutor;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.IntSupplier;
import org.eclipse.jetty.http.HttpHeader;
import org.eclipse.jetty.http.HttpURI;
import org.eclipse.jetty.http.UriCompliance;
import org.eclipse.jetty.io.Content;
import org.eclipse.jetty.server.Handler;
import org.eclipse.jetty.server.HttpConfiguration;
import org.eclipse.jetty.server.HttpConnectionFactory;
import org.eclipse.jetty.server.NetworkConnectionLimit;
import org.eclipse.jetty.server.Request;
import org.eclipse.jetty.server.Response;
import org.eclipse.jetty.server.Server;
import org.eclipse.jetty.server.ServerConnector;
import org.eclipse.jetty.server.handler.ErrorHandler;
import org.eclipse.jetty.server.handler.GracefulHandler;
import org.eclipse.jetty.util.Callback;
import org.eclipse.jetty.util.thread.QueuedThreadPool;

/**
 * The HTTP server of {@code serve}: Jetty's non-blocking connector reads each request (headers and a
 * body within {@code --max-body}, silent for no more than {@code readTimeout}, the whole body within
 * {@code readTimeout} and its length at {@code minDataRate}), and a fixed pool of matching threads with a bounded queue answers it; a
 * request past the queue gets 503 {@code TooBusy} with {@code Retry-After}. {@code /health} and
 * {@code /metrics} are answered at once, never queued. Every answer is JSON or text of ours: no stack
 * trace, class name or file path reaches a client. One access-log line per request.
 */
public final class MatchServer implements AutoCloseable {

    /** Connections open at once, at most: a slow client holds one, never a matching thread. */
    static final int MAX_CONNECTIONS = 4096;

    private final Server jetty;
    private final ServerConnector connector;
    private final ThreadPoolExecutor workers;
    private final ServeOptions limits;
    private final PrintStream log;
    private final AtomicInteger waiting = new AtomicInteger();
    /** Cuts off a body that arrives slower than the minimum data rate (Jetty 12.1 does not). */
    private final java.util.concurrent.ScheduledExecutorService bodyTimer =
            java.util.concurrent.Executors.newSingleThreadScheduledExecutor(r -> {
                Thread t = new Thread(r, "body-timer");
                t.setDaemon(true);
                return t;
            });
    private volatile List<Endpoint> endpoints;
    private volatile ServerMetrics metrics;

    private MatchServer(ServeOptions limits, PrintStream log) {
        this.limits = limits;
        this.log = log;
        BlockingQueue<Runnable> q = limits.queue() == 0 ? new SynchronousQueue<>() : new ArrayBlockingQueue<>(limits.queue());
        AtomicInteger n = new AtomicInteger();
        workers = new ThreadPoolExecutor(limits.threads(), limits.threads(), 60, TimeUnit.SECONDS, q, r -> {
            Thread t = new Thread(r, "match-" + n.incrementAndGet());
            t.setDaemon(true);
            return t;
        }, new ThreadPoolExecutor.AbortPolicy());
        QueuedThreadPool io = new QueuedThreadPool(64, 4);
        io.setName("http");
        io.setDaemon(true);
        jetty = new Server(io);
        HttpConfiguration http = new HttpConfiguration();
        http.setSendServerVersion(false);
        http.setSendXPoweredBy(false);
        http.setRequestHeaderSize(16 * 1024);
        http.setUriCompliance(UriCompliance.LEGACY);
        connector = new ServerConnector(jetty, 1, 1, new HttpConnectionFactory(http));
        connector.setHost(limits.host());
        connector.setPort(limits.port());
        connector.setIdleTimeout(limits.readTimeout().toMillis());
        jetty.addConnector(connector);
        jetty.addBean(new NetworkConnectionLimit(MAX_CONNECTIONS, connector));
        jetty.setHandler(new GracefulHandler(new Dispatch()));
        jetty.setErrorHandler(new JsonErrors());
        jetty.setStopTimeout(limits.drainTimeout().toMillis());
        jetty.setStopAtShutdown(false);
    }

    /**
     * Listens at once, answering 503 to everything but {@code /health} (503 too, "loading") until
     * {@link #serve} gives it its endpoints: an orchestrator sees the port open while the map loads.
     *
     * @param log where the access log goes
     */
    public static MatchServer listen(ServeOptions limits, PrintStream log) {
        MatchServer s = new MatchServer(limits, log);
        try {
            s.jetty.start();
        } catch (Exception e) {
            s.workers.shutdownNow();
            throw new IllegalStateException("cannot listen on " + limits.host() + ":" + limits.port() + ": "
                    + e.getMessage(), e);
        }
        return s;
    }

    /** Listens and serves the endpoints at once; for tests and programs that load the map first. */
    public static MatchServer start(ServerContext ctx, List<Endpoint> endpoints, IntSupplier liveSessions) {
        MatchServer s = listen(ctx.limits(), ctx.limits().accessLog() ? System.out : null);
        s.serve(endpoints, liveSessions);
        return s;
    }

    /** Listens and serves the endpoints at once, without live sessions. */
    public static MatchServer start(ServerContext ctx, List<Endpoint> endpoints) {
        return start(ctx, endpoints, () -> 0);
    }

    /** The map is loaded: from now on requests reach these endpoints, and {@code /health} is 200. */
    public void serve(List<Endpoint> served, IntSupplier liveSessions) {
        metrics = new ServerMetrics(liveSessions, waiting::get);
        endpoints = List.copyOf(served);
    }

    /** The address it listens at, such as {@code http://127.0.0.1:5000/}. */
    public URI uri() {
        String host = limits.host().contains(":") ? "[" + limits.host() + "]" : limits.host();
        return URI.create("http://" + host + ":" + connector.getLocalPort() + "/");
    }

    /** Whether the map is loaded and requests are served. */
    public boolean ready() {
        return endpoints != null;
    }

    /**
     * Stops: takes no new connection, waits up to the drain timeout for the requests in flight, then
     * ends the matching threads.
     */
    @Override
    public void close() {
        try {
            jetty.stop();
        } catch (Exception e) {
            // stopping is best effort: the process is ending
        }
        workers.shutdown();
        try {
            workers.awaitTermination(limits.drainTimeout().toMillis(), TimeUnit.MILLISECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        workers.shutdownNow();
        bodyTimer.shutdownNow();
    }

    /** Reads a request, then answers it inline (health, metrics) or on a matching thread. */
    private final class Dispatch extends Handler.Abstract.NonBlocking {
        @Override
        public boolean handle(Request request, Response response, Callback callback) {
            long t0 = System.nanoTime();
            HttpURI uri = request.getHttpURI();
            // methods are case-sensitive (RFC 9110): "get" is no GET
            String method = request.getMethod();
            String path;
            Map<String, List<String>> query;
            try {
                path = UrlParts.decodePath(uri.getPath());
                query = UrlParts.query(uri.getQuery());
            } catch (RuntimeException e) {
                send(request, response, callback, "-", t0, Answers.error(400, "InvalidUrl",
                        "URL string malformed: it is not valid percent-encoded UTF-8"));
                return true;
            }
            List<Endpoint> served = endpoints;
            if (path.equals("/health")) {
                send(request, response, callback, "health", t0, served == null
                        ? Answers.error(503, "Loading", "the map is being read")
                        : HttpAnswer.json(200, Map.of("status", "ok")));
                return true;
            }
            if (served == null) {
                send(request, response, callback, "-", t0, Answers.error(503, "Loading", "the map is being read")
                        .withHeader("Retry-After", "5"));
                return true;
            }
            if (path.equals("/metrics") && method.equals("GET")) {
                send(request, response, callback, "metrics", t0, metrics.scrape());
                return true;
            }
            Endpoint endpoint = null;
            for (Endpoint e : served) {
                if (e.answers(path)) {
                    endpoint = e;
                    break;
                }
            }
            if (endpoint == null) {
                send(request, response, callback, "-", t0, Answers.error(404, "NotFound", "no route " + Answers.quote(path)
                        + ": see GET / for the page, /match/v1/driving/..., /trace_attributes, /v1/vehicles/ID/fixes"));
                return true;
            }
            if (method.equals("OPTIONS")) {
                send(request, response, callback, endpoint.name(), t0, new HttpAnswer(204, "text/plain", new byte[0],
                        Map.of("Allow", allowed(endpoint)), 0));
                return true;
            }
            // HEAD is GET's answer without its body (Jetty sends the headers only)
            String asked = method.equals("HEAD") ? "GET" : method;
            if (!endpoint.methods().contains(asked)) {
                send(request, response, callback, endpoint.name(), t0, Answers.error(405, "InvalidMethod",
                        method + " is not taken here; take " + String.join(" or ", endpoint.methods().stream().sorted()
                                .toList())).withHeader("Allow", allowed(endpoint)));
                return true;
            }
            long declared = request.getLength();
            if (declared > limits.maxBodyBytes()) {
                send(request, response, callback, endpoint.name(), t0, tooLarge(declared));
                return true;
            }
            Endpoint chosen = endpoint;
            String contentType = String.valueOf(request.getHeaders().get(HttpHeader.CONTENT_TYPE));
            // a request without a body (most GETs) sets no timer
            java.util.concurrent.Future<?> cutOff = declared == 0 ? java.util.concurrent.CompletableFuture.completedFuture(null)
                    : bodyTimer.schedule(() -> request.fail(new java.util.concurrent.TimeoutException("body too slow")),
                    bodyBudgetNanos(declared), TimeUnit.NANOSECONDS);
            Content.Source.asByteArrayAsync(request, (int) Math.min(Integer.MAX_VALUE - 16, limits.maxBodyBytes()))
                    .whenComplete((body, failure) -> {
                        cutOff.cancel(false);
                        if (failure != null) {
                            send(request, response, callback, chosen.name(), t0, unread(failure));
                            return;
                        }
                        HttpCall call = new HttpCall(asked, path, uri.getPath(), query, body,
                                contentType.equals("null") ? "" : contentType);
                        queue(request, response, callback, chosen, call, t0);
                    });
            return true;
        }
    }

    /**
     * The longest a body may take to arrive whole: the read timeout, and its length at the slowest data
     * rate allowed (the most a body may be when its length is not announced) [ns].
     */
    private long bodyBudgetNanos(long declared) {
        long bytes = declared >= 0 ? declared : limits.maxBodyBytes();
        double atRate = limits.minDataRate() == 0 ? 365 * 86400.0 : bytes / (double) limits.minDataRate();
        return limits.readTimeout().toNanos() + (long) Math.min(365 * 86400e9, atRate * 1e9);
    }

    private void queue(Request request, Response response, Callback callback, Endpoint endpoint, HttpCall call, long t0) {
        // the wait for a thread counts from the body's arrival: a slow upload is no busy server
        long deadline = System.nanoTime() + limits.readTimeout().toNanos();
        try {
            waiting.incrementAndGet();
            workers.execute(() -> {
                waiting.decrementAndGet();
                HttpAnswer a = System.nanoTime() > deadline
                        ? busy("the request waited longer than " + limits.readTimeout().toSeconds() + " s for a matching thread")
                        : Answers.of(endpoint, call, log);
                send(request, response, callback, endpoint.name(), t0, a);
            });
        } catch (RejectedExecutionException e) {
            waiting.decrementAndGet();
            send(request, response, callback, endpoint.name(), t0, busy("every matching thread is busy and "
                    + limits.queue() + " requests wait"));
        }
    }

    private static String allowed(Endpoint e) {
        List<String> m = new ArrayList<>(e.methods().stream().sorted().toList());
        if (m.contains("GET")) {
            m.add("HEAD");
        }
        m.add("OPTIONS");
        return String.join(", ", m);
    }

    private static HttpAnswer busy(String why) {
        return Answers.error(503, "TooBusy", why + "; try again shortly").withHeader("Retry-After", "1");
    }

    private HttpAnswer tooLarge(long bytes) {
        return Answers.error(413, "TooBig", "the body has " + (bytes < 0 ? "more than " + limits.maxBodyBytes() : bytes)
                + " bytes, more than the " + limits.maxBodyBytes() + " that --max-body allows");
    }

    private HttpAnswer unread(Throwable failure) {
        String m = String.valueOf(failure.getMessage());
        if (failure instanceof IllegalArgumentException || m.contains("too large") || m.contains("exceed")) {
            return tooLarge(-1);
        }
        return Answers.error(408, "Timeout", "the request body did not arrive in time (silent for "
                + limits.readTimeout().toSeconds() + " s, or slower than " + limits.minDataRate() + " bytes/s)");
    }

    private void send(Request request, Response response, Callback callback, String route, long t0, HttpAnswer a) {
        response.setStatus(a.status());
        response.getHeaders().put(HttpHeader.CONTENT_TYPE, a.contentType());
        a.headers().forEach((k, v) -> response.getHeaders().put(k, v));
        response.write(true, ByteBuffer.wrap(a.body()), callback);
        long nanos = System.nanoTime() - t0;
        ServerMetrics m = metrics;
        if (m != null) {
            m.answered(route, a.status(), nanos, a.points());
        }
        if (log != null) {
            log.printf(Locale.ROOT, "%s %s %s %d points=%d ms=%.1f%n", Request.getRemoteAddr(request),
                    request.getMethod(), route, a.status(), a.points(), nanos / 1e6);
        }
    }

    /** Jetty's own refusals (a request line it cannot parse, headers too large) in our JSON. */
    private static final class JsonErrors extends ErrorHandler {
        @Override
        public boolean handle(Request request, Response response, Callback callback) {
            int status = response.getStatus() > 0 ? response.getStatus() : 400;
            Object why = request.getAttribute(ERROR_MESSAGE);
            HttpAnswer a = Answers.error(status, status == 431 ? "TooBig" : "InvalidQuery",
                    "the request could not be read" + (why == null ? "" : ": " + Answers.clean(why.toString())));
            response.getHeaders().put(HttpHeader.CONTENT_TYPE, a.contentType());
            response.write(true, ByteBuffer.wrap(a.body()), callback);
            return true;
        }
    }
}
