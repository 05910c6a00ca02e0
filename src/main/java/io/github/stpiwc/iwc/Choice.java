package io.github.stpiwc.iwc;

/**
 * The candidate a variant chose at one step.
 *
 * @param candidate      index of the chosen candidate in its {@link StepGeometry}
 * @param score          the variant's own score of it: a cost for S0 and GV (lower wins), a weight
 *                       for AV and iwc (higher wins); 1 when it was the only candidate
 * @param distanceWeight w_d used for it; {@code NaN} when no weighting took place (one candidate)
 */
public record Choice(int candidate, double score, double distanceWeight) {
}
