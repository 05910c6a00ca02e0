package io.github.stpiwc;

import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.network.Oneway;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.network.RoadNetworkBuilder;
import io.github.stpiwc.trajectory.GpsFix;
import java.time.Instant;

/** Hand-made test geometry in metres east (x) and north (y) of a point near Milan. */
public final class Plane {

    public static final LocalFrame BASE = LocalFrame.at(45.0, 9.0);
    public static final Instant T0 = Instant.parse("2024-05-01T10:00:00Z");

    private final RoadNetworkBuilder builder = new RoadNetworkBuilder();

    /** A fix at (x, y) metres, t seconds after T0. */
    public static GpsFix fix(int index, double tS, double xM, double yM, double speedMps) {
        return new GpsFix(index, T0.plusNanos(Math.round(tS * 1e9)), BASE.lat(yM), BASE.lon(xM), speedMps, 0);
    }

    /** Adds a node at (x, y) metres. */
    public Plane node(long id, double xM, double yM) {
        builder.node(id, BASE.lat(yM), BASE.lon(xM));
        return this;
    }

    /** Adds a way through the given nodes. */
    public Plane way(long wayId, Oneway oneway, long... nodes) {
        builder.way(wayId, "residential", "", oneway, nodes);
        return this;
    }

    public RoadNetwork network() {
        return builder.build("car");
    }
}
