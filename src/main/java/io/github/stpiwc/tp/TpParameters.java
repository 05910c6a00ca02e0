package io.github.stpiwc.tp;

/**
 * The numbers of the topology-aware strategy TP. Defaults were chosen by measurement on the
 * development tracks (see README.md, "TP: topology beyond the thesis").
 *
 * @param lag               points a match waits for before it is decided: 0, 1 or 2 online;
 *                          {@link #FULL_LAG} for the offline best path over the whole trip
 * @param radiusM           candidates are the segments within this distance of a fix [m]
 * @param sigmaM            standard deviation of GPS error, the scale of the distance term [m]
 * @param headingWeight     weight κ of the heading term −κ·(1 − cos a), a the angle between the
 *                          heading and the candidate's direction of travel [1]
 * @param betaM             scale of the transition term −|route − straight| / β [m]
 * @param uTurnPenaltyM     extra route length charged for a U-turn in the middle of a segment [m]
 * @param maxGapS           a time gap longer than this restarts the path [s]
 * @param minMoveM          a fix closer than this to the last one that was used brings no new
 *                          observation: it takes that fix's match [m]
 */
public record TpParameters(int lag, double radiusM, double sigmaM, double headingWeight, double betaM,
                           double uTurnPenaltyM, double maxGapS, double minMoveM) {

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
        if (!(headingWeight >= 0) || !(uTurnPenaltyM >= 0) || !(maxGapS > 0) || !(minMoveM >= 0)) {
            throw new IllegalArgumentException("headingWeight, uTurnPenaltyM and minMoveM must be >= 0 and maxGapS > 0, got "
                    + headingWeight + ", " + uTurnPenaltyM + ", " + minMoveM + " and " + maxGapS);
        }
    }

    /** Online with a lag of 2 points, and the measured defaults. */
    public static TpParameters defaults() {
        return new TpParameters(2, 80, 8, 2, 5, 50, 60, 6);
    }

    /** The same with another lag. */
    public TpParameters withLag(int newLag) {
        return new TpParameters(newLag, radiusM, sigmaM, headingWeight, betaM, uTurnPenaltyM, maxGapS, minMoveM);
    }

    /** Whether matches wait for the whole trip. */
    public boolean offline() {
        return lag == FULL_LAG;
    }
}
