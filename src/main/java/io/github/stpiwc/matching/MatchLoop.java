package io.github.stpiwc.matching;

import io.github.stpiwc.trajectory.GpsFix;
import io.github.stpiwc.trajectory.Trajectory;
import java.util.ArrayList;
import java.util.List;
import java.util.function.LongSupplier;

/**
 * The loop that drives a {@link Matcher} over a trip, fix by fix, and times it: batch matching,
 * evaluation, the benchmark and the streaming job all use it. A point's time is the time of the
 * {@link Matcher#update} that took its fix, whenever its match comes out (a lagged strategy
 * decides it during a later update, whose time goes to the later fix); the time of
 * {@link Matcher#finish} is shared equally among the points it decides. Not thread-safe.
 */
public final class MatchLoop {

    private final Matcher matcher;
    private final LongSupplier clock;
    /** Indices and times of the fixes taken whose match has not come out yet, oldest first. */
    private int[] waitingIndex = new int[8];
    private long[] waitingNanos = new long[8];
    private int head;
    private int size;

    public MatchLoop(Matcher matcher) {
        this(matcher, System::nanoTime);
    }

    /** A loop timed by another clock [ns]. */
    MatchLoop(Matcher matcher, LongSupplier clock) {
        this.matcher = matcher;
        this.clock = clock;
    }

    /** The matcher driven. */
    public Matcher matcher() {
        return matcher;
    }

    /** Feeds one fix and returns the matches it decided, each with its time. */
    public List<MatchedPoint> feed(GpsFix fix) {
        long t0 = clock.getAsLong();
        List<MatchedPoint> out = matcher.update(fix);
        long nanos = clock.getAsLong() - t0;
        push(fix.index(), nanos);
        return timed(out, 0);
    }

    /** Ends the trip and returns the matches still waiting, each with its time. */
    public List<MatchedPoint> finish() {
        long t0 = clock.getAsLong();
        List<MatchedPoint> out = matcher.finish();
        long nanos = clock.getAsLong() - t0;
        return timed(out, out.isEmpty() ? 0 : nanos / out.size());
    }

    /** Matches a whole trip with a fresh matcher. */
    public static MatchResult run(Matcher matcher, Trajectory trip) {
        MatchLoop loop = new MatchLoop(matcher);
        List<MatchedPoint> points = new ArrayList<>(trip.size());
        for (GpsFix fix : trip.fixes()) {
            points.addAll(loop.feed(fix));
        }
        points.addAll(loop.finish());
        return new MatchResult(matcher.strategy(), points, matcher.restarts());
    }

    private List<MatchedPoint> timed(List<MatchedPoint> out, long extra) {
        if (out.isEmpty()) {
            return out;
        }
        List<MatchedPoint> timed = new ArrayList<>(out.size());
        for (MatchedPoint p : out) {
            timed.add(p.withNanos(take(p.fix().index()) + extra));
        }
        return timed;
    }

    private void push(int index, long nanos) {
        if (size == waitingIndex.length) {
            int n = size * 2;
            int[] i2 = new int[n];
            long[] n2 = new long[n];
            for (int k = 0; k < size; k++) {
                i2[k] = waitingIndex[(head + k) % size];
                n2[k] = waitingNanos[(head + k) % size];
            }
            waitingIndex = i2;
            waitingNanos = n2;
            head = 0;
        }
        int slot = (head + size) % waitingIndex.length;
        waitingIndex[slot] = index;
        waitingNanos[slot] = nanos;
        size++;
    }

    /**
     * The time of the fix of a match coming out: matches come out in trip order, so the fixes
     * before it that are still waiting got no match and are dropped. 0 for a fix this loop did not
     * take (one fed before the state it resumed from).
     */
    private long take(int index) {
        while (size > 0) {
            int slot = head;
            head = (head + 1) % waitingIndex.length;
            size--;
            if (waitingIndex[slot] == index) {
                return waitingNanos[slot];
            }
            if (waitingIndex[slot] > index) {
                // an earlier fix than any waiting: put nothing back, it was fed before a restore
                head = (head - 1 + waitingIndex.length) % waitingIndex.length;
                size++;
                return 0;
            }
        }
        return 0;
    }
}
