package io.github.stpiwc.server;

import io.prometheus.metrics.config.EscapingScheme;
import io.prometheus.metrics.core.metrics.Counter;
import io.prometheus.metrics.core.metrics.GaugeWithCallback;
import io.prometheus.metrics.core.metrics.Histogram;
import io.prometheus.metrics.expositionformats.PrometheusTextFormatWriter;
import io.prometheus.metrics.model.registry.PrometheusRegistry;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.function.IntSupplier;

/**
 * What {@code GET /metrics} shows, in Prometheus's text format: requests by route and status, their
 * latency, the points matched, the live sessions, the requests waiting, and the heap. One registry
 * per server, so that several servers in one JVM (tests) keep their own counts.
 */
public final class ServerMetrics {

    private final PrometheusRegistry registry = new PrometheusRegistry();
    private final Counter requests;
    private final Histogram latency;
    private final Counter points;
    private final PrometheusTextFormatWriter writer = PrometheusTextFormatWriter.create();

    /**
     * @param liveSessions the live vehicle sessions at the moment
     * @param waiting      the requests waiting for a matching thread at the moment
     */
    public ServerMetrics(IntSupplier liveSessions, IntSupplier waiting) {
        requests = Counter.builder().name("stpiwc_requests_total").help("HTTP requests answered, by route and status")
                .labelNames("route", "status").register(registry);
        latency = Histogram.builder().name("stpiwc_request_seconds")
                .help("time from a request's arrival to its answer, by route [s]").unit(null)
                .classicUpperBounds(0.0005, 0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10)
                .classicOnly().labelNames("route").register(registry);
        points = Counter.builder().name("stpiwc_points_matched_total").help("GPS fixes matched, by route")
                .labelNames("route").register(registry);
        GaugeWithCallback.builder().name("stpiwc_live_sessions").help("live vehicle sessions")
                .callback(cb -> cb.call(liveSessions.getAsInt())).register(registry);
        GaugeWithCallback.builder().name("stpiwc_requests_waiting").help("requests waiting for a matching thread")
                .callback(cb -> cb.call(waiting.getAsInt())).register(registry);
        GaugeWithCallback.builder().name("stpiwc_heap_used_bytes").help("Java heap in use [B]")
                .callback(cb -> cb.call(java.lang.management.ManagementFactory.getMemoryMXBean().getHeapMemoryUsage()
                        .getUsed())).register(registry);
        GaugeWithCallback.builder().name("stpiwc_heap_max_bytes").help("the Java heap's limit [B]")
                .callback(cb -> cb.call(Runtime.getRuntime().maxMemory())).register(registry);
    }

    /** Counts one answered request. */
    public void answered(String route, int status, long nanos, int pointsMatched) {
        requests.labelValues(route, Integer.toString(status)).inc();
        latency.labelValues(route).observe(nanos / 1e9);
        if (pointsMatched > 0) {
            points.labelValues(route).inc(pointsMatched);
        }
    }

    /** The text of {@code /metrics}. */
    public HttpAnswer scrape() {
        ByteArrayOutputStream out = new ByteArrayOutputStream(4096);
        try {
            writer.write(out, registry.scrape(), EscapingScheme.ALLOW_UTF8);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return new HttpAnswer(200, PrometheusTextFormatWriter.CONTENT_TYPE, out.toByteArray(), java.util.Map.of(), 0);
    }
}
