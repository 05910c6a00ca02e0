package io.github.stpiwc.cli;

/** The trip is too short to match: STP-IWC needs three points for its first step. */
final class NothingToMatchException extends RuntimeException {

    NothingToMatchException(String message) {
        super(message);
    }
}
