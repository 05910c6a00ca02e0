package io.github.stpiwc.tp;

import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNode;

/**
 * A state of TP's model: travel on {@code edge} in way order or against it, at fraction {@code t}
 * of the segment from the node entered.
 *
 * @param edge       the segment
 * @param wayOrder   whether it is travelled from its first node to its second
 * @param t          position of the fix's projection from the node entered, in [0, 1]
 * @param distanceM  d, the distance from the fix to the segment [m]
 * @param emission   the distance and heading terms of the fix for this state [log-likelihood]
 * @param frame      the local frame of the fix the state was found for
 * @param headingRad the heading of that fix [rad]; NaN when undefined
 */
record DirectedCandidate(RoadEdge edge, boolean wayOrder, double t, double distanceM, double emission,
                         LocalFrame frame, double headingRad) {

    /** The node entered. */
    RoadNode entry() {
        return wayOrder ? edge.first() : edge.second();
    }

    /** The node left. */
    RoadNode exit() {
        return wayOrder ? edge.second() : edge.first();
    }

    /** Way-order position on the segment, from 0 at its first node to 1 at its second. */
    double position() {
        return wayOrder ? t : 1 - t;
    }
}
