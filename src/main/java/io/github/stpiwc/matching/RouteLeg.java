package io.github.stpiwc.matching;

import java.io.Serializable;
import java.util.Arrays;

/**
 * The road a strategy with a path drove from the previous match of the trip to this one: the
 * segments in travel order, each as a directed segment {@code 2·index} (driven from its first node
 * to its second) or {@code 2·index + 1} (against way order).
 *
 * @param startsPart whether the path starts here (the trip's first match, or a restart after a gap
 *                   or where nothing could be reached): {@code driven} is then only this match's
 *                   own segment
 * @param driven     the directed segments entered since the previous match, ending with this
 *                   match's segment; empty when the match stays on the previous one's segment in
 *                   the same direction
 */
public record RouteLeg(boolean startsPart, int[] driven) implements Serializable {

    public RouteLeg {
        driven = driven.clone();
    }

    /** The directed segments, a copy. */
    @Override
    public int[] driven() {
        return driven.clone();
    }

    /** How many directed segments were entered. */
    public int size() {
        return driven.length;
    }

    /** The segment index of the k-th directed segment. */
    public int segment(int k) {
        return segmentOf(driven[k]);
    }

    /** Whether the k-th directed segment is driven in way order. */
    public boolean inWayOrder(int k) {
        return inWayOrderOf(driven[k]);
    }

    /** The segment index of a directed segment. */
    public static int segmentOf(int directed) {
        return directed >>> 1;
    }

    /** Whether a directed segment is driven in way order. */
    public static boolean inWayOrderOf(int directed) {
        return (directed & 1) == 0;
    }

    /** The directed segment of a segment index and a direction. */
    public static int directed(int segmentIndex, boolean wayOrder) {
        return 2 * segmentIndex + (wayOrder ? 0 : 1);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof RouteLeg l && l.startsPart == startsPart && Arrays.equals(l.driven, driven);
    }

    @Override
    public int hashCode() {
        return 31 * Boolean.hashCode(startsPart) + Arrays.hashCode(driven);
    }

    @Override
    public String toString() {
        return (startsPart ? "start " : "") + Arrays.toString(driven);
    }
}
