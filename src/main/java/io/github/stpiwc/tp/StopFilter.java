package io.github.stpiwc.tp;

import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.trajectory.GpsFix;

/**
 * TP's filter of fixes that bring no new observation (Newson and Krumm: the GPS error of a vehicle
 * standing still is not independent from fix to fix): a fix that stays within the minimum move of
 * the last fix used follows it, however long it came after it, and takes its segment or one nearer
 * it on the drive on ({@link #nearest}).
 */
final class StopFilter {

    private final double minMoveM;

    StopFilter(TpParameters p) {
        this.minMoveM = p.minMoveM();
    }

    /** Whether {@code fix} stayed near {@code leader}, the last fix used: then it follows it. */
    boolean follows(GpsFix leader, GpsFix fix) {
        return LocalFrame.distanceM(leader.latDeg(), leader.lonDeg(), fix.latDeg(), fix.lonDeg()) < minMoveM;
    }

    /**
     * Which of the segments a follower may lie on it takes: the nearest to its fix, the first of
     * those equally near (the leader's comes first, so a follower stays on it unless another lies
     * nearer: it stayed near its leader but may have crossed a node on the way on).
     *
     * @param way the leader's segment, those driven through to the next fix's, and the next fix's
     * @return the index in {@code way}
     */
    static int nearest(GpsFix fix, RoadEdge[] way) {
        LocalFrame f = LocalFrame.at(fix.latDeg(), fix.lonDeg());
        int best = 0;
        double bestM = RoadNetwork.distanceM(f, fix.latDeg(), fix.lonDeg(), way[0]);
        for (int i = 1; i < way.length; i++) {
            double d = RoadNetwork.distanceM(f, fix.latDeg(), fix.lonDeg(), way[i]);
            if (d < bestM) {
                best = i;
                bestM = d;
            }
        }
        return best;
    }
}
