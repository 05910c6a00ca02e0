package io.github.stpiwc.eval;

import java.util.List;
import java.util.Map;

/**
 * The evaluation of one track.
 *
 * @param track  the track's name
 * @param scores the table row of each matcher, keyed by variant code or {@code nearest}, in order
 * @param points every judged point of every matcher
 */
public record TrackReport(String track, Map<String, VariantScore> scores, List<PointScore> points) {
}
