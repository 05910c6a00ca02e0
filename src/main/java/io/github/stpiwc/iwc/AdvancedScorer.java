package io.github.stpiwc.iwc;

/**
 * Advanced IWC (thesis section 3.3.3, Algorithm 6): the weight of eq. 2-13,
 * w_i = w_d·d̄_i + w_a·(ā_i + b̄_i), with one w_d for all candidates from the weighted circles
 * centred at the window node nearest to P (spec section 7); the maximum weight wins.
 */
final class AdvancedScorer implements CandidateScorer {

    private final double epsD;
    private final double epsA;

    AdvancedScorer(double epsD, double epsA) {
        this.epsD = epsD;
        this.epsA = epsA;
    }

    @Override
    public Variant variant() {
        return Variant.AV;
    }

    @Override
    public Choice choose(StepGeometry g) {
        int o = WeightCircles.nearestNode(g);
        double wd = WeightCircles.distanceWeight(g, g.nodeX(o), g.nodeY(o));
        NormalizedWeights n = new NormalizedWeights(g, epsD, epsA);
        int best = -1;
        double bestWeight = 0;
        for (int i = 0; i < g.size(); i++) {
            double w = n.weight(i, wd);
            if (WeightCircles.beats(g, i, w, best, bestWeight, false)) {
                best = i;
                bestWeight = w;
            }
        }
        return new Choice(best, bestWeight, wd);
    }
}
