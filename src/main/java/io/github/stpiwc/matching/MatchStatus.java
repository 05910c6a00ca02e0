package io.github.stpiwc.matching;

/** What became of a point a variant was asked to match. */
public enum MatchStatus {
    /** A candidate was chosen. */
    MATCHED,
    /** The window held no segment, even after growing (spec section 5). */
    NO_CANDIDATE,
    /** The window's pair of fixes is not in time order (Δt <= 0; spec section 4): skipped. */
    TIME_NOT_INCREASING
}
