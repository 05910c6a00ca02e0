package io.github.stpiwc.report;

import io.github.stpiwc.eval.GroundTruth;
import io.github.stpiwc.eval.PointScore;
import io.github.stpiwc.eval.Score;
import io.github.stpiwc.eval.TrackReport;
import java.util.HashMap;
import java.util.Map;
import java.util.Objects;

/**
 * A trip's evaluation against its true route, as the report draws it.
 *
 * @param truth  the true route (drawn as its own layer)
 * @param report the evaluation: the table rows and the score of every judged point
 */
public record Evaluation(GroundTruth truth, TrackReport report) {

    public Evaluation {
        Objects.requireNonNull(truth, "truth");
        Objects.requireNonNull(report, "report");
    }

    /**
     * The score of each judged point of one matcher, keyed by the fix's index in the trip; points
     * not judged (farther than 50 m from the true route) are absent.
     */
    public Map<Integer, Score> scoresOf(String matcher) {
        Map<Integer, Score> out = new HashMap<>();
        for (PointScore p : report.points()) {
            if (p.matcher().equals(matcher)) {
                out.put(p.fix().index(), p.score());
            }
        }
        return out;
    }
}
