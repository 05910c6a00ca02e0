package io.github.stpiwc.fleet;

import java.util.concurrent.atomic.AtomicLong;

/**
 * Counts of this process for the embedded launcher's progress line (the job runs in the same JVM);
 * a fix read again after a restart counts twice here, not in the job's accumulators.
 */
final class FleetProgress {

    static final AtomicLong FIXES = new AtomicLong();
    static final AtomicLong ROWS = new AtomicLong();

    private FleetProgress() {
    }
}
