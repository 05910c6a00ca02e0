package io.github.stpiwc.eval;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The evaluation of several tracks: each track's rows and, per matcher, the pool of all tracks and
 * the median over tracks of the share on the true route.
 *
 * @param tracks the per-track reports, in the order evaluated
 */
public record DatasetReport(List<TrackReport> tracks) {

    public DatasetReport {
        tracks = List.copyOf(tracks);
    }

    /** The matchers evaluated, in report order. */
    public List<String> matchers() {
        List<String> out = new ArrayList<>();
        for (TrackReport t : tracks) {
            for (String m : t.scores().keySet()) {
                if (!out.contains(m)) {
                    out.add(m);
                }
            }
        }
        return out;
    }

    /** Per matcher, all tracks pooled: counts added, times merged. */
    public Map<String, VariantScore> pooled() {
        Map<String, VariantScore> out = new LinkedHashMap<>();
        for (String m : matchers()) {
            VariantScore pool = VariantScore.empty();
            for (TrackReport t : tracks) {
                VariantScore s = t.scores().get(m);
                if (s != null) {
                    pool = pool.plus(s);
                }
            }
            out.put(m, pool);
        }
        return out;
    }

    /** The median over tracks (with a judged point) of a matcher's goodness percentage [%]. */
    public double medianGoodnessPct(String matcher) {
        double[] values = tracks.stream().map(t -> t.scores().get(matcher))
                .filter(s -> s != null && s.judged() > 0).mapToDouble(VariantScore::goodnessPct).sorted().toArray();
        if (values.length == 0) {
            return Double.NaN;
        }
        int mid = values.length / 2;
        return values.length % 2 == 1 ? values[mid] : (values[mid - 1] + values[mid]) / 2;
    }

    /**
     * The median over tracks of a matcher's route mismatch fraction [%]; NaN when it has no route.
     */
    public double medianRouteMismatchPct(String matcher) {
        double[] values = tracks.stream().map(t -> t.scores().get(matcher))
                .filter(s -> s != null && s.trueRouteM() > 0).mapToDouble(VariantScore::routeMismatchPct).sorted()
                .toArray();
        if (values.length == 0) {
            return Double.NaN;
        }
        int mid = values.length / 2;
        return values.length % 2 == 1 ? values[mid] : (values[mid - 1] + values[mid]) / 2;
    }

    /** All judged points of all tracks. */
    public List<PointScore> points() {
        List<PointScore> out = new ArrayList<>();
        for (TrackReport t : tracks) {
            out.addAll(t.points());
        }
        return out;
    }

}
