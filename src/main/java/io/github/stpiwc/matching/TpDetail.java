package io.github.stpiwc.matching;

/**
 * The figures of TP, the topology-aware strategy (docs/ACCURACY.md, "TP: topology beyond the thesis"), for
 * one point: what its heading term saw, and the road driven to the match.
 *
 * @param aRad the angle a between the heading at the fix and the chosen segment in the direction
 *             it is travelled, in [0, π] [rad] (the a of the per-point score −κ(1 − cos a); unlike
 *             the thesis's a of eq. 2-11, a two-way road driven against the heading counts as
 *             turned); {@code NaN} when the heading is undefined or the point was not matched
 * @param leg  the road driven from the previous match to this one; {@code null} when the point
 *             was not matched
 */
public record TpDetail(double aRad, RouteLeg leg) implements MatchDetail {

    /** The detail of a point TP could not match. */
    public static final TpDetail UNMATCHED = new TpDetail(Double.NaN, null);
}
