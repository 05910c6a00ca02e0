package io.github.stpiwc.api;

import io.github.stpiwc.iwc.Variant;
import io.github.stpiwc.matching.MatchResult;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.matching.TripMatcher;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.osm.LoadedNetwork;
import io.github.stpiwc.osm.OsmReader;
import io.github.stpiwc.osm.RoadProfile;
import io.github.stpiwc.trajectory.Trajectory;
import io.github.stpiwc.trajectory.TripOptions;
import io.github.stpiwc.trajectory.TripReader;
import java.io.InputStream;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

/** The library's way in (interim). */
public final class MapMatching {

    private MapMatching() {
    }

    public static LoadedNetwork loadNetwork(Path file, RoadProfile profile) {
        return new OsmReader(profile).load(file);
    }

    public static LoadedNetwork loadNetwork(InputStream in, String name, RoadProfile profile) {
        return new OsmReader(profile).load(in, name);
    }

    public static Trajectory readTrip(Path file, TripOptions options) {
        return new TripReader(options).read(file);
    }

    public static MatchResult match(RoadNetwork network, Trajectory trip, Strategy strategy, MatchOptions options) {
        Variant v = Variant.ofCode(strategy.code());
        Map<Variant, MatchResult> r = new TripMatcher(network, options).match(trip, List.of(v));
        return r.get(v);
    }
}
