package io.github.stpiwc.gpx;

/** The output cannot be written: the message names the path and the reason, on one line. */
public final class OutputException extends RuntimeException {

    public OutputException(String message) {
        super(message);
    }
}
