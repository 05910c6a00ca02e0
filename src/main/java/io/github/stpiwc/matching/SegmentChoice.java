package io.github.stpiwc.matching;

import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.trajectory.GpsFix;

/** What any matcher says of one point: the segment it chose, and what choosing cost. */
public interface SegmentChoice {

    /** The point. */
    GpsFix fix();

    /** The chosen segment; {@code null} when the point was not matched. */
    RoadEdge segment();

    /** Time spent on the point [ns]. */
    long nanos();
}
