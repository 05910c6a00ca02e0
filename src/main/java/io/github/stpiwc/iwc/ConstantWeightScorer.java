package io.github.stpiwc.iwc;

/**
 * IWC with constant weights (thesis section 3.3.1, Algorithm 4): cost_i = W_d·d_i + W_a·a_i with
 * fixed W_d and W_a = 1 - W_d, d in metres and a in radians; the minimum cost wins (spec section 8:
 * Algorithm 4's "maximum" would reward the farthest road).
 */
final class ConstantWeightScorer implements CandidateScorer {

    private final double wd;

    ConstantWeightScorer(double wd) {
        this.wd = wd;
    }

    @Override
    public Variant variant() {
        return Variant.S0;
    }

    @Override
    public Choice choose(StepGeometry g) {
        int best = -1;
        double bestCost = 0;
        for (int i = 0; i < g.size(); i++) {
            double cost = wd * g.distanceM(i) + (1 - wd) * WeightCircles.aOrZero(g, i);
            if (WeightCircles.beats(g, i, cost, best, bestCost, true)) {
                best = i;
                bestCost = cost;
            }
        }
        return new Choice(best, bestCost, wd);
    }
}
