package io.github.stpiwc.fleet;

/**
 * A vehicle's trip was finished: it was silent for the idle timeout (or the input ended).
 *
 * @param vehicleId   the vehicle
 * @param timerMs     event time the trip was finished at: its last fix's and the idle timeout [ms]
 * @param watermarkMs the watermark when it was finished [ms]; {@code Long.MAX_VALUE} when the input ended
 * @param fixes       fixes the trip had
 * @param stateLeft   keyed state entries of the vehicle read back after clearing (0: none left)
 */
public record VehicleFinished(String vehicleId, long timerMs, long watermarkMs, int fixes, int stateLeft) {
}
