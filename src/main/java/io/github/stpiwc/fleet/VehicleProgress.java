package io.github.stpiwc.fleet;

/**
 * Where a vehicle's trip stands, besides its matcher's state.
 *
 * @param nextIndex  the index the next fix of the trip gets
 * @param lastTimeMs event time of the last fix fed to the matcher [ms]
 * @param deadlineMs event time at which the vehicle is idle unless another fix comes [ms]
 */
public record VehicleProgress(int nextIndex, long lastTimeMs, long deadlineMs) {
}
