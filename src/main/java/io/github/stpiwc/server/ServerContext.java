package io.github.stpiwc.server;

import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.osm.LoadedNetwork;
import io.github.stpiwc.tp.TpParameters;
import io.github.stpiwc.trajectory.TripOptions;
import java.util.Objects;

/**
 * What every endpoint of the server shares: the map, read once, and the defaults a request starts
 * from (the matching options of the command line, the limits of {@code serve}).
 *
 * @param map     the road network and its load report
 * @param options the matching parameters a request does not override
 * @param trips   how an uploaded trip file is read
 * @param limits  the server's address and limits
 */
public record ServerContext(LoadedNetwork map, MatchOptions options, TripOptions trips, ServeOptions limits) {

    public ServerContext {
        Objects.requireNonNull(map, "map");
        Objects.requireNonNull(options, "options");
        Objects.requireNonNull(trips, "trips");
        Objects.requireNonNull(limits, "limits");
    }

    /**
     * The options of a request that brings its whole trace at once (OSRM's match, Valhalla's
     * trace_attributes, the page): TP offline, the best path over the whole trace.
     */
    public MatchOptions wholeTrace() {
        return options.withTp(options.tp().withLag(TpParameters.FULL_LAG));
    }

    /** The road network. */
    public RoadNetwork network() {
        return map.network();
    }
}
