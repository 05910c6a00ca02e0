package io.github.stpiwc.iwc;

import io.github.stpiwc.matching.Strategy;

/**
 * The four IWC variants of the thesis (sections 3.2 and 3.3), which score each point alone among
 * the candidates of its STP window.
 */
public enum Variant {
    /** IWC with constant weights, thesis section 3.3.1, Algorithm 4. */
    S0(Strategy.S0),
    /** Generalized IWC, thesis section 3.3.2, Algorithm 5. */
    GV(Strategy.GV),
    /** Advanced IWC, thesis section 3.3.3, Algorithm 6. */
    AV(Strategy.AV),
    /** Classic STP-IWC, thesis section 3.2, Algorithm 3. */
    IWC(Strategy.IWC);

    private final Strategy strategy;

    Variant(Strategy strategy) {
        this.strategy = strategy;
    }

    /** The strategy this variant is. */
    public Strategy strategy() {
        return strategy;
    }

    /** The code in file names and tables: S0, GV, AV or iwc. */
    public String code() {
        return strategy.code();
    }

    /** Whether the variant's score is a cost (lower wins) rather than a weight (higher wins). */
    public boolean lowerWins() {
        return strategy.lowerWins();
    }

    /**
     * The variant a strategy is.
     *
     * @throws IllegalArgumentException when the strategy is not one of the thesis's four variants
     */
    public static Variant of(Strategy s) {
        for (Variant v : values()) {
            if (v.strategy == s) {
                return v;
            }
        }
        throw new IllegalArgumentException(s + " is not one of the thesis's variants S0, GV, AV, iwc");
    }

    @Override
    public String toString() {
        return code();
    }
}
