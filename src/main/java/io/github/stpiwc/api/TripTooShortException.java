package io.github.stpiwc.api;

/** A trip with too few fixes to match: the thesis's window of two fixes matches the third. */
public final class TripTooShortException extends RuntimeException {

    public TripTooShortException(String message) {
        super(message);
    }
}
