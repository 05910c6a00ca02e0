package io.github.stpiwc.api;

import io.github.stpiwc.matching.Strategy;
import java.util.Collections;
import java.util.EnumSet;
import java.util.Set;

/** A trip with too few fixes to match: the thesis's window of two fixes matches the third. */
public final class TripTooShortException extends RuntimeException {

    private final transient Set<Strategy> wouldMatch;

    public TripTooShortException(String message) {
        this(message, Set.of());
    }

    /**
     * @param wouldMatch the strategies not asked for (or asked with others) that match a trip this
     *                   short, such as TP and nearest for one of 1 or 2 fixes; a front end names them
     */
    public TripTooShortException(String message, Set<Strategy> wouldMatch) {
        super(message);
        this.wouldMatch = wouldMatch.isEmpty() ? Set.of() : Collections.unmodifiableSet(EnumSet.copyOf(wouldMatch));
    }

    /** The strategies that match the trip asked alone; empty when none does. */
    public Set<Strategy> wouldMatch() {
        return wouldMatch;
    }
}
