package io.github.stpiwc.osm;

import java.util.Arrays;

/**
 * The values of the way tags a {@link RoadProfile} reads, one slot per key, reused from way to
 * way by a reader (so that a way costs no allocation): {@link #slot(String)} says whether a key is
 * one of them, and every other key is skipped without reading its value. A value is kept to OSM's
 * limit of {@value TagValues#MAX_CHARS} characters, and the values cut are counted.
 */
final class WayTags {

    static final int HIGHWAY = 0;
    static final int NAME = 1;
    static final int ONEWAY = 2;
    static final int JUNCTION = 3;
    static final int AREA = 4;
    static final int TRACKTYPE = 5;
    static final int SERVICE = 6;
    static final int ACCESS = 7;
    static final int VEHICLE = 8;
    static final int MOTOR_VEHICLE = 9;
    static final int MOTORCAR = 10;
    static final int ONEWAY_MOTORCAR = 11;
    static final int VEHICLE_FORWARD = 12;
    static final int VEHICLE_BACKWARD = 13;
    static final int MOTOR_VEHICLE_FORWARD = 14;
    static final int MOTOR_VEHICLE_BACKWARD = 15;
    static final int MOTORCAR_FORWARD = 16;
    static final int MOTORCAR_BACKWARD = 17;
    private static final int SLOTS = 18;

    private final String[] values = new String[SLOTS];
    private long cut;

    /** The slot of a key the profiles read, or -1 for any other key. */
    static int slot(String key) {
        return switch (key) {
            case "highway" -> HIGHWAY;
            case "name" -> NAME;
            case "oneway" -> ONEWAY;
            case "junction" -> JUNCTION;
            case "area" -> AREA;
            case "tracktype" -> TRACKTYPE;
            case "service" -> SERVICE;
            case "access" -> ACCESS;
            case "vehicle" -> VEHICLE;
            case "motor_vehicle" -> MOTOR_VEHICLE;
            case "motorcar" -> MOTORCAR;
            case "oneway:motorcar" -> ONEWAY_MOTORCAR;
            case "vehicle:forward" -> VEHICLE_FORWARD;
            case "vehicle:backward" -> VEHICLE_BACKWARD;
            case "motor_vehicle:forward" -> MOTOR_VEHICLE_FORWARD;
            case "motor_vehicle:backward" -> MOTOR_VEHICLE_BACKWARD;
            case "motorcar:forward" -> MOTORCAR_FORWARD;
            case "motorcar:backward" -> MOTORCAR_BACKWARD;
            default -> -1;
        };
    }

    /** Forgets every value, for the next way. */
    void clear() {
        Arrays.fill(values, null);
    }

    /**
     * Sets the value of a slot, cut to OSM's {@value TagValues#MAX_CHARS} characters (and counted,
     * see {@link #valuesCut()}); a null value (a tag without one) keeps what was there.
     */
    void set(int slot, String value) {
        if (value != null) {
            String kept = TagValues.bounded(value);
            if (kept != value) {
                cut++;
            }
            values[slot] = kept;
        }
    }

    /** The values {@link #set} has cut to {@value TagValues#MAX_CHARS} characters, every way so far. */
    long valuesCut() {
        return cut;
    }

    /** The value of a slot, null when the way has no such tag. */
    String get(int slot) {
        return values[slot];
    }

    /** The way's tags for a test or a caller with a map of them. */
    static WayTags of(String... keyValues) {
        WayTags t = new WayTags();
        for (int i = 0; i + 1 < keyValues.length; i += 2) {
            int s = slot(keyValues[i]);
            if (s >= 0) {
                t.set(s, keyValues[i + 1]);
            }
        }
        return t;
    }
}
