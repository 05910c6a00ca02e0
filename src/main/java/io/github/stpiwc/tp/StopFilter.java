package io.github.stpiwc.tp;

import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.trajectory.GpsFix;

/**
 * TP's filter of fixes that bring no new observation (Newson and Krumm: the GPS error of a vehicle
 * standing still is not independent from fix to fix): a fix that stays within the minimum move of
 * the last fix used follows it and shares its match, however long it came after it.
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
     * Whether a follower takes the next fix's segment rather than its leader's: when it lies nearer
     * to it (it stayed near its leader but may have crossed a node on the way on).
     *
     * @param next the segment decided for the next fix used; null when none is known
     */
    static boolean takesNext(GpsFix fix, RoadEdge own, RoadEdge next) {
        if (next == null || next == own) {
            return false;
        }
        LocalFrame f = LocalFrame.at(fix.latDeg(), fix.lonDeg());
        double dOwn = RoadNetwork.distanceM(f, fix.latDeg(), fix.lonDeg(), own);
        double dNext = RoadNetwork.distanceM(f, fix.latDeg(), fix.lonDeg(), next);
        return dNext < dOwn;
    }
}
