package io.github.stpiwc.osm;

import io.github.stpiwc.network.Oneway;
import java.util.Locale;
import java.util.Set;

/** Which OSM ways are roads to match on, and which of their directions may be driven (spec section 2). */
public enum RoadProfile {
    /**
     * Roads a car may drive on, as drivers and GraphHopper's car profile see them: the motor-road
     * highway classes, their links and graded tracks, without the ways closed to cars, with the
     * directions that cars may take (the rule table is in docs/USING.md, Inputs).
     */
    CAR,
    /** Every way with a {@code highway} tag, footways and cycleways included (the thesis's behaviour). */
    ALL;

    private static final Set<String> CAR_HIGHWAYS = Set.of(
            "motorway", "trunk", "primary", "secondary", "tertiary", "unclassified", "residential",
            "living_street", "service", "road", "motorway_link", "trunk_link", "primary_link",
            "secondary_link", "tertiary_link");

    /** The {@code tracktype} grades of a track a car can drive (a track without the tag too). */
    private static final Set<String> CAR_TRACK_GRADES = Set.of("grade1", "grade2", "grade3");

    /** Access values that close a way to the vehicles the key names. */
    private static final Set<String> CLOSED = Set.of("no", "private", "agricultural", "forestry");

    /** Whether a way with these tag values is kept; {@code highway} null means the way has none. */
    public boolean keeps(String highway, String area) {
        return directions(WayTags.of("highway", highway, "area", area)) != null;
    }

    /**
     * The directions of a way that may be driven, or null when the profile drops the way (no
     * highway, not a road for the profile, closed, or no direction left).
     */
    Oneway directions(WayTags t) {
        String highway = t.get(WayTags.HIGHWAY);
        if (highway == null) {
            return null;
        }
        if (this == ALL) {
            return thesisOneway(highway, t.get(WayTags.ONEWAY), t.get(WayTags.JUNCTION));
        }
        if (!CAR_HIGHWAYS.contains(highway)) {
            String grade = t.get(WayTags.TRACKTYPE);
            if (!"track".equals(highway) || grade != null && !CAR_TRACK_GRADES.contains(grade)) {
                return null;
            }
        }
        if ("yes".equals(t.get(WayTags.AREA)) || "emergency_access".equals(t.get(WayTags.SERVICE))) {
            return null;
        }
        // the most specific access key present decides: motorcar > motor_vehicle > vehicle > access
        if (closed(first(t, WayTags.MOTORCAR, WayTags.MOTOR_VEHICLE, WayTags.VEHICLE, WayTags.ACCESS))) {
            return null;
        }
        boolean forward = !closed(first(t, WayTags.MOTORCAR_FORWARD, WayTags.MOTOR_VEHICLE_FORWARD,
                WayTags.VEHICLE_FORWARD));
        boolean backward = !closed(first(t, WayTags.MOTORCAR_BACKWARD, WayTags.MOTOR_VEHICLE_BACKWARD,
                WayTags.VEHICLE_BACKWARD));
        Oneway stated = stated(t.get(WayTags.ONEWAY_MOTORCAR));
        if (stated == null) {
            stated = stated(t.get(WayTags.ONEWAY));
        }
        if (stated == null) {
            stated = implied(highway, t.get(WayTags.JUNCTION));
        }
        if (stated == Oneway.FORWARD) {
            backward = false;
        } else if (stated == Oneway.BACKWARD) {
            forward = false;
        }
        if (forward && backward) {
            return Oneway.NO;
        }
        if (forward) {
            return Oneway.FORWARD;
        }
        return backward ? Oneway.BACKWARD : null;
    }

    /** The value of the first of these slots that the way has, or null. */
    private static String first(WayTags t, int... slots) {
        for (int s : slots) {
            String v = t.get(s);
            if (v != null) {
                return v;
            }
        }
        return null;
    }

    /** Whether an access value closes the way: one of {@link #CLOSED}, or a list of them only. */
    private static boolean closed(String value) {
        if (value == null) {
            return false;
        }
        if (value.indexOf(';') < 0) {
            return CLOSED.contains(value);
        }
        for (String part : value.split(";")) {
            if (!CLOSED.contains(part.trim())) {
                return false;
            }
        }
        return true;
    }

    /**
     * The oneway rule of the thesis's reader (spec section 2): {@code oneway=yes|true|1} forward,
     * {@code -1|reverse} backward, {@code no|false|0} two-way; otherwise implied by
     * {@code junction=roundabout} (or {@code circular}) and {@code highway=motorway}.
     */
    static Oneway thesisOneway(String highway, String oneway, String junction) {
        Oneway stated = stated(oneway);
        return stated != null ? stated : implied(highway, junction);
    }

    /** What a {@code oneway} value says, null when it says nothing this reader knows. */
    private static Oneway stated(String oneway) {
        if (oneway == null) {
            return null;
        }
        return switch (oneway) {
            case "yes", "true", "1" -> Oneway.FORWARD;
            case "-1", "reverse" -> Oneway.BACKWARD;
            case "no", "false", "0" -> Oneway.NO;
            default -> null;
        };
    }

    /** Oneway without a {@code oneway} tag: roundabouts and motorways. */
    private static Oneway implied(String highway, String junction) {
        if ("roundabout".equals(junction) || "circular".equals(junction) || "motorway".equals(highway)) {
            return Oneway.FORWARD;
        }
        return Oneway.NO;
    }

    /** The CLI name: {@code car} or {@code all}. */
    public String cliName() {
        return name().toLowerCase(Locale.ROOT);
    }
}
