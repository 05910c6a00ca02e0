package io.github.stpiwc.report;

import io.github.stpiwc.matching.Strategy;

/** The colour of each variant's layer, as CSS hex colours; distinct from the score colours of the page. */
final class LayerColours {

    private LayerColours() {
    }

    /** The layer colour of a variant: S0 blue, GV purple, AV cyan, iwc pink, TP dark green, nearest dark yellow. */
    static String of(Strategy v) {
        return switch (v) {
            case S0 -> "#1f5fd6";
            case GV -> "#8e44ad";
            case AV -> "#0fa3b1";
            case IWC -> "#e0489b";
            case TP -> "#1b7a3a";
            case NEAREST -> "#7f6a00";
        };
    }
}
