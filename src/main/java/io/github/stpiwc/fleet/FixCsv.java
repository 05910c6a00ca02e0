package io.github.stpiwc.fleet;

import java.time.Instant;
import java.time.LocalDateTime;
import java.time.OffsetDateTime;
import java.time.ZoneOffset;
import java.time.format.DateTimeParseException;

/**
 * Reads one line of a fleet's fixes, {@code vehicle_id,timestamp,latitude,longitude[,speed]}: the
 * timestamp ISO-8601 (UTC when it has no offset) or epoch seconds, coordinates in degrees with '.' as
 * the decimal separator, speed in m/s or empty. A bad line becomes its reason, never an exception:
 * a stream goes on past it (the job counts it on a side output).
 */
public final class FixCsv {

    /** The header line a fleet file starts with. */
    public static final String HEADER = "vehicle_id,timestamp,latitude,longitude,speed";

    private FixCsv() {
    }

    /** Whether the line is a header (or blank) and holds no fix. */
    public static boolean isHeaderOrBlank(String text) {
        String t = text.strip();
        return t.isEmpty() || t.startsWith("vehicle_id,");
    }

    /**
     * Parses a line.
     *
     * @param source   what the messages call the input (a file name, a topic partition)
     * @param line     the line number (or offset) in it
     * @param ingestMs the wall-clock time it was read [ms]
     */
    public static FixInput parse(String text, String source, long line, long ingestMs) {
        String[] f = text.strip().split(",", -1);
        String where = source + ":" + line + ": ";
        if (f.length < 4 || f.length > 5) {
            return FixInput.bad(where + f.length + " fields, need vehicle_id,timestamp,latitude,longitude[,speed]");
        }
        String vehicle = f[0].strip();
        if (vehicle.isEmpty()) {
            return FixInput.bad(where + "empty vehicle_id");
        }
        Long time = timeMs(f[1].strip());
        if (time == null) {
            return FixInput.bad(where + "timestamp '" + f[1].strip() + "' is neither ISO-8601 nor epoch seconds");
        }
        double lat = number(f[2]);
        double lon = number(f[3]);
        if (!(lat >= -90 && lat <= 90)) {
            return FixInput.bad(where + "latitude '" + f[2].strip() + "' is not a number in [-90, 90]");
        }
        if (!(lon >= -180 && lon <= 180)) {
            return FixInput.bad(where + "longitude '" + f[3].strip() + "' is not a number in [-180, 180]");
        }
        double speed = Double.NaN;
        if (f.length == 5 && !f[4].isBlank()) {
            speed = number(f[4]);
            if (!(speed >= 0) || Double.isInfinite(speed)) {
                return FixInput.bad(where + "speed '" + f[4].strip() + "' is not a number >= 0 [m/s]");
            }
        }
        return FixInput.of(new FleetFix(vehicle, time, lat, lon, speed, ingestMs));
    }

    private static double number(String s) {
        try {
            return Double.parseDouble(s.strip());
        } catch (NumberFormatException e) {
            return Double.NaN;
        }
    }

    private static Long timeMs(String s) {
        if (s.isEmpty()) {
            return null;
        }
        try {
            return Instant.parse(s).toEpochMilli();
        } catch (DateTimeParseException e) {
            // an offset other than Z, no offset (UTC), or epoch seconds
        }
        try {
            return OffsetDateTime.parse(s).toInstant().toEpochMilli();
        } catch (DateTimeParseException e) {
            // next form
        }
        try {
            return LocalDateTime.parse(s).toInstant(ZoneOffset.UTC).toEpochMilli();
        } catch (DateTimeParseException e) {
            // next form
        }
        double sec = number(s);
        if (Double.isFinite(sec) && Math.abs(sec) < 1e13) {
            return Math.round(sec * 1000);
        }
        return null;
    }
}
