package io.github.stpiwc.iwc;

import java.util.Arrays;
import java.util.stream.IntStream;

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

    /** Above this many candidates, candidates are weighed best bound first (see {@link #choose}). */
    private static final int BOUND_FROM = 64;

    /**
     * {@inheritDoc}
     *
     * <p>Each candidate's w_d costs a pass over all window nodes, so a huge window (a fix that jumped
     * across the map) would cost candidates × nodes. As w_d lies in [0, 1], a weight is at most
     * max(d̄_i, ā_i + b̄_i): over {@value #BOUND_FROM} candidates they are weighed in decreasing order
     * of that bound, and the rest skipped once the bound falls strictly below the best weight, which
     * leaves the choice, ties included, exactly as if all were weighed.
     */
    @Override
    public Choice choose(StepGeometry g) {
        NormalizedWeights n = new NormalizedWeights(g, epsD, epsA);
        int k = g.size();
        // candidates that approach the same crossroad share its circles: w_d once per centre node
        double[] wdOfNode = new double[g.nodeCount()];
        Arrays.fill(wdOfNode, Double.NaN);
        int[] order = new int[k];
        double[] bound = new double[k];
        for (int i = 0; i < k; i++) {
            order[i] = i;
            bound[i] = Math.max(n.d(i), n.a(i) + n.b(i));
        }
        if (k > BOUND_FROM) {
            order = IntStream.range(0, k).boxed()
                    .sorted((a, b) -> Double.compare(bound[b], bound[a]))
                    .mapToInt(Integer::intValue).toArray();
        }
        int best = -1;
        double bestWeight = 0;
        double bestWd = 0;
        for (int i : order) {
            if (k > BOUND_FROM && best >= 0 && bound[i] < bestWeight) {
                break;
            }
            int end = g.aheadEnd(i);
            int centre = g.endNode(i, end);
            double wd = wdOfNode[centre];
            if (Double.isNaN(wd)) {
                wd = WeightCircles.distanceWeight(g, g.endX(i, end), g.endY(i, end));
                wdOfNode[centre] = wd;
            }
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
