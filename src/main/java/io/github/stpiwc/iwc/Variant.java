package io.github.stpiwc.iwc;

import java.util.EnumSet;

/**
 * The matching strategies by their file-name codes: the four IWC variants of the thesis (sections
 * 3.2 and 3.3), which score each point alone, and TP, which matches along the road network.
 */
public enum Variant {
    /** IWC with constant weights, thesis section 3.3.1, Algorithm 4. */
    S0("S0"),
    /** Generalized IWC, thesis section 3.3.2, Algorithm 5. */
    GV("GV"),
    /** Advanced IWC, thesis section 3.3.3, Algorithm 6. */
    AV("AV"),
    /** Classic STP-IWC, thesis section 3.2, Algorithm 3. */
    IWC("iwc"),
    /** Topology-aware matching beyond the thesis: a Viterbi path over the road network (package tp). */
    TP("TP");

    private final String code;

    Variant(String code) {
        this.code = code;
    }

    /** The code in file names and tables: S0, GV, AV or iwc. */
    public String code() {
        return code;
    }

    /** Whether the variant's score is a cost (lower wins) rather than a weight (higher wins). */
    public boolean lowerWins() {
        return this == S0 || this == GV;
    }

    /** The variant of a code, case-insensitive. */
    public static Variant ofCode(String code) {
        for (Variant v : values()) {
            if (v.code.equalsIgnoreCase(code.trim())) {
                return v;
            }
        }
        throw new IllegalArgumentException("unknown variant '" + code + "': choose one of S0, GV, AV, iwc, TP, all");
    }

    /** The thesis's four variants: S0, GV, AV, iwc. */
    public static EnumSet<Variant> thesisVariants() {
        return EnumSet.of(S0, GV, AV, IWC);
    }

    /** Whether this is one of the thesis's four variants, scored point by point in the STP window. */
    public boolean isThesisVariant() {
        return this != TP;
    }

    @Override
    public String toString() {
        return code;
    }
}
