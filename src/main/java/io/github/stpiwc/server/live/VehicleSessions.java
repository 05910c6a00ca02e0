package io.github.stpiwc.server.live;

import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.matching.MatchedPoint;
import io.github.stpiwc.matching.Matcher;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.server.Answers;
import io.github.stpiwc.server.Endpoint;
import io.github.stpiwc.server.HttpAnswer;
import io.github.stpiwc.server.HttpCall;
import io.github.stpiwc.server.ServerContext;
import io.github.stpiwc.trajectory.GpsFix;
import java.time.Instant;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import java.util.regex.Pattern;

/**
 * Live vehicle sessions, the thesis's real-time matching as a service: each vehicle's fixes go into one
 * online matcher as they arrive, and each call answers the matches they decided, in order, with the
 * lag of {@code --tp-lag} (TP; the thesis's variants answer at once). {@code DELETE} finishes a trip and
 * answers the rest; a session idle for {@code --session-idle} is finished by itself, and a finished
 * session's last answer is kept for {@code --session-keep}. At most {@code --max-sessions} live at once:
 * a new one past it is refused (503), none is ever dropped.
 */
public final class VehicleSessions implements AutoCloseable {

    static final Pattern PATH = Pattern.compile("/v1/vehicles/([A-Za-z0-9._~-]{1,128})(/fixes)?");

    private final ServerContext ctx;
    private final Map<String, VehicleSession> sessions = new ConcurrentHashMap<>();
    private final ScheduledExecutorService reaper;

    public VehicleSessions(ServerContext ctx) {
        this.ctx = ctx;
        reaper = Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, "session-reaper");
            t.setDaemon(true);
            return t;
        });
        long every = Math.max(50, Math.min(5000, ctx.limits().sessionIdle().toMillis() / 4));
        reaper.scheduleWithFixedDelay(this::reap, every, every, TimeUnit.MILLISECONDS);
    }

    /** {@code POST /v1/vehicles/{id}/fixes}, {@code GET} and {@code DELETE /v1/vehicles/{id}}. */
    public Endpoint endpoint() {
        return new Endpoint("vehicles", Set.of("GET", "POST", "DELETE"), PATH, this::answer);
    }

    /** Live sessions at the moment (finished ones not counted). */
    public int live() {
        int n = 0;
        for (VehicleSession s : sessions.values()) {
            if (!s.finished()) {
                n++;
            }
        }
        return n;
    }

    HttpAnswer answer(HttpCall call) {
        java.util.regex.Matcher m = PATH.matcher(call.path());
        if (!m.matches()) {
            throw FixBatch.bad(404, "NotFound", "a vehicle id is 1 to 128 letters, digits or . _ ~ -");
        }
        String id = m.group(1);
        boolean fixes = m.group(2) != null;
        if (fixes != call.method().equals("POST")) {
            throw FixBatch.bad(405, "MethodNotAllowed", fixes ? "POST fixes to /v1/vehicles/" + id + "/fixes"
                    : "GET or DELETE /v1/vehicles/" + id + "; POST its fixes to /v1/vehicles/" + id + "/fixes");
        }
        return switch (call.method()) {
            case "POST" -> post(id, call);
            case "DELETE" -> delete(id);
            default -> get(id);
        };
    }

    private HttpAnswer post(String id, HttpCall call) {
        VehicleSession s = sessions.get(id);
        if (s == null || s.finished()) {
            s = open(id, call);
        }
        synchronized (s) {
            if (s.finished()) {
                throw FixBatch.bad(409, "Finished", "the session " + id + " was just finished ("
                        + s.finishedBy + "); send the fixes again to start a new one");
            }
            List<GpsFix> batch = FixBatch.read(call.body(), s.fixes, s.lastTime, ctx.limits().maxPoints());
            List<MatchedPoint> decided = s.take(batch);
            return HttpAnswer.json(200, SessionJson.answer(s, decided), batch.size());
        }
    }

    private VehicleSession open(String id, HttpCall call) {
        Strategy strategy = strategy(call.param("variant"));
        synchronized (sessions) {
            VehicleSession s = sessions.get(id);
            if (s != null && !s.finished()) {
                return s;
            }
            if (live() >= ctx.limits().maxSessions()) {
                throw new io.github.stpiwc.server.HttpProblem(Answers.error(503, "TooManySessions",
                        "there are " + ctx.limits().maxSessions() + " live sessions, as many as --max-sessions allows; "
                                + "finish one (DELETE /v1/vehicles/ID) or try again later").withHeader("Retry-After", "5"));
            }
            Matcher matcher = MapMatching.matcher(ctx.network(), strategy, ctx.options());
            VehicleSession fresh = new VehicleSession(id, strategy, matcher, Instant.now());
            sessions.put(id, fresh);
            return fresh;
        }
    }

    private HttpAnswer delete(String id) {
        VehicleSession s = sessions.get(id);
        if (s == null) {
            throw FixBatch.bad(404, "NoSession", "no session " + id);
        }
        synchronized (s) {
            if (s.finished()) {
                return HttpAnswer.json(200, SessionJson.answer(s, s.finalAnswer));
            }
            List<MatchedPoint> rest = s.finish("DELETE");
            return HttpAnswer.json(200, SessionJson.answer(s, rest), 0);
        }
    }

    private HttpAnswer get(String id) {
        VehicleSession s = sessions.get(id);
        if (s == null) {
            throw FixBatch.bad(404, "NoSession", "no session " + id + " (or it finished more than "
                    + ctx.limits().sessionKeep().toSeconds() + " s ago)");
        }
        synchronized (s) {
            return HttpAnswer.json(200, SessionJson.state(s));
        }
    }

    /** Finishes the sessions idle too long and forgets those finished longer than the keep time. */
    void reap() {
        long now = System.nanoTime();
        long idle = ctx.limits().sessionIdle().toNanos();
        long keep = ctx.limits().sessionKeep().toNanos();
        for (VehicleSession s : sessions.values()) {
            synchronized (s) {
                if (!s.finished() && now - s.lastSeenNanos > idle) {
                    s.finish("idle for " + ctx.limits().sessionIdle().toSeconds() + " s");
                } else if (s.finished() && now - s.finishedNanos > keep) {
                    sessions.remove(s.id, s);
                }
            }
        }
    }

    private static Strategy strategy(String code) {
        if (code == null) {
            return Strategy.TP;
        }
        try {
            return Strategy.ofCode(code);
        } catch (IllegalArgumentException e) {
            throw FixBatch.bad(400, "InvalidValue", "variant " + Answers.quote(code) + " is not one of TP, S0, GV, AV, "
                    + "iwc, nearest");
        }
    }

    /** The sessions, for {@link SessionStore}. */
    Map<String, VehicleSession> all() {
        return sessions;
    }

    /** Puts back a session read by {@link SessionStore}. */
    void put(VehicleSession s) {
        sessions.put(s.id, s);
    }

    ServerContext context() {
        return ctx;
    }

    @Override
    public void close() {
        reaper.shutdownNow();
    }
}
