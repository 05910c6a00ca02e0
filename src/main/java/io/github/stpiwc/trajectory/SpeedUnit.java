package io.github.stpiwc.trajectory;

/** The unit of the speed column of a plain CSV trip. */
public enum SpeedUnit {
    /** Metres per second (the MATLAB Mobile export's unit). */
    MPS(1.0),
    /** Kilometres per hour. */
    KMH(1 / 3.6);

    private final double toMps;

    SpeedUnit(double toMps) {
        this.toMps = toMps;
    }

    /** The speed in m/s. */
    public double toMps(double value) {
        return value * toMps;
    }
}
