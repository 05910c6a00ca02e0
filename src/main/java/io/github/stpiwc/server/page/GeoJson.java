package io.github.stpiwc.server.page;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;

/** The few GeoJSON shapes the page's answers write: LineString features of roads, positions rounded. */
final class GeoJson {

    /** Positions are written to 1e-7 degree, about a centimetre: what OSM itself stores. */
    private static final double SCALE = 1e7;

    private GeoJson() {
    }

    /** A degree value rounded to 1e-7 [deg]. */
    static double round(double deg) {
        return Math.round(deg * SCALE) / SCALE;
    }

    /**
     * Adds a LineString feature of a road to {@code features} and returns its (empty) coordinates.
     *
     * @param wayId   the OSM way id
     * @param name    the way's name, or empty
     * @param highway the way's {@code highway} value
     */
    static ArrayNode lineFeature(ArrayNode features, long wayId, String name, String highway) {
        ObjectNode f = features.addObject();
        f.put("type", "Feature");
        ObjectNode props = f.putObject("properties");
        props.put("way_id", wayId);
        props.put("name", name);
        props.put("highway", highway);
        ObjectNode g = f.putObject("geometry");
        g.put("type", "LineString");
        return g.putArray("coordinates");
    }

    /** Appends the position {@code [lon, lat]} [deg] to a LineString's coordinates. */
    static void addPosition(ArrayNode coordinates, double lonDeg, double latDeg) {
        coordinates.addArray().add(round(lonDeg)).add(round(latDeg));
    }
}
