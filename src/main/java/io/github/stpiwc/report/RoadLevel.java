package io.github.stpiwc.report;

import java.util.Locale;

/**
 * The level of detail of a road class: the report draws level 0 at every zoom and adds the higher
 * levels only when few enough segments are in view.
 */
final class RoadLevel {

    /** The number of levels: 0 (major roads) .. {@code COUNT - 1} (minor ways). */
    static final int COUNT = 4;

    private RoadLevel() {
    }

    /**
     * 0 for motorway, trunk and primary roads; 1 for secondary and tertiary; 2 for residential and
     * other public streets; 3 for service roads, tracks, paths and anything else (links share the
     * level of their road).
     */
    static int of(String highway) {
        String h = highway == null ? "" : highway.toLowerCase(Locale.ROOT);
        if (h.endsWith("_link")) {
            h = h.substring(0, h.length() - "_link".length());
        }
        return switch (h) {
            case "motorway", "trunk", "primary" -> 0;
            case "secondary", "tertiary" -> 1;
            case "unclassified", "residential", "living_street", "road", "busway" -> 2;
            default -> 3;
        };
    }
}
