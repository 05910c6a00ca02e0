package io.github.stpiwc.tp;

import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.matching.RouteLeg;
import io.github.stpiwc.network.RoutingGraph;
import io.github.stpiwc.stp.StpParameters;
import io.github.stpiwc.trajectory.GpsFix;
import java.io.Serializable;
import java.util.Arrays;

/**
 * The road driven from the last match given out to the next: the shortest drive within the STP
 * bound of their two fixes, by the router that scored the transitions. One search per match given
 * out: keeping instead, during the Viterbi step, the drive to each state from its best state before
 * (one path for every improvement of a state's score) measured slower than this search. Its state
 * is the last match given out ({@link #lastMatch()}).
 */
final class RouteLegs {

    /**
     * A match given out, as the next route leg starts from it.
     *
     * @param segment  its segment's index
     * @param wayOrder its direction of travel
     * @param t        its position from the node entered, in [0, 1]
     * @param fix      the fix whose STP window bounds the drive on from it
     */
    record LastMatch(int segment, boolean wayOrder, double t, GpsFix fix) implements Serializable {
    }

    private final RoadRouter router;
    private final RoutingGraph graph;
    private final TpProbabilities probabilities;
    private final StpParameters stp;
    private LastMatch lastMatch;

    RouteLegs(RoadRouter router, TpProbabilities probabilities, StpParameters stp) {
        this.router = router;
        this.graph = router.graph();
        this.probabilities = probabilities;
        this.stp = stp;
    }

    /** The last match given out; null before the first. */
    LastMatch lastMatch() {
        return lastMatch;
    }

    /** Continues from the last match given out of a state. */
    void restore(LastMatch last) {
        lastMatch = last;
    }

    /**
     * The road from the last match given out to state s, which becomes the last match: a new part
     * of the route where the path starts, or where two consecutive decisions (which online decoding
     * may take from different best paths) are not joined within the bound.
     *
     * @param bounding  the fix whose STP window with the last match's bounds the drive to s
     * @param pathStart whether s starts a path of the Viterbi decoding
     */
    RouteLeg legTo(DirectedCandidate s, GpsFix bounding, boolean pathStart) {
        LastMatch from = lastMatch;
        lastMatch = new LastMatch(s.segment(), s.wayOrder(), s.t(), bounding);
        int own = RouteLeg.directed(s.segment(), s.wayOrder());
        if (pathStart || from == null) {
            return new RouteLeg(true, new int[] {own});
        }
        if (from.segment() == s.segment()) {
            // on along the same segment, or a U-turn inside it
            return new RouteLeg(false, from.wayOrder() == s.wayOrder() ? new int[0] : new int[] {own});
        }
        int[] path = pathBetween(from.segment(), from.wayOrder(), from.t(), from.fix(), s, bounding);
        if (path == null) {
            return new RouteLeg(true, new int[] {own});
        }
        int[] driven = Arrays.copyOf(path, path.length + 1);
        driven[path.length] = own;
        return new RouteLeg(false, driven);
    }

    /**
     * The directed segments entered on the shortest drive from a position on one segment to state
     * s on another, within the STP bound of their two fixes, s's own segment not included; null when
     * s is not reached within it.
     *
     * @param t        the position on the segment left, from the node entered, in [0, 1]
     * @param fromFix  the fix of that position
     * @param bounding the fix whose STP window with {@code fromFix}'s bounds the drive
     */
    int[] pathBetween(int segment, boolean wayOrder, double t, GpsFix fromFix, DirectedCandidate s, GpsFix bounding) {
        double toExit = (1 - t) * graph.segmentLengthM(segment);
        double straight = LocalFrame.distanceM(fromFix.latDeg(), fromFix.lonDeg(), bounding.latDeg(),
                bounding.lonDeg());
        int exit = wayOrder ? graph.segmentSecond(segment) : graph.segmentFirst(segment);
        double boundM = DrivingTransitions.reachableM(probabilities, stp, fromFix, bounding, straight);
        router.searchFrom(exit, segment, Math.max(0, boundM - toExit));
        return router.pathToEnter(s.entry(graph), s.segment());
    }
}
