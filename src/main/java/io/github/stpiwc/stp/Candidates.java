package io.github.stpiwc.stp;

import io.github.stpiwc.network.RoadEdge;
import java.util.List;

/**
 * The candidate segments of one window (spec section 5).
 *
 * @param window   the window they were collected in, after any growth
 * @param segments the candidates, in no particular order; empty when none was found
 */
public record Candidates(StpWindow window, List<RoadEdge> segments) {

    public boolean isEmpty() {
        return segments.isEmpty();
    }

    public int size() {
        return segments.size();
    }
}
