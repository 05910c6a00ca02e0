package io.github.stpiwc.matching;

import io.github.stpiwc.trajectory.GpsFix;
import java.util.List;

/**
 * The one contract of every matching strategy, online as the thesis's Algorithm 1: the fixes of one
 * trip go in one at a time, in trip order, and decided matches come out, in trip order too. A
 * strategy that judges each fix alone returns its match at once (the thesis's variants need two
 * earlier fixes for the STP window, so their first two fixes get none); one that keeps a path
 * decides a fix later, possibly several at once, and {@link #finish()} decides the rest. Each fix
 * gets at most one match. The state between two fixes is a value ({@link #snapshot()}), so a
 * streaming engine can checkpoint a trip and resume it elsewhere. Matchers time nothing: the
 * driving loop ({@link MatchLoop}) does. Not thread-safe: one matcher per trip.
 */
public interface Matcher {

    /** The strategy this matcher implements. */
    Strategy strategy();

    /**
     * Takes the next fix of the trip.
     *
     * @return the matches this fix decided, in trip order: none, the fix's own, or earlier fixes'
     */
    List<MatchedPoint> update(GpsFix fix);

    /** The trip has ended: decides every fix still waiting. No fix may follow. */
    List<MatchedPoint> finish();

    /** Times the path was restarted by a gap (the first start not counted); 0 without a path. */
    default int restarts() {
        return 0;
    }

    /**
     * The state of the trip so far, as a value that does not change when the matcher goes on:
     * serializable, and holding segments by index, not the network.
     */
    MatcherState snapshot();

    /**
     * Continues from a snapshot taken of a matcher of the same strategy on the same network with the
     * same parameters: the matches that follow are those the snapshotted matcher would have given.
     *
     * @throws IllegalArgumentException when the snapshot is of another strategy
     */
    void restore(MatcherState state);
}
