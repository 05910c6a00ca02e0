package io.github.stpiwc.tp;

/**
 * The maths of TP's hidden Markov model, as log-likelihoods, apart from its bookkeeping (as
 * GraphHopper keeps its HMM probabilities in one small class). The IWC terms of the thesis
 * (distance d and angle a, section 2.3) become the emission; Newson and Krumm's comparison of the
 * driven and the straight distance becomes the transition.
 */
public final class TpProbabilities {

    /** A fix that moved less than this from the previous one gives its heading proportionally less weight [m]. */
    public static final double HEADING_FULL_WEIGHT_M = 5;

    /** e^(−4): the turn cost's exponential straight on. */
    private static final double STRAIGHT_ON = Math.exp(-4);

    private final double sigmaM;
    private final double sparseSigmaM;
    private final double sparseGapS;
    private final double headingWeight;
    private final double betaM;
    private final double radiusM;
    private final double maxSpeedMps;
    private final double detourFactor;

    public TpProbabilities(TpParameters p) {
        this.sigmaM = p.sigmaM();
        this.sparseSigmaM = p.sparseSigmaM();
        this.sparseGapS = p.sparseGapS();
        this.headingWeight = p.headingWeight();
        this.betaM = p.betaM();
        this.radiusM = p.radiusM();
        this.maxSpeedMps = p.maxSpeedMps();
        this.detourFactor = p.detourFactor();
    }

    /** The distance term −½(d/σ)² of a candidate d metres from its fix [log-likelihood]. */
    public double distanceTerm(double distanceM) {
        return distanceTerm(distanceM, Double.NaN);
    }

    /**
     * The distance term of a candidate d metres from a fix that came Δt after the fix before it:
     * −½(d/σ)² with σ the sparse σ from the sparse gap on (fixes that far apart in time have
     * errors of their own, each a full observation; at 1 Hz consecutive errors go together, which
     * the larger σ allows for), else σ [log-likelihood].
     *
     * @param gapS Δt [s]; NaN when unknown
     */
    public double distanceTerm(double distanceM, double gapS) {
        double s = gapS >= sparseGapS ? sparseSigmaM : sigmaM;
        return -0.5 * (distanceM / s) * (distanceM / s);
    }

    /**
     * The weight κ of the heading term for a fix that moved {@code movedM} from the previous one:
     * the full κ from {@value #HEADING_FULL_WEIGHT_M} m on, proportionally less below (a short move
     * says little of the direction), 0 while the heading is undefined [1].
     */
    public double headingWeight(double headingRad, double movedM) {
        return Double.isNaN(headingRad) ? 0 : headingWeight * Math.min(1, movedM / HEADING_FULL_WEIGHT_M);
    }

    /**
     * The heading term −κ·(1 − cos a), a the angle between the heading and the candidate's
     * direction of travel [log-likelihood]: 0 along the heading, −2κ against it.
     */
    public static double headingTerm(double kappa, double cosA) {
        return -kappa * (1 - cosA);
    }

    /**
     * The transition term −|route − straight| / β: the driving distance between two candidates
     * against the straight distance between their fixes [log-likelihood]. β does not grow with the
     * time gap: a β growing as 0.1-5 m per second of gap was measured worse at every sampling rate.
     */
    public double transitionTerm(double routeM, double straightM) {
        return -Math.abs(routeM - straightM) / betaM;
    }

    /**
     * The farthest driving distance between candidates of two fixes Δt apart: the vehicle's own path
     * is bounded by the STP ellipse's major axis 2L, or, when that is more, by what it can drive in
     * the gap, v·Δt, but no more than the detour factor k times the straight distance s of the fixes;
     * each candidate lies up to the candidate radius r off its fix:
     * 2r + max(2L, min(v·Δt, k·s)) [m].
     *
     * @param semiMajorM L of the STP window of the two fixes [m]
     * @param gapS       the time gap Δt of the fixes [s]; 0 when unknown
     * @param straightM  the straight distance s between the fixes [m]
     */
    public double reachableM(double semiMajorM, double gapS, double straightM) {
        double driven = gapS > 0 ? Math.min(maxSpeedMps * gapS, detourFactor * straightM) : 0;
        return 2 * radiusM + Math.max(2 * semiMajorM, driven);
    }

    /**
     * The cost of turning by δ at a junction: F·(e^(−(π − δ)/(π/4)) − e^(−4)) of route, Valhalla's
     * map-matching turn cost less its value straight on, so that going straight through a junction
     * costs nothing: 0 straight on, 0.03·F at 45°, 0.12·F at a right angle, 0.98·F back the way it came [m].
     *
     * @param factorM F [m]
     * @param turnRad δ, the angle turned by from straight on [rad, 0 .. π]
     */
    public static double turnCostM(double factorM, double turnRad) {
        return factorM * (Math.exp(-(Math.PI - turnRad) / (Math.PI / 4)) - STRAIGHT_ON);
    }
}
