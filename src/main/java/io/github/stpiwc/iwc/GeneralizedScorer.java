package io.github.stpiwc.iwc;

/**
 * Generalized IWC (thesis section 3.3.2, Algorithm 5): cost_i = w_d·d_i + w_a·(a_i + b_i), with
 * w_d from the weighted circles centred at the window node nearest to P (spec section 7) and
 * w_a = 1 - w_d; raw d [m] and angles [rad], so distance dominates; the minimum cost wins.
 */
final class GeneralizedScorer implements CandidateScorer {

    @Override
    public Variant variant() {
        return Variant.GV;
    }

    @Override
    public Choice choose(StepGeometry g) {
        int o = WeightCircles.nearestNode(g);
        double wd = WeightCircles.distanceWeight(g, g.nodeX(o), g.nodeY(o));
        int best = -1;
        double bestCost = 0;
        for (int i = 0; i < g.size(); i++) {
            double cost = wd * g.distanceM(i) + (1 - wd) * (WeightCircles.aOrZero(g, i) + WeightCircles.bOrZero(g, i));
            if (WeightCircles.beats(g, i, cost, best, bestCost, true)) {
                best = i;
                bestCost = cost;
            }
        }
        return new Choice(best, bestCost, wd);
    }
}
