package io.github.stpiwc.server.osrm;

import java.util.Map;

/**
 * The speed a car is taken to drive on a road of a highway class, where a trace has no timestamps to
 * time a leg by: the speeds of OSRM's own car profile ({@code car.lua}, {@code speeds.highway}) [km/h].
 */
final class RoadSpeeds {

    private static final Map<String, Double> KMH = Map.ofEntries(
            Map.entry("motorway", 90.0), Map.entry("motorway_link", 45.0), Map.entry("trunk", 85.0),
            Map.entry("trunk_link", 40.0), Map.entry("primary", 65.0), Map.entry("primary_link", 30.0),
            Map.entry("secondary", 55.0), Map.entry("secondary_link", 25.0), Map.entry("tertiary", 40.0),
            Map.entry("tertiary_link", 20.0), Map.entry("unclassified", 25.0), Map.entry("residential", 25.0),
            Map.entry("living_street", 10.0), Map.entry("service", 15.0));

    /** Roads of any other class (track, road, …) [km/h]. */
    static final double OTHER_KMH = 10.0;

    private RoadSpeeds() {
    }

    /** The speed on a road of this highway class [m/s]. */
    static double metresPerSecond(String highway) {
        return KMH.getOrDefault(highway, OTHER_KMH) / 3.6;
    }
}
