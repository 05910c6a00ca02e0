package io.github.stpiwc.iwc;

/**
 * Classic STP-IWC (thesis section 3.2, Algorithm 3; section 2.4): the weight of eq. 2-13 with a
 * w_d per candidate, from weighted circles centred at O_i, the end of e_i that lies ahead in the
 * direction of travel (the crossroad the vehicle approaches; spec section 7); the maximum weight
 * wins.
 */
final class ClassicIwcScorer implements CandidateScorer {

    private final double epsD;
    private final double epsA;

    ClassicIwcScorer(double epsD, double epsA) {
        this.epsD = epsD;
        this.epsA = epsA;
    }

    @Override
    public Variant variant() {
        return Variant.IWC;
    }

    @Override
    public Choice choose(StepGeometry g) {
        NormalizedWeights n = new NormalizedWeights(g, epsD, epsA);
        int best = -1;
        double bestWeight = 0;
        double bestWd = 0;
        for (int i = 0; i < g.size(); i++) {
            int end = g.aheadEnd(i);
            double wd = WeightCircles.distanceWeight(g, g.endX(i, end), g.endY(i, end));
            double w = n.weight(i, wd);
            if (WeightCircles.beats(g, i, w, best, bestWeight, false)) {
                best = i;
                bestWeight = w;
                bestWd = wd;
            }
        }
        return new Choice(best, bestWeight, bestWd);
    }
}
