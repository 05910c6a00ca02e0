package io.github.stpiwc.trajectory;

import java.time.ZoneId;

/**
 * How to read a trip file.
 *
 * @param speedUnit   unit of the speed column of a plain CSV (the MATLAB export is always m/s)
 * @param skipBadRows skip (and count) rows that cannot be read, instead of failing on the first
 * @param zone        zone of timestamps that carry no offset (the MATLAB export carries none)
 */
public record TripOptions(SpeedUnit speedUnit, boolean skipBadRows, ZoneId zone) {

    /** m/s, fail on the first bad row, UTC. */
    public static TripOptions defaults() {
        return new TripOptions(SpeedUnit.MPS, false, ZoneId.of("UTC"));
    }
}
