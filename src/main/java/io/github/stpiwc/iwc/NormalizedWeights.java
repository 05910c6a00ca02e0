package io.github.stpiwc.iwc;

/**
 * The normalized reciprocals d̄, ā, b̄ of one step (eq. 2-14..2-16): x̄_i = (1/x_i) / Σ_k (1/x_k),
 * each x_i first raised to at least ε (spec section 8); ā = b̄ = 1/k when the heading is undefined.
 */
final class NormalizedWeights {

    private final StepGeometry g;
    private final double epsD;
    private final double epsA;
    private final double sumD;
    private final double sumA;
    private final double sumB;

    NormalizedWeights(StepGeometry g, double epsD, double epsA) {
        this.g = g;
        this.epsD = epsD;
        this.epsA = epsA;
        int k = g.size();
        double sd = 0;
        double sa = 0;
        double sb = 0;
        for (int i = 0; i < k; i++) {
            sd += 1 / Math.max(g.distanceM(i), epsD);
            if (g.headingDefined()) {
                sa += 1 / Math.max(g.a(i), epsA);
                sb += 1 / Math.max(g.b(i), epsA);
            }
        }
        sumD = sd;
        sumA = sa;
        sumB = sb;
    }

    double d(int i) {
        return (1 / Math.max(g.distanceM(i), epsD)) / sumD;
    }

    double a(int i) {
        return g.headingDefined() ? (1 / Math.max(g.a(i), epsA)) / sumA : 1.0 / g.size();
    }

    double b(int i) {
        return g.headingDefined() ? (1 / Math.max(g.b(i), epsA)) / sumB : 1.0 / g.size();
    }

    /** w_i = w_d·d̄_i + (1 - w_d)·(ā_i + b̄_i), eq. 2-13. */
    double weight(int i, double wd) {
        return wd * d(i) + (1 - wd) * (a(i) + b(i));
    }
}
