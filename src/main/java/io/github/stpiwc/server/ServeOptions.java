package io.github.stpiwc.server;

import java.nio.file.Path;
import java.time.Duration;

/**
 * The limits and address of {@code serve}: where it listens and how much one client may ask of it.
 *
 * @param host          the address to listen on; loopback unless said otherwise
 * @param port          the TCP port; 0 picks a free one
 * @param threads       matching threads: requests are matched by at most this many at once [1]
 * @param queue         requests that may wait for a matching thread; past it a request is refused
 *                      with 503 and {@code Retry-After} [1]
 * @param maxPoints     fixes one request may carry [1]
 * @param maxBodyBytes  bytes one request body may carry [B]
 * @param readTimeout   the longest a connection may stay silent while a request is read (headers or
 *                      body), and the longest a request may wait in the queue
 * @param minDataRate   the slowest a body may arrive once it has begun, so that a client trickling
 *                      bytes holds no connection for long [B/s]
 * @param drainTimeout  on SIGTERM, the longest the requests in flight are waited for
 * @param sessionIdle   a live vehicle session that receives no fix for this long is finished by itself
 * @param sessionKeep   how long a finished session's last answer is kept for {@code GET}
 * @param maxSessions   live sessions at once; a new one past it is refused with 503 [1]
 * @param stateDir      where SIGTERM writes the live sessions and start reads them back; {@code null}:
 *                      sessions end with the process
 * @param accessLog     whether each request prints one line (route, status, points, ms)
 */
public record ServeOptions(String host, int port, int threads, int queue, int maxPoints, long maxBodyBytes,
                           Duration readTimeout, long minDataRate, Duration drainTimeout, Duration sessionIdle,
                           Duration sessionKeep, int maxSessions, Path stateDir, boolean accessLog) {

    /** Fixes per request by default: 10,000 (OSRM's {@code osrm-routed} allows 100). */
    public static final int DEFAULT_MAX_POINTS = 10_000;
    /** Bytes per request body by default: 8 MiB, a trip file of about 80,000 CSV rows. */
    public static final long DEFAULT_MAX_BODY = 8L << 20;

    public ServeOptions {
        if (host == null || host.isBlank()) {
            throw new IllegalArgumentException("host must be an address, got '" + host + "'");
        }
        if (port < 0 || port > 65535) {
            throw new IllegalArgumentException("port must be 0 to 65535, got " + port);
        }
        if (threads < 1 || threads > 1024 || queue < 0 || queue > 100_000) {
            throw new IllegalArgumentException("threads must be 1 to 1024 and queue 0 to 100000, got " + threads
                    + " and " + queue);
        }
        if (maxPoints < 2 || maxPoints > 10_000_000) {
            throw new IllegalArgumentException("maxPoints must be 2 to 10000000, got " + maxPoints);
        }
        if (maxBodyBytes < 1024 || maxBodyBytes > (1L << 30)) {
            throw new IllegalArgumentException("maxBodyBytes must be 1 KiB to 1 GiB, got " + maxBodyBytes);
        }
        if (minDataRate < 0) {
            throw new IllegalArgumentException("minDataRate must be >= 0, got " + minDataRate);
        }
        for (Duration d : new Duration[] {readTimeout, drainTimeout, sessionIdle, sessionKeep}) {
            if (d == null || d.isNegative() || d.isZero() || d.toDays() > 365) {
                throw new IllegalArgumentException("every timeout must be positive and at most a year, got " + d);
            }
        }
        if (maxSessions < 0 || maxSessions > 100_000_000) {
            throw new IllegalArgumentException("maxSessions must be 0 to 100000000, got " + maxSessions);
        }
    }

    /** Loopback on port 5000, a thread per core, and the stated limits. */
    public static ServeOptions defaults() {
        return new ServeOptions("127.0.0.1", 5000, Math.max(1, Runtime.getRuntime().availableProcessors()), 64,
                DEFAULT_MAX_POINTS, DEFAULT_MAX_BODY, Duration.ofSeconds(10), 4096, Duration.ofSeconds(10),
                Duration.ofMinutes(10), Duration.ofMinutes(10), 100_000, null, true);
    }

    /** The same on another address and port. */
    public ServeOptions withAddress(String newHost, int newPort) {
        return new ServeOptions(newHost, newPort, threads, queue, maxPoints, maxBodyBytes, readTimeout, minDataRate,
                drainTimeout, sessionIdle, sessionKeep, maxSessions, stateDir, accessLog);
    }

    /** The same with other matching threads and queue. */
    public ServeOptions withWorkers(int newThreads, int newQueue) {
        return new ServeOptions(host, port, newThreads, newQueue, maxPoints, maxBodyBytes, readTimeout, minDataRate,
                drainTimeout, sessionIdle, sessionKeep, maxSessions, stateDir, accessLog);
    }

    /** The same with other request limits: fixes, body bytes, read timeout and slowest body rate. */
    public ServeOptions withRequestLimits(int newMaxPoints, long newMaxBodyBytes, Duration newReadTimeout,
                                          long newMinDataRate) {
        return new ServeOptions(host, port, threads, queue, newMaxPoints, newMaxBodyBytes, newReadTimeout,
                newMinDataRate, drainTimeout, sessionIdle, sessionKeep, maxSessions, stateDir, accessLog);
    }

    /** The same with other session limits: idle time, keep time, count, and state folder (or null). */
    public ServeOptions withSessions(Duration newIdle, Duration newKeep, int newMaxSessions, Path newStateDir) {
        return new ServeOptions(host, port, threads, queue, maxPoints, maxBodyBytes, readTimeout, minDataRate,
                drainTimeout, newIdle, newKeep, newMaxSessions, newStateDir, accessLog);
    }

    /** The same with another drain timeout on SIGTERM. */
    public ServeOptions withDrainTimeout(Duration newDrain) {
        return new ServeOptions(host, port, threads, queue, maxPoints, maxBodyBytes, readTimeout, minDataRate,
                newDrain, sessionIdle, sessionKeep, maxSessions, stateDir, accessLog);
    }

    /** The same with the access log on or off. */
    public ServeOptions withAccessLog(boolean on) {
        return new ServeOptions(host, port, threads, queue, maxPoints, maxBodyBytes, readTimeout, minDataRate,
                drainTimeout, sessionIdle, sessionKeep, maxSessions, stateDir, on);
    }
}
