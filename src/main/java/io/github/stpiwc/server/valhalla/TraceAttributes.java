package io.github.stpiwc.server.valhalla;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.server.Endpoint;
import io.github.stpiwc.server.HttpAnswer;
import io.github.stpiwc.server.HttpCall;
import io.github.stpiwc.server.ServerContext;
import io.github.stpiwc.server.valhalla.TraceRequest.ShapeMatch;
import io.github.stpiwc.tp.TpParameters;
import io.github.stpiwc.trajectory.GpsFix;
import io.github.stpiwc.trajectory.Trajectory;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.regex.Pattern;

/**
 * Valhalla's {@code /trace_attributes} ({@code POST} with the request as body, or {@code GET} with
 * it in {@code ?json=}), answered by TP matching the whole trace offline. Keys and units are
 * Valhalla 3.9's: lengths in kilometres (miles with {@code units: "miles"}), distances from the
 * trace in metres, places along an edge as fractions of it.
 *
 * <p>{@code shape_match}: {@code map_snap} matches the shape; {@code edge_walk} takes it as the
 * roads it follows: it matches it too, and the walk holds by Valhalla's test ({@link EdgeWalk}: the
 * shape passes through the route's graph nodes, its lengths those of the edges), else error 443; the
 * answer then has no {@code matched_points}, as Valhalla's edge walk has none. {@code walk_or_snap} (the default)
 * answers as {@code edge_walk} when the walk holds, else as {@code map_snap}.
 *
 * <p>{@code trace_options}: {@code search_radius} is TP's candidate radius, widened to
 * {@code gps_accuracy} as Meili widens it; {@code gps_accuracy} is TP's σ of GPS error;
 * {@code interpolation_distance} is TP's least move (a point nearer the last point used is no
 * observation: {@code interpolated}); {@code breakage_distance} (2000 m by default) splits the
 * trace where two consecutive points lie farther apart, each piece matched alone. What a request
 * leaves out comes from the server's matching options.
 */
public final class TraceAttributes {

    /** The least candidate radius and σ TP is given, whatever the request says [m]. */
    static final double MIN_RADIUS_M = 1.0;

    private static final double METRES_PER_MILE = 1609.344;

    private TraceAttributes() {
    }

    /** The endpoint on the server's map and options ({@code trace_attributes}, GET and POST). */
    public static Endpoint endpoint(ServerContext ctx) {
        WayRuns runs = new WayRuns(ctx.network());
        return new Endpoint("trace_attributes", Set.of("GET", "POST"), Pattern.compile("/trace_attributes"),
                call -> answer(ctx, runs, call));
    }

    /** The answer to one call: Valhalla's JSON, or its error through {@link io.github.stpiwc.server.HttpProblem}. */
    static HttpAnswer answer(ServerContext ctx, WayRuns runs, HttpCall call) {
        TraceRequest req = TraceRequest.read(call, ctx.limits().maxPoints());
        MatchOptions options = options(ctx.options(), req);
        List<GpsFix> fixes = req.fixes();
        MatchedRoute route = new MatchedRoute(runs, fixes.size());
        for (List<GpsFix> piece : pieces(fixes, req.breakageM())) {
            route.add(MapMatching.match(ctx.network(), trip(piece), Strategy.TP, options), piece.get(0).index());
        }
        if (route.edges().isEmpty()) {
            throw req.shapeMatch() == ShapeMatch.EDGE_WALK ? walkFailed() : ValhallaError.of(
                    ValhallaError.MAP_MATCH_FAILED, ": " + req.shapeMatch().json
                            + " algorithm failed to snap the shape points to the correct shape.");
        }
        boolean walked = req.shapeMatch() != ShapeMatch.MAP_SNAP && EdgeWalk.holds(route, fixes);
        if (req.shapeMatch() == ShapeMatch.EDGE_WALK && !walked) {
            throw walkFailed();
        }
        AttributeFilter f = req.filter();
        ObjectNode root = HttpAnswer.JSON.createObjectNode();
        root.put("units", req.miles() ? "miles" : "kilometers");
        if (f.on("shape")) {
            root.put("shape", Polyline6.encode(route.shape()));
        }
        root.set("edges", edges(route, f, req.miles() ? METRES_PER_MILE : 1000));
        int matched = 0;
        boolean[] follower = followers(route, fixes, options.tp().minMoveM(), req.breakageM());
        ArrayNode points = HttpAnswer.JSON.createArrayNode();
        for (GpsFix fix : fixes) {
            MatchedRoute.Placed p = route.placed(fix.index());
            matched += p == null ? 0 : 1;
            points.add(point(fix, p, follower[fix.index()], f));
        }
        if (!walked && f.anyOn("matched.")) {
            root.set("matched_points", points);
        }
        root.set("alternate_paths", HttpAnswer.JSON.createArrayNode());
        return HttpAnswer.json(200, root, matched);
    }

    private static io.github.stpiwc.server.HttpProblem walkFailed() {
        return ValhallaError.of(ValhallaError.EDGE_WALK_FAILED, ": edge_walk algorithm failed to find exact route match."
                + "  Try using shape_match:'walk_or_snap' to fallback to map-matching algorithm");
    }

    /** The server's options for TP offline over the whole trace, with the request's trace options. */
    static MatchOptions options(MatchOptions base, TraceRequest req) {
        TpParameters t = base.tp();
        double radius = Double.isNaN(req.searchRadiusM()) ? t.radiusM() : req.searchRadiusM();
        double sigma = t.sigmaM();
        if (!Double.isNaN(req.gpsAccuracyM())) {
            sigma = req.gpsAccuracyM();
            radius = Math.max(radius, req.gpsAccuracyM());
        }
        double minMove = Double.isNaN(req.interpolationM()) ? t.minMoveM() : req.interpolationM();
        return base.withTp(t.withLag(TpParameters.FULL_LAG)
                .withGps(Math.max(MIN_RADIUS_M, sigma), Math.max(MIN_RADIUS_M, radius)).withMinMove(minMove));
    }

    /** The pieces of a trace: it is broken between two consecutive points farther apart than {@code breakageM}. */
    static List<List<GpsFix>> pieces(List<GpsFix> fixes, double breakageM) {
        List<List<GpsFix>> out = new ArrayList<>();
        int start = 0;
        for (int i = 1; i <= fixes.size(); i++) {
            if (i == fixes.size() || gapM(fixes.get(i - 1), fixes.get(i)) > breakageM) {
                out.add(fixes.subList(start, i));
                start = i;
            }
        }
        return out;
    }

    private static double gapM(GpsFix a, GpsFix b) {
        return LocalFrame.distanceM(a.latDeg(), a.lonDeg(), b.latDeg(), b.lonDeg());
    }

    /** A piece as a trip of its own, its fixes indexed from 0. */
    private static Trajectory trip(List<GpsFix> piece) {
        List<GpsFix> own = new ArrayList<>(piece.size());
        for (GpsFix f : piece) {
            own.add(new GpsFix(own.size(), f.time(), f.latDeg(), f.lonDeg(), f.speedMps(), f.line()));
        }
        return new Trajectory(null, "trace_attributes", own, 0, "", List.of());
    }

    /**
     * Which points TP took as no observation of their own (its stop rule): matched, and nearer than
     * the least move to the last point of their piece that was one.
     */
    private static boolean[] followers(MatchedRoute route, List<GpsFix> fixes, double minMoveM, double breakageM) {
        boolean[] out = new boolean[fixes.size()];
        for (List<GpsFix> piece : pieces(fixes, breakageM)) {
            GpsFix leader = null;
            for (GpsFix f : piece) {
                if (leader != null && route.placed(leader.index()) != null && gapM(leader, f) < minMoveM) {
                    out[f.index()] = route.placed(f.index()) != null;
                } else {
                    leader = f;
                }
            }
        }
        return out;
    }

    /** The edges' JSON; {@code unitM}: metres per unit of length (1000 for km). */
    private static ArrayNode edges(MatchedRoute route, AttributeFilter f, double unitM) {
        ArrayNode out = HttpAnswer.JSON.createArrayNode();
        for (MatchedRoute.Edge e : route.edges()) {
            ObjectNode o = out.addObject();
            if (f.on("edge.way_id")) {
                o.put("way_id", e.first().wayId());
            }
            if (f.on("edge.names") && !e.first().name().isEmpty()) {
                o.putArray("names").add(e.first().name());
            }
            if (f.on("edge.length")) {
                o.put("length", round(e.lengthM() / unitM, 3));
                if (!Double.isNaN(e.sourceFrac())) {
                    o.put("source_percent_along", round(e.sourceFrac(), 3));
                }
                if (!Double.isNaN(e.targetFrac())) {
                    o.put("target_percent_along", round(e.targetFrac(), 3));
                }
            }
            put(o, f, "begin_shape_index", e.beginShape());
            put(o, f, "end_shape_index", e.endShape());
            put(o, f, "begin_heading", route.heading(e.beginShape(), e.endShape()));
            put(o, f, "end_heading", route.heading(e.endShape(), e.beginShape()));
            if (f.on("edge.road_class")) {
                o.put("road_class", roadClass(e.first().highway()));
            }
            if (f.on("edge.traversability")) {
                o.put("traversability", e.reverseOpen() ? "both" : "forward");
            }
            if (f.on("edge.travel_mode")) {
                o.put("travel_mode", "drive");
            }
            if (f.on("edge.vehicle_type")) {
                o.put("vehicle_type", "car");
            }
            if (f.on("edge.forward")) {
                o.put("forward", e.wayOrder());
            }
        }
        return out;
    }

    private static void put(ObjectNode o, AttributeFilter f, String key, int value) {
        if (f.on("edge." + key)) {
            o.put(key, value);
        }
    }

    /** One point's JSON: an unmatched point keeps its own position and has no edge. */
    private static ObjectNode point(GpsFix fix, MatchedRoute.Placed p, boolean follower, AttributeFilter f) {
        ObjectNode o = HttpAnswer.JSON.createObjectNode();
        if (f.on("matched.point")) {
            o.put("lat", round(p == null ? fix.latDeg() : p.latDeg(), 6));
            o.put("lon", round(p == null ? fix.lonDeg() : p.lonDeg(), 6));
        }
        if (f.on("matched.type")) {
            o.put("type", p == null ? "unmatched" : follower ? "interpolated" : "matched");
        }
        if (p == null) {
            return o;
        }
        if (f.on("matched.edge_index")) {
            o.put("edge_index", p.edgeIndex());
        }
        if (p.endsPart() && f.on("matched.begin_route_discontinuity")) {
            o.put("begin_route_discontinuity", true);
        }
        if (p.startsPart() && f.on("matched.end_route_discontinuity")) {
            o.put("end_route_discontinuity", true);
        }
        if (f.on("matched.distance_along_edge")) {
            o.put("distance_along_edge", round(p.alongFrac(), 6));
        }
        if (f.on("matched.distance_from_trace_point")) {
            o.put("distance_from_trace_point", round(p.distanceM(), 6));
        }
        return o;
    }

    /**
     * Valhalla's road class of an OSM {@code highway} value (its Lua tag transform): a link takes
     * its road's class; what is not a classified road is {@code service_other}.
     */
    static String roadClass(String highway) {
        String h = highway.endsWith("_link") ? highway.substring(0, highway.length() - 5) : highway;
        return switch (h) {
            case "motorway", "trunk", "primary", "secondary", "tertiary", "unclassified", "residential" -> h;
            default -> "service_other";
        };
    }

    private static double round(double v, int decimals) {
        double s = Math.pow(10, decimals);
        return Math.round(v * s) / s;
    }
}
