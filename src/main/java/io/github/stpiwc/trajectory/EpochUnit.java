package io.github.stpiwc.trajectory;

import java.math.BigDecimal;
import java.util.Locale;

/** The unit of epoch timestamps: stated, or recognised by magnitude. */
public enum EpochUnit {
    /** By magnitude: below 10^11 seconds (until the year 5138), below 10^14 milliseconds, below 10^17 microseconds, else nanoseconds. */
    AUTO(0),
    /** Seconds since 1970-01-01T00:00Z. */
    S(0),
    /** Milliseconds. */
    MS(3),
    /** Microseconds. */
    US(6),
    /** Nanoseconds. */
    NS(9);

    private final int decimalsToSeconds;

    EpochUnit(int decimalsToSeconds) {
        this.decimalsToSeconds = decimalsToSeconds;
    }

    /** The unit a value is in: this one, or for {@link #AUTO} the one its magnitude says. */
    public EpochUnit of(BigDecimal value) {
        if (this != AUTO) {
            return this;
        }
        BigDecimal abs = value.abs();
        if (abs.compareTo(BigDecimal.valueOf(100_000_000_000L)) < 0) {
            return S;
        }
        if (abs.compareTo(BigDecimal.valueOf(100_000_000_000_000L)) < 0) {
            return MS;
        }
        if (abs.compareTo(BigDecimal.valueOf(100_000_000_000_000_000L)) < 0) {
            return US;
        }
        return NS;
    }

    /** A value in this unit as seconds ({@link #AUTO} must be resolved by {@link #of} first). */
    BigDecimal seconds(BigDecimal value) {
        return value.movePointLeft(decimalsToSeconds);
    }

    /** How the summary line names it. */
    public String label() {
        return switch (this) {
            case AUTO -> "auto";
            case S -> "s";
            case MS -> "ms";
            case US -> "µs";
            case NS -> "ns";
        };
    }

    @Override
    public String toString() {
        return name().toLowerCase(Locale.ROOT);
    }
}
