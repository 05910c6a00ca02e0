package io.github.stpiwc.matching;

import java.util.EnumSet;
import java.util.Locale;
import java.util.Set;

/**
 * The matching strategies the tool has, by the codes of file names and tables: the four IWC
 * variants of the thesis (sections 3.2 and 3.3), which score each point alone in its STP window;
 * TP, which matches along the road network; and the nearest-road reference.
 */
public enum Strategy {
    /** IWC with constant weights, thesis section 3.3.1, Algorithm 4. */
    S0("S0", true, false, 3, true),
    /** Generalized IWC, thesis section 3.3.2, Algorithm 5. */
    GV("GV", true, false, 3, true),
    /** Advanced IWC, thesis section 3.3.3, Algorithm 6. */
    AV("AV", false, false, 3, true),
    /** Classic STP-IWC, thesis section 3.2, Algorithm 3. */
    IWC("iwc", false, false, 3, true),
    /** Topology-aware matching beyond the thesis: a Viterbi path over the road network. */
    TP("TP", false, true, 1, false),
    /** Point-to-curve (thesis section 1.3): each fix snapped to the nearest segment, the reference. */
    NEAREST("nearest", true, false, 1, false);

    private final String code;
    private final boolean lowerWins;
    private final boolean followsPath;
    private final int minFixes;
    private final boolean needsTime;

    Strategy(String code, boolean lowerWins, boolean followsPath, int minFixes, boolean needsTime) {
        this.code = code;
        this.lowerWins = lowerWins;
        this.followsPath = followsPath;
        this.minFixes = minFixes;
        this.needsTime = needsTime;
    }

    /**
     * Whether the strategy needs the time of every fix: the thesis's variants do (the STP window is
     * a space-time cone); TP and nearest-road match a trace recorded without times.
     */
    public boolean needsTime() {
        return needsTime;
    }

    /**
     * The fewest fixes a trip needs for this strategy to match any: 3 for the thesis's variants,
     * whose window of two fixes matches the third; 1 for the others.
     */
    public int minFixes() {
        return minFixes;
    }

    /** The code in file names and tables: S0, GV, AV, iwc, TP or nearest. */
    public String code() {
        return code;
    }

    /** Whether the strategy's score is a cost (lower wins) rather than a weight (higher wins). */
    public boolean lowerWins() {
        return lowerWins;
    }

    /** Whether the strategy keeps a path along the network, which gaps can restart. */
    public boolean followsPath() {
        return followsPath;
    }

    /** What {@code all} means: the thesis's four variants and TP (not the nearest-road reference). */
    public static Set<Strategy> all() {
        return EnumSet.of(S0, GV, AV, IWC, TP);
    }

    /** The strategy of a code, case-insensitive. */
    public static Strategy ofCode(String code) {
        String c = code.trim().toLowerCase(Locale.ROOT);
        for (Strategy s : values()) {
            if (s.code.toLowerCase(Locale.ROOT).equals(c)) {
                return s;
            }
        }
        throw new IllegalArgumentException("unknown strategy '" + code
                + "': choose one of S0, GV, AV, iwc, TP, nearest, all");
    }

    @Override
    public String toString() {
        return code;
    }
}
