package io.github.stpiwc.fleet;

import java.util.Locale;
import java.util.concurrent.atomic.AtomicLong;

/**
 * Counts of this process for the embedded launcher's progress line (the job runs in the same JVM),
 * and the line; a fix read again after a restart counts twice here, not in the job's accumulators.
 */
final class FleetProgress {

    static final AtomicLong FIXES = new AtomicLong();
    static final AtomicLong ROWS = new AtomicLong();

    /** Whether standard error is a terminal: the progress line then rewrites itself, else it is a line every 10 s. */
    static final boolean TTY = System.console() != null;

    private FleetProgress() {
    }

    /** Prints the progress line until interrupted: fixes read, matches out, seconds since {@code t0} ({@link System#nanoTime}). */
    static void print(long t0) {
        try {
            while (!Thread.currentThread().isInterrupted()) {
                Thread.sleep(TTY ? 1000 : 10_000);
                System.err.printf(Locale.ROOT, (TTY ? "\r" : "") + "%,d fixes read, %,d matches out, %.0f s" + (TTY ? ""
                        : "%n"), FIXES.get(), ROWS.get(), (System.nanoTime() - t0) / 1e9);
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
