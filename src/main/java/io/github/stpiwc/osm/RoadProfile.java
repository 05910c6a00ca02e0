package io.github.stpiwc.osm;

import java.util.Locale;
import java.util.Set;

/** Which OSM ways are roads to match on (spec section 2). */
public enum RoadProfile {
    /** Roads a car may drive on: the motor-road highway classes and their links, not areas. */
    CAR,
    /** Every way with a {@code highway} tag, footways and cycleways included (the thesis's behaviour). */
    ALL;

    private static final Set<String> CAR_HIGHWAYS = Set.of(
            "motorway", "trunk", "primary", "secondary", "tertiary", "unclassified", "residential",
            "living_street", "service", "road", "motorway_link", "trunk_link", "primary_link",
            "secondary_link", "tertiary_link");

    /** Whether a way with these tag values is kept; {@code highway} null means the way has none. */
    public boolean keeps(String highway, String area) {
        if (highway == null) {
            return false;
        }
        if (this == ALL) {
            return true;
        }
        return CAR_HIGHWAYS.contains(highway) && !"yes".equals(area);
    }

    /** The CLI name: {@code car} or {@code all}. */
    public String cliName() {
        return name().toLowerCase(Locale.ROOT);
    }
}
