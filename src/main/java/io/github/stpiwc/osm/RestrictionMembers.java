package io.github.stpiwc.osm;

import io.github.stpiwc.network.TurnRestriction;
import java.util.Arrays;
import java.util.function.Consumer;

/**
 * The members of a restriction relation being read: its {@code from} way, its {@code via} node (a
 * via way is counted, not applied) and its {@code to} ways. One per relation being read; not
 * thread-safe.
 */
final class RestrictionMembers {

    private long from = -1;
    private long via = -1;
    private boolean viaWay;
    private long[] to = new long[2];
    private int toCount;

    void clear() {
        from = -1;
        via = -1;
        viaWay = false;
        toCount = 0;
    }

    /** Takes a member: its type (node, way, relation), role and id. */
    void add(String type, String role, long ref) {
        if (role == null || type == null) {
            return;
        }
        switch (role) {
            case "from" -> from = "way".equals(type) ? ref : from;
            case "via" -> {
                if ("node".equals(type)) {
                    via = ref;
                } else {
                    viaWay = true;
                }
            }
            case "to" -> {
                if ("way".equals(type)) {
                    if (toCount == to.length) {
                        to = Arrays.copyOf(to, 2 * toCount);
                    }
                    to[toCount++] = ref;
                }
            }
            default -> {
            }
        }
    }

    /**
     * Gives the builder the restriction this relation makes for cars, if any: one per {@code to}
     * way; a car restriction via a way or without its members is counted as not applied.
     *
     * @param only       {@link RestrictionTags#onlyForCars()} of the relation
     * @param apply      takes each restriction
     * @param notApplied told of a car restriction that cannot be applied
     */
    void feed(long relationId, Boolean only, Consumer<TurnRestriction> apply, Runnable notApplied) {
        if (only == null) {
            return;
        }
        if (viaWay || from < 0 || via < 0 || toCount == 0) {
            notApplied.run();
            return;
        }
        for (int i = 0; i < toCount; i++) {
            apply.accept(new TurnRestriction(relationId, only, from, via, to[i]));
        }
    }
}
