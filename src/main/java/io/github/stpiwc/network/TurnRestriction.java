package io.github.stpiwc.network;

/**
 * A turn restriction as OpenStreetMap states it (a {@code type=restriction} relation): from a way,
 * at a node, onto a way.
 *
 * @param relationId the relation's id
 * @param only       {@code only_*} (from the from-way at the via node, the to-way is the one way on);
 *                   else {@code no_*} (the turn onto the to-way is forbidden)
 * @param fromWay    the {@code from} member
 * @param viaNode    the {@code via} member, a node
 * @param toWay      the {@code to} member
 */
public record TurnRestriction(long relationId, boolean only, long fromWay, long viaNode, long toWay) {
}
