package io.github.stpiwc.eval;

import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.trajectory.GpsFix;

/**
 * The score of one judged point for one matcher, so that a bad case can be found and opened.
 *
 * @param track   the track's name
 * @param matcher the variant code or {@code nearest}
 * @param fix     the point
 * @param segment the chosen segment, {@code null} when unmatched
 * @param score   2, 1 or -1
 */
public record PointScore(String track, String matcher, GpsFix fix, RoadEdge segment, Score score) {
}
