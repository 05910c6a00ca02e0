package io.github.stpiwc.osm;

import java.util.Locale;

/**
 * The tags of a relation that say whether it restricts a car's turns: {@code type=restriction} with
 * {@code restriction:motorcar} (which wins) or {@code restriction} of a {@code no_*} or {@code only_*}
 * value, unless {@code except} names {@code motorcar} (or {@code motor_vehicle}). One per relation
 * being read; not thread-safe.
 */
final class RestrictionTags {

    private String type;
    private String restriction;
    private String motorcar;
    private String except;
    private long cut;

    void clear() {
        type = null;
        restriction = null;
        motorcar = null;
        except = null;
    }

    /**
     * Takes a tag of the relation, its value cut to OSM's {@value TagValues#MAX_CHARS} characters
     * (and counted, see {@link #valuesCut()}); keys other than the four above are ignored.
     */
    void set(String key, String raw) {
        String value = TagValues.bounded(raw);
        if (value != raw) {
            cut++;
        }
        switch (key) {
            case "type" -> type = value;
            case "restriction" -> restriction = value;
            case "restriction:motorcar" -> motorcar = value;
            case "except" -> except = value;
            default -> {
            }
        }
    }

    /** The values {@link #set} has cut to {@value TagValues#MAX_CHARS} characters, every relation so far. */
    long valuesCut() {
        return cut;
    }

    /** Whether the key is one this class reads (so that other values need not be read). */
    static boolean reads(String key) {
        return key.equals("type") || key.equals("restriction") || key.equals("restriction:motorcar")
                || key.equals("except");
    }

    /** {@code TRUE} for an {@code only_*} restriction on cars, {@code FALSE} for a {@code no_*} one, else null. */
    Boolean onlyForCars() {
        if (!"restriction".equals(type)) {
            return null;
        }
        if (except != null) {
            for (String e : except.split(";")) {
                String x = e.trim().toLowerCase(Locale.ROOT);
                if (x.equals("motorcar") || x.equals("motor_vehicle")) {
                    return null;
                }
            }
        }
        String r = motorcar != null ? motorcar : restriction;
        if (r == null) {
            return null;
        }
        r = r.trim().toLowerCase(Locale.ROOT);
        if (r.startsWith("only_")) {
            return Boolean.TRUE;
        }
        if (r.startsWith("no_")) {
            return Boolean.FALSE;
        }
        return null;
    }
}
