package io.github.stpiwc.stp;

/** Which segments of the window are candidates (spec section 5). */
public enum CandidateRule {
    /** Every segment that meets the window (the default). */
    INTERSECTS,
    /**
     * Only segments with both end nodes inside the window (thesis Algorithm 1 lines 14-20); it
     * misses long segments that cross the window and is kept for comparison.
     */
    ENDPOINTS
}
