package io.github.stpiwc.server.valhalla;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import io.github.stpiwc.server.HttpAnswer;
import io.github.stpiwc.server.HttpCall;
import io.github.stpiwc.trajectory.GpsFix;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;

/**
 * A {@code /trace_attributes} request as read and checked, in Valhalla's order: JSON, costing,
 * shape, point count, shape match, trace options. Each mistake is refused with Valhalla's error
 * ({@link ValhallaError}).
 *
 * @param fixes          the points in request order, indexed from 0; times only when every point
 *                       has one ({@code time}, epoch seconds)
 * @param shapeMatch     how the shape is taken
 * @param searchRadiusM  {@code trace_options.search_radius}: candidates within it [m]; NaN when not given
 * @param gpsAccuracyM   {@code trace_options.gps_accuracy} [m]; NaN when not given
 * @param breakageM      {@code trace_options.breakage_distance}: a gap wider than this between two
 *                       consecutive points breaks the match in two [m]
 * @param interpolationM {@code trace_options.interpolation_distance}: a point nearer than this to
 *                       the last point used is no observation of its own [m]; NaN when not given
 * @param miles          whether lengths are in miles ({@code units: "miles"}), else kilometres
 * @param filter         the attributes to send
 */
record TraceRequest(List<GpsFix> fixes, ShapeMatch shapeMatch, double searchRadiusM, double gpsAccuracyM,
                    double breakageM, double interpolationM, boolean miles, AttributeFilter filter) {

    /** Valhalla's default breakage distance [m]. */
    static final double DEFAULT_BREAKAGE_M = 2000;
    /** Valhalla's service limit of {@code search_radius} and {@code gps_accuracy} [m]. */
    static final double MAX_RADIUS_M = 100;
    /** The widest {@code time} taken, either side of 1970 [s]. */
    private static final double MAX_TIME_S = 1e11;

    /** Valhalla's {@code shape_match} values. */
    enum ShapeMatch {
        /** Map matching whatever the shape. */
        MAP_SNAP("map_snap"),
        /** The shape as the roads it follows, else map matching (Valhalla's default). */
        WALK_OR_SNAP("walk_or_snap"),
        /** The shape as the roads it follows, else an error. */
        EDGE_WALK("edge_walk");

        final String json;

        ShapeMatch(String json) {
            this.json = json;
        }
    }

    /**
     * Reads a call: the JSON of the {@code json} query parameter when the body is empty (Valhalla's
     * {@code GET /trace_attributes?json=…}), else of the body; an empty request reads as {}.
     *
     * @param maxPoints the most points a request may carry [1]
     * @throws io.github.stpiwc.server.HttpProblem with Valhalla's error for a mistake
     */
    static TraceRequest read(HttpCall call, int maxPoints) {
        String text = call.body().length == 0 && call.param("json") != null ? call.param("json") : call.bodyText();
        JsonNode root;
        try {
            root = text.isBlank() ? HttpAnswer.JSON.createObjectNode() : HttpAnswer.JSON.readTree(text);
        } catch (JsonProcessingException e) {
            throw ValhallaError.of(ValhallaError.NOT_JSON);
        }
        if (root == null || !root.isObject()) {
            throw ValhallaError.of(ValhallaError.NOT_JSON);
        }
        JsonNode costing = root.get("costing");
        if (costing == null || !costing.isTextual()) {
            throw ValhallaError.of(ValhallaError.NO_COSTING);
        }
        if (!costing.asText().equals("auto")) {
            // Valhalla has more costings (bicycle, pedestrian, truck, …); this server's map is read for cars
            throw ValhallaError.of(ValhallaError.UNKNOWN_COSTING, ": '" + costing.asText() + "'");
        }
        List<GpsFix> fixes = shape(root);
        if (fixes.size() > maxPoints) {
            throw ValhallaError.of(ValhallaError.TOO_MANY_POINTS, ": (" + fixes.size() + "). The limit is " + maxPoints);
        }
        if (fixes.size() < 2) {
            throw ValhallaError.of(ValhallaError.TOO_FEW_POINTS);
        }
        ShapeMatch match = ShapeMatch.WALK_OR_SNAP;
        JsonNode sm = root.get("shape_match");
        if (sm != null && sm.isTextual()) {
            match = null;
            for (ShapeMatch m : ShapeMatch.values()) {
                if (m.json.equals(sm.asText())) {
                    match = m;
                }
            }
            if (match == null) {
                throw ValhallaError.of(ValhallaError.BAD_SHAPE_MATCH);
            }
        }
        JsonNode to = root.path("trace_options");
        double radius = option(to, "search_radius", MAX_RADIUS_M);
        double accuracy = option(to, "gps_accuracy", MAX_RADIUS_M);
        double breakage = option(to, "breakage_distance", Double.MAX_VALUE);
        double interpolation = option(to, "interpolation_distance", Double.MAX_VALUE);
        String units = root.path("units").asText("");
        return new TraceRequest(fixes, match, radius, accuracy, Double.isNaN(breakage) ? DEFAULT_BREAKAGE_M : breakage,
                interpolation, units.equals("miles") || units.equals("mi"), AttributeFilter.of(root.get("filters")));
    }

    /** The points of {@code encoded_polyline} (taken first, as Valhalla does) or of {@code shape}. */
    private static List<GpsFix> shape(JsonNode root) {
        JsonNode poly = root.get("encoded_polyline");
        if (poly != null && poly.isTextual() && !poly.asText().isEmpty()) {
            List<double[]> points;
            try {
                points = Polyline6.decode(poly.asText());
            } catch (IllegalArgumentException e) {
                // Valhalla answers 500 for a polyline it cannot decode; a client's mistake is a 400 here
                throw ValhallaError.of(ValhallaError.BAD_SHAPE);
            }
            List<GpsFix> fixes = new ArrayList<>(points.size());
            for (double[] p : points) {
                fixes.add(fix(fixes.size(), p[0], p[1], null));
            }
            return fixes;
        }
        JsonNode shape = root.get("shape");
        if (shape == null || !shape.isArray() || shape.isEmpty()) {
            throw ValhallaError.of(ValhallaError.NO_SHAPE);
        }
        List<GpsFix> fixes = new ArrayList<>(shape.size());
        boolean timed = true;
        for (JsonNode p : shape) {
            JsonNode lat = p.get("lat");
            JsonNode lon = p.get("lon");
            if (!p.isObject() || lat == null || lon == null || !lat.isNumber() || !lon.isNumber()) {
                throw ValhallaError.of(ValhallaError.BAD_SHAPE);
            }
            JsonNode t = p.get("time");
            Instant time = null;
            if (t != null && t.isNumber()) {
                double s = t.asDouble();
                if (!(Math.abs(s) <= MAX_TIME_S)) {
                    throw ValhallaError.of(ValhallaError.BAD_SHAPE);
                }
                long whole = (long) Math.floor(s);
                time = Instant.ofEpochSecond(whole, Math.round((s - whole) * 1e9));
            }
            timed &= time != null;
            fixes.add(fix(fixes.size(), lat.asDouble(), lon.asDouble(), time));
        }
        if (!timed) {
            fixes.replaceAll(f -> new GpsFix(f.index(), null, f.latDeg(), f.lonDeg(), Double.NaN, 0));
        }
        return fixes;
    }

    private static GpsFix fix(int index, double lat, double lon, Instant time) {
        if (!(lat >= -90 && lat <= 90 && lon >= -180 && lon <= 180)) {
            throw ValhallaError.of(ValhallaError.BAD_SHAPE);
        }
        return new GpsFix(index, time, lat, lon, Double.NaN, 0);
    }

    /**
     * A trace option [m]: NaN when absent or no number (Valhalla ignores those too); refused with
     * 158 below 0 or above {@code max}.
     */
    private static double option(JsonNode options, String name, double max) {
        JsonNode v = options.get(name);
        if (v == null || !v.isNumber()) {
            return Double.NaN;
        }
        double d = v.asDouble();
        if (!(d >= 0 && d <= max)) {
            throw ValhallaError.of(ValhallaError.TRACE_OPTION);
        }
        return d;
    }
}
