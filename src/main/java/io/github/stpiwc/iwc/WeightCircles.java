package io.github.stpiwc.iwc;

/** The maths the variants share: the weighted circles (section 2.3) and eq. 2-14..2-16. */
final class WeightCircles {

    private WeightCircles() {
    }

    /**
     * w_d of the weighted circles centred at O (thesis section 2.3, rules 1-3; spec section 7): the
     * radii are the distances from O to every window node and R_MAX the largest; if |OP| >= R_MAX,
     * w_d = 1; otherwise w_d = |OP| / R with R the smallest radius that is >= |OP| and > 0.
     */
    static double distanceWeight(StepGeometry g, double ox, double oy) {
        // squared distances compare as the distances do: one square root at the end
        double op2 = sq(g.px() - ox) + sq(g.py() - oy);
        double rMax2 = 0;
        double r2 = Double.POSITIVE_INFINITY;
        for (int n = 0; n < g.nodeCount(); n++) {
            double radius2 = sq(g.nodeX(n) - ox) + sq(g.nodeY(n) - oy);
            if (radius2 > rMax2) {
                rMax2 = radius2;
            }
            if (radius2 >= op2 && radius2 > 0 && radius2 < r2) {
                r2 = radius2;
            }
        }
        return op2 >= rMax2 ? 1.0 : Math.sqrt(op2 / r2);
    }

    private static double sq(double v) {
        return v * v;
    }

    /** O of GV and AV: the window node nearest to P (its index among the window nodes). */
    static int nearestNode(StepGeometry g) {
        int best = 0;
        double bestD = Double.POSITIVE_INFINITY;
        for (int n = 0; n < g.nodeCount(); n++) {
            double d = sq(g.nodeX(n) - g.px()) + sq(g.nodeY(n) - g.py());
            if (d < bestD) {
                bestD = d;
                best = n;
            }
        }
        return best;
    }

    /** Whether candidate i with score s beats the best so far (index best, score bestScore). */
    static boolean beats(StepGeometry g, int i, double s, int best, double bestScore, boolean lowerWins) {
        if (best < 0) {
            return true;
        }
        if (s == bestScore) {
            return g.candidate(i).compareTieOrder(g.candidate(best)) < 0;
        }
        return lowerWins ? s < bestScore : s > bestScore;
    }

    /** a_i, or 0 when the heading is undefined (S0, GV: the a term is dropped). */
    static double aOrZero(StepGeometry g, int i) {
        return g.headingDefined() ? g.a(i) : 0;
    }

    /** b_i, or 0 when the heading is undefined (GV: the b term is dropped). */
    static double bOrZero(StepGeometry g, int i) {
        return g.headingDefined() ? g.b(i) : 0;
    }
}
