package io.github.stpiwc.matching;

import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.iwc.Variant;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.trajectory.GpsFix;
import io.github.stpiwc.tp.TopologyMatcher;
import io.github.stpiwc.trajectory.Trajectory;
import java.util.ArrayList;
import java.util.Collection;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;

/** The batch run: the online loop over a whole trip, all asked variants in one pass. */
public final class TripMatcher {

    private final RoadNetwork network;
    private final MatchOptions options;

    public TripMatcher(RoadNetwork network, MatchOptions options) {
        this.network = network;
        this.options = options;
    }

    /**
     * Matches the trip with every variant asked, all in one pass over the fixes: the thesis variants
     * points 2 .. n-1, TP every point. Results in variant order.
     */
    public Map<Variant, MatchResult> match(Trajectory trip, Collection<Variant> variants) {
        List<Variant> thesis = new ArrayList<>();
        for (Variant v : variants) {
            if (v.isThesisVariant()) {
                thesis.add(v);
            }
        }
        OnlineMatcher m = thesis.isEmpty() ? null : new OnlineMatcher(network, options, thesis);
        TopologyMatcher tp = variants.contains(Variant.TP)
                ? new TopologyMatcher(network, options.tp(), options.stp()) : null;
        List<List<MatchedPoint>> perVariant = new ArrayList<>();
        for (int i = 0; i < thesis.size(); i++) {
            perVariant.add(new ArrayList<>(trip.size()));
        }
        List<MatchedPoint> tpPoints = new ArrayList<>(trip.size());
        for (GpsFix fix : trip.fixes()) {
            if (m != null) {
                List<MatchedPoint> step = m.update(fix);
                for (int i = 0; i < step.size(); i++) {
                    perVariant.get(i).add(step.get(i));
                }
            }
            if (tp != null) {
                tpPoints.addAll(tp.update(fix));
            }
        }
        Map<Variant, MatchResult> out = new EnumMap<>(Variant.class);
        for (int i = 0; i < thesis.size(); i++) {
            out.put(thesis.get(i), new MatchResult(thesis.get(i), perVariant.get(i), 0));
        }
        if (tp != null) {
            tpPoints.addAll(tp.finish());
            out.put(Variant.TP, new MatchResult(Variant.TP, tpPoints, tp.restarts()));
        }
        return out;
    }
}
