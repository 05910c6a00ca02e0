package io.github.stpiwc.matching;

import io.github.stpiwc.iwc.Variant;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.trajectory.GpsFix;
import io.github.stpiwc.trajectory.Trajectory;
import java.util.ArrayList;
import java.util.Collection;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;

/** The batch run: the {@link OnlineMatcher} loop over a whole trip, all asked variants in one pass. */
public final class TripMatcher {

    private final RoadNetwork network;
    private final MatchOptions options;

    public TripMatcher(RoadNetwork network, MatchOptions options) {
        this.network = network;
        this.options = options;
    }

    /** Matches points 2 .. n-1 of the trip with every variant asked; results in the order asked. */
    public Map<Variant, MatchResult> match(Trajectory trip, Collection<Variant> variants) {
        OnlineMatcher m = new OnlineMatcher(network, options, variants);
        List<List<MatchedPoint>> perVariant = new ArrayList<>();
        for (int i = 0; i < variants.size(); i++) {
            perVariant.add(new ArrayList<>(trip.size()));
        }
        for (GpsFix fix : trip.fixes()) {
            List<MatchedPoint> step = m.update(fix);
            for (int i = 0; i < step.size(); i++) {
                perVariant.get(i).add(step.get(i));
            }
        }
        Map<Variant, MatchResult> out = new EnumMap<>(Variant.class);
        int i = 0;
        for (Variant v : variants) {
            out.put(v, new MatchResult(v, perVariant.get(i++)));
        }
        return out;
    }
}
