package io.github.stpiwc.matching;

import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.trajectory.GpsFix;
import io.github.stpiwc.trajectory.Trajectory;
import java.util.ArrayList;
import java.util.List;

/**
 * The simplest matcher, point-to-curve (thesis section 1.3): each point snapped to the nearest
 * segment, with no STP window and no memory. A reference that shows what each variant adds.
 */
public final class NearestRoadMatcher {

    /** The first search radius; it doubles until a segment is found [m]. */
    private static final double FIRST_RADIUS_M = 25;

    private final RoadNetwork network;

    public NearestRoadMatcher(RoadNetwork network) {
        this.network = network;
    }

    /**
     * The nearest segment of every point from index {@code from} on.
     *
     * @return one snap per point, in trip order
     */
    public List<Snap> match(Trajectory trip, int from) {
        List<Snap> out = new ArrayList<>(trip.size());
        for (int i = from; i < trip.size(); i++) {
            GpsFix fix = trip.fixes().get(i);
            long t0 = System.nanoTime();
            RoadEdge e = network.nearestSegment(fix.latDeg(), fix.lonDeg(), FIRST_RADIUS_M);
            out.add(new Snap(fix, e, System.nanoTime() - t0));
        }
        return out;
    }

    /**
     * One snapped point.
     *
     * @param fix     the point
     * @param segment the nearest segment
     * @param nanos   time it took [ns]
     */
    public record Snap(GpsFix fix, RoadEdge segment, long nanos) implements SegmentChoice {
    }
}
