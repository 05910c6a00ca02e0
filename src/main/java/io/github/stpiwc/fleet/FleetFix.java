package io.github.stpiwc.fleet;

import io.github.stpiwc.trajectory.GpsFix;
import java.time.Instant;

/**
 * One fix of one vehicle of a fleet, as it arrives: a row {@code vehicle_id,timestamp,latitude,longitude[,speed]}.
 *
 * @param vehicleId the vehicle, the key of the stream
 * @param timeMs    the instant of the fix, the event time [ms since the epoch]
 * @param latDeg    latitude [deg], in [-90, 90]
 * @param lonDeg    longitude [deg], in [-180, 180]
 * @param speedMps  reported speed [m/s]; {@code NaN} when unknown
 * @param ingestMs  wall-clock time the job read it [ms since the epoch], for the latency fix in, match out
 */
public record FleetFix(String vehicleId, long timeMs, double latDeg, double lonDeg, double speedMps, long ingestMs) {

    /** The fix as the matcher takes it, the {@code index}-th of its vehicle's trip. */
    public GpsFix toGpsFix(int index) {
        return new GpsFix(index, Instant.ofEpochMilli(timeMs), latDeg, lonDeg, speedMps, 0);
    }
}
