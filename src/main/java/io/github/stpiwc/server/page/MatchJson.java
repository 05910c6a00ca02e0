package io.github.stpiwc.server.page;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.github.stpiwc.matching.MatchResult;
import io.github.stpiwc.matching.MatchedPoint;
import io.github.stpiwc.matching.Route;
import io.github.stpiwc.matching.SnappedPosition;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.network.RoadNode;
import io.github.stpiwc.server.HttpAnswer;
import io.github.stpiwc.trajectory.GpsFix;
import io.github.stpiwc.trajectory.Trajectory;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.locationtech.jts.geom.Envelope;

/**
 * The answer of {@code POST /v1/trips/match}, as JSON:
 * <ul>
 * <li>{@code trip}: {@code name}, {@code fixes} [1], {@code timed}, {@code warnings} (one line each);</li>
 * <li>{@code variant}: the strategy's code;</li>
 * <li>{@code fixes}: per fix {@code point} (its index, from 0), {@code lat}, {@code lon} [deg],
 * {@code time} (ISO-8601, or null), {@code speed_mps} [m/s, or null];</li>
 * <li>{@code points}: per point the strategy was asked to match, {@code point}, {@code status}
 * ({@code matched}, {@code no_candidate}, {@code time_not_increasing}) and, when matched,
 * {@code way_id}, {@code segment} (its index in the way), {@code source} and {@code target} (OSM
 * node ids in travel direction), {@code lat} and {@code lon} of the snapped position [deg],
 * {@code distance_m} from the fix to the segment [m], {@code candidates} [1];</li>
 * <li>{@code route}: a GeoJSON FeatureCollection, one LineString per connected part of the road
 * driven (TP only; empty for the strategies that match each point alone), with {@code part},
 * {@code first_point}, {@code last_point}, {@code segments} [1] and {@code length_m} [m];</li>
 * <li>{@code matched_segments}: a GeoJSON FeatureCollection of every segment chosen, once each, with
 * {@code way_id}, {@code name}, {@code highway} and {@code points} choosing it [1];</li>
 * <li>{@code summary}: {@code points}, {@code matched}, {@code no_candidate},
 * {@code time_not_increasing}, {@code route_parts}, {@code route_points} [1], {@code route_length_m}
 * [m], {@code restarts} [1], {@code match_ms} [ms], and {@code bbox} of the fixes, snapped points and
 * route [deg].</li>
 * </ul>
 */
final class MatchJson {

    private MatchJson() {
    }

    /** The answer for one trip and its result; {@code ms}, the time matching took [ms]. */
    static ObjectNode of(RoadNetwork network, Trajectory trip, MatchResult result, double ms) {
        ObjectNode out = HttpAnswer.JSON.createObjectNode();
        ObjectNode t = out.putObject("trip");
        t.put("name", trip.name());
        t.put("fixes", trip.size());
        t.put("timed", trip.timed());
        ArrayNode warnings = t.putArray("warnings");
        trip.warnings().forEach(warnings::add);
        out.put("variant", result.strategy().code());
        Envelope box = new Envelope();
        ArrayNode fixes = out.putArray("fixes");
        for (GpsFix f : trip.fixes()) {
            ObjectNode o = fixes.addObject();
            o.put("point", f.index());
            o.put("lat", GeoJson.round(f.latDeg()));
            o.put("lon", GeoJson.round(f.lonDeg()));
            if (f.hasTime()) {
                o.put("time", f.time().toString());
            } else {
                o.putNull("time");
            }
            putFinite(o, "speed_mps", f.speedMps());
            box.expandToInclude(f.lonDeg(), f.latDeg());
        }
        ArrayNode points = out.putArray("points");
        Map<RoadEdge, Integer> chosen = new LinkedHashMap<>();
        for (MatchedPoint p : result.points()) {
            ObjectNode o = points.addObject();
            o.put("point", p.fix().index());
            o.put("status", p.status().name().toLowerCase(Locale.ROOT));
            SnappedPosition s = SnappedPosition.of(p);
            if (s != null) {
                o.put("way_id", p.segment().wayId());
                o.put("segment", p.segment().segmentIndex());
                o.put("source", p.source().osmId());
                o.put("target", p.target().osmId());
                o.put("lat", GeoJson.round(s.latDeg()));
                o.put("lon", GeoJson.round(s.lonDeg()));
                putFinite(o, "distance_m", Math.round(p.distanceM() * 100) / 100.0);
                o.put("candidates", p.candidates());
                box.expandToInclude(s.lonDeg(), s.latDeg());
                chosen.merge(p.segment(), 1, Integer::sum);
            }
        }
        int routePoints = route(out.putObject("route"), network, result.route(), box);
        ObjectNode segments = out.putObject("matched_segments");
        segments.put("type", "FeatureCollection");
        ArrayNode features = segments.putArray("features");
        for (Map.Entry<RoadEdge, Integer> e : chosen.entrySet()) {
            RoadEdge seg = e.getKey();
            ArrayNode line = GeoJson.lineFeature(features, seg.wayId(), seg.name(), seg.highway());
            GeoJson.addPosition(line, seg.first().lonDeg(), seg.first().latDeg());
            GeoJson.addPosition(line, seg.second().lonDeg(), seg.second().latDeg());
            ((ObjectNode) features.get(features.size() - 1).get("properties")).put("points", e.getValue());
        }
        ObjectNode sum = out.putObject("summary");
        sum.put("points", result.points().size());
        sum.put("matched", result.matched());
        sum.put("no_candidate", result.noCandidate());
        sum.put("time_not_increasing", result.timeNotIncreasing());
        sum.put("route_parts", out.get("route").get("features").size());
        sum.put("route_points", routePoints);
        sum.put("route_length_m", Math.round(result.route().lengthM(network) * 10) / 10.0);
        sum.put("restarts", result.restarts());
        sum.put("match_ms", Math.round(ms * 10) / 10.0);
        if (box.isNull()) {
            sum.putNull("bbox");
        } else {
            sum.putArray("bbox").add(GeoJson.round(box.getMinX())).add(GeoJson.round(box.getMinY()))
                    .add(GeoJson.round(box.getMaxX())).add(GeoJson.round(box.getMaxY()));
        }
        return out;
    }

    /** Writes the route's parts as GeoJSON into {@code out}, grows {@code box}; returns its positions [1]. */
    private static int route(ObjectNode out, RoadNetwork network, Route route, Envelope box) {
        out.put("type", "FeatureCollection");
        ArrayNode features = out.putArray("features");
        int positions = 0;
        for (Route.Part part : route.parts()) {
            List<RoadNode> vertices = part.vertices(network);
            if (vertices.size() < 2) {
                continue; // a LineString needs two positions
            }
            ObjectNode f = features.addObject();
            f.put("type", "Feature");
            ObjectNode props = f.putObject("properties");
            props.put("part", part.number());
            props.put("first_point", part.firstPoint());
            props.put("last_point", part.lastPoint());
            props.put("segments", part.size());
            props.put("length_m", Math.round(part.lengthM(network) * 10) / 10.0);
            ObjectNode g = f.putObject("geometry");
            g.put("type", "LineString");
            ArrayNode coords = g.putArray("coordinates");
            for (RoadNode n : vertices) {
                GeoJson.addPosition(coords, n.lonDeg(), n.latDeg());
                box.expandToInclude(n.lonDeg(), n.latDeg());
                positions++;
            }
        }
        return positions;
    }

    private static void putFinite(ObjectNode o, String field, double v) {
        if (Double.isFinite(v)) {
            o.put(field, v);
        } else {
            o.putNull(field);
        }
    }
}
