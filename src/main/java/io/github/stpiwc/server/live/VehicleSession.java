package io.github.stpiwc.server.live;

import io.github.stpiwc.matching.MatchLoop;
import io.github.stpiwc.matching.MatchedPoint;
import io.github.stpiwc.matching.Matcher;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.trajectory.GpsFix;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;

/**
 * One vehicle's trip, matched as it drives: the fixes it sends go into one online matcher, in order,
 * and each call gets the matches they decided (TP's after its lag). Calls on one session are taken one
 * at a time. Not thread-safe on its own: {@link VehicleSessions} holds its lock.
 */
final class VehicleSession {

    final String id;
    final Strategy strategy;
    private final MatchLoop loop;
    /** Fixes taken, and so the index of the next [1]. */
    int fixes;
    /** Matches given out [1]. */
    int decided;
    int matched;
    /** The time of the last fix taken; null before the first. */
    Instant lastTime;
    /** When the session last took a call, by {@link System#nanoTime()} [ns]. */
    long lastSeenNanos;
    final Instant created;
    /** Set once finished: the matches of the last answer, and when it was given [ns]. */
    List<MatchedPoint> finalAnswer;
    long finishedNanos;
    String finishedBy;

    VehicleSession(String id, Strategy strategy, Matcher matcher, Instant created) {
        this.id = id;
        this.strategy = strategy;
        this.loop = new MatchLoop(matcher);
        this.created = created;
        this.lastSeenNanos = System.nanoTime();
    }

    Matcher matcher() {
        return loop.matcher();
    }

    boolean finished() {
        return finalAnswer != null;
    }

    /** Takes fixes, already checked to be in time order after the last; returns the matches they decided. */
    List<MatchedPoint> take(List<GpsFix> batch) {
        List<MatchedPoint> out = new ArrayList<>();
        for (GpsFix f : batch) {
            out.addAll(loop.feed(f));
            fixes++;
            lastTime = f.time();
        }
        count(out);
        lastSeenNanos = System.nanoTime();
        return out;
    }

    /** Ends the trip: the matches still waiting. */
    List<MatchedPoint> finish(String by) {
        List<MatchedPoint> out = loop.finish();
        count(out);
        finalAnswer = List.copyOf(out);
        finishedNanos = System.nanoTime();
        finishedBy = by;
        return out;
    }

    private void count(List<MatchedPoint> out) {
        decided += out.size();
        for (MatchedPoint p : out) {
            if (p.isMatched()) {
                matched++;
            }
        }
    }
}
