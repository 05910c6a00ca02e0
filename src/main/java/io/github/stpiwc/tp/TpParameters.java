package io.github.stpiwc.tp;

import java.io.Serializable;

/**
 * The numbers of the topology-aware strategy TP. Defaults were chosen by measurement on the
 * development tracks (see docs/ACCURACY.md, "TP: topology beyond the thesis").
 *
 * @param lag               points a match waits for before it is decided: 0, 1 or 2 online;
 *                          {@link #FULL_LAG} for the offline best path over the whole trip
 * @param radiusM           candidates are the segments within this distance of a fix [m]
 * @param sigmaM            standard deviation of GPS error, the scale of the distance term [m]
 * @param headingWeight     weight κ of the heading term −κ·(1 − cos a), a the angle between the
 *                          heading and the candidate's direction of travel [1]
 * @param betaM             scale of the transition term −|route − straight| / β, whatever the time
 *                          gap of the fixes (a β growing with the gap was measured worse) [m]
 * @param uTurnPenaltyM     extra route length charged for a U-turn in the middle of a segment [m]
 * @param maxSpeedMps       the fastest a vehicle drives: in a time gap Δt it drives at most
 *                          v·Δt, which bounds the driving distance between the candidates of two
 *                          fixes, with the STP window and the detour factor [m/s]
 * @param detourFactor      a route between two fixes is at most this many times their straight
 *                          distance (on top of the STP window's bound), so a long stop does not
 *                          open the whole map [1]
 * @param minMoveM          a fix closer than this to the last one that was used brings no new
 *                          observation: it takes that fix's match [m]
 * @param nodeUTurnM        extra route length charged for a U-turn at a node: leaving it by the
 *                          segment the drive came in on [m]
 * @param backStepM         a step back along a segment in its direction of travel up to this is GPS
 *                          noise, priced as its length; a longer one is driven: round a loop back
 *                          onto the segment, or on a two-way segment by two U-turns inside it, and
 *                          on a oneway with no loop back not at all [m]
 * @param sparseSigmaM      σ of the distance term for a fix that came {@code sparseGapS} or more after
 *                          the fix used before it: sampled that far apart, each fix's error is its
 *                          own, where at 1 Hz consecutive errors go together [m]
 * @param sparseGapS        the time gap from which a fix takes {@code sparseSigmaM} [s]
 * @param turnCostM         F of the cost of a turn by δ at a junction, F·(e^(−(π − δ)/(π/4)) − e^(−4))
 *                          of route ({@link TpProbabilities#turnCostM}; Valhalla's map matching prices
 *                          turns so, its F the turn penalty factor, 200 for cars); 0: turns cost nothing
 *                          and the search settles nodes, which is faster [m]
 * @param maxWaitS          online, the longest a fix waits for its lag to fill: while the vehicle stands
 *                          its fixes follow the last one used and bring no observation, so that one is
 *                          decided on what has arrived this long after it, and the fixes that follow it
 *                          are given out as they come; infinite: it waits until the vehicle moves [s]
 */
public record TpParameters(int lag, double radiusM, double sigmaM, double headingWeight, double betaM,
                           double uTurnPenaltyM, double maxSpeedMps, double detourFactor,
                           double minMoveM, double nodeUTurnM, double backStepM, double sparseSigmaM,
                           double sparseGapS, double turnCostM, double maxWaitS) implements Serializable {

    /** The lag of offline matching: the best path over the whole trip. */
    public static final int FULL_LAG = Integer.MAX_VALUE;

    /** The longest lag of online matching [points]. */
    public static final int MAX_ONLINE_LAG = 2;

    public TpParameters {
        if (lag < 0 || (lag > MAX_ONLINE_LAG && lag != FULL_LAG)) {
            throw new IllegalArgumentException("lag must be 0, 1, 2 or FULL_LAG (offline), got " + lag);
        }
        if (!(radiusM > 0) || !(sigmaM > 0) || !(betaM > 0)) {
            throw new IllegalArgumentException("radiusM, sigmaM and betaM must be > 0, got " + radiusM + ", " + sigmaM + " and " + betaM);
        }
        if (!(headingWeight >= 0) || !(uTurnPenaltyM >= 0) || !(minMoveM >= 0)) {
            throw new IllegalArgumentException("headingWeight, uTurnPenaltyM and minMoveM must be >= 0, got "
                    + headingWeight + ", " + uTurnPenaltyM + " and " + minMoveM);
        }
        if (!(nodeUTurnM >= 0) || !(backStepM >= 0) || !(sparseSigmaM > 0) || !(sparseGapS > 0)) {
            throw new IllegalArgumentException("nodeUTurnM and backStepM must be >= 0, sparseSigmaM and sparseGapS > 0, "
                    + "got " + nodeUTurnM + ", " + backStepM + ", " + sparseSigmaM + " and " + sparseGapS);
        }
        if (!(turnCostM >= 0) || Double.isInfinite(turnCostM) || !(maxWaitS > 0)) {
            throw new IllegalArgumentException("turnCostM must be >= 0 and finite, maxWaitS > 0, got " + turnCostM
                    + " and " + maxWaitS);
        }
        if (!(maxSpeedMps > 0) || Double.isInfinite(maxSpeedMps) || !(detourFactor >= 1) || Double.isInfinite(detourFactor)) {
            throw new IllegalArgumentException("maxSpeedMps must be > 0 and detourFactor >= 1, both finite, got "
                    + maxSpeedMps + " and " + detourFactor);
        }
    }

    /** Online with a lag of 2 points, and the measured defaults. */
    public static TpParameters defaults() {
        return new TpParameters(2, 80, 8, 2, 5, 50, 40, 3, 6, 10, 15, 6, 30, 0, 600);
    }

    /** The same with another lag. */
    public TpParameters withLag(int newLag) {
        return new TpParameters(newLag, radiusM, sigmaM, headingWeight, betaM, uTurnPenaltyM, maxSpeedMps,
                detourFactor, minMoveM, nodeUTurnM, backStepM, sparseSigmaM, sparseGapS, turnCostM, maxWaitS);
    }

    /** The same with another speed bound [m/s] and detour factor [1]. */
    public TpParameters withReach(double newMaxSpeedMps, double newDetourFactor) {
        return new TpParameters(lag, radiusM, sigmaM, headingWeight, betaM, uTurnPenaltyM, newMaxSpeedMps,
                newDetourFactor, minMoveM, nodeUTurnM, backStepM, sparseSigmaM, sparseGapS, turnCostM, maxWaitS);
    }

    /** The same with another turn model: U-turns at a node and inside a segment [m], and the back-step tolerance [m]. */
    public TpParameters withTurns(double newNodeUTurnM, double newUTurnPenaltyM, double newBackStepM) {
        return new TpParameters(lag, radiusM, sigmaM, headingWeight, betaM, newUTurnPenaltyM, maxSpeedMps,
                detourFactor, minMoveM, newNodeUTurnM, newBackStepM, sparseSigmaM, sparseGapS, turnCostM, maxWaitS);
    }

    /** The same with another F of the turn cost at a junction [m]. */
    public TpParameters withTurnCost(double newTurnCostM) {
        return new TpParameters(lag, radiusM, sigmaM, headingWeight, betaM, uTurnPenaltyM, maxSpeedMps,
                detourFactor, minMoveM, nodeUTurnM, backStepM, sparseSigmaM, sparseGapS, newTurnCostM, maxWaitS);
    }

    /** The same with another GPS error σ [m] and candidate radius [m]. */
    public TpParameters withGps(double newSigmaM, double newRadiusM) {
        return new TpParameters(lag, newRadiusM, newSigmaM, headingWeight, betaM, uTurnPenaltyM, maxSpeedMps,
                detourFactor, minMoveM, nodeUTurnM, backStepM, sparseSigmaM, sparseGapS, turnCostM, maxWaitS);
    }

    /** The same with another least move: a fix closer than this to the last one used takes its match [m]. */
    public TpParameters withMinMove(double newMinMoveM) {
        return new TpParameters(lag, radiusM, sigmaM, headingWeight, betaM, uTurnPenaltyM, maxSpeedMps,
                detourFactor, newMinMoveM, nodeUTurnM, backStepM, sparseSigmaM, sparseGapS, turnCostM, maxWaitS);
    }

    /** The same with another longest wait online [s]. */
    public TpParameters withMaxWait(double newMaxWaitS) {
        return new TpParameters(lag, radiusM, sigmaM, headingWeight, betaM, uTurnPenaltyM, maxSpeedMps,
                detourFactor, minMoveM, nodeUTurnM, backStepM, sparseSigmaM, sparseGapS, turnCostM, newMaxWaitS);
    }

    /** Whether matches wait for the whole trip. */
    public boolean offline() {
        return lag == FULL_LAG;
    }
}
