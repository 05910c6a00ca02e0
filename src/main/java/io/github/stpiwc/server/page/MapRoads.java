package io.github.stpiwc.server.page;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.network.SegmentIndex;
import io.github.stpiwc.server.HttpAnswer;
import io.github.stpiwc.server.HttpCall;
import io.github.stpiwc.server.ServerContext;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import org.locationtech.jts.geom.Envelope;

/**
 * The map as the page draws it: {@code GET /v1/map} (its box and size, for the page to start) and
 * {@code GET /v1/roads?bbox=…} (the roads in a box as GeoJSON, bounded by {@link #MAX_SEGMENTS}).
 */
final class MapRoads {

    /** Road segments one {@code /v1/roads} answer may carry; a box with more is refused: zoom in [1]. */
    static final int MAX_SEGMENTS = 20_000;

    private final ServerContext ctx;
    private final int maxSegments;

    /**
     * @param ctx         the server's map and limits
     * @param maxSegments road segments one answer may carry [1]
     */
    MapRoads(ServerContext ctx, int maxSegments) {
        this.ctx = ctx;
        this.maxSegments = maxSegments;
    }

    /**
     * {@code GET /v1/map}: {@code bbox} of the roads ({@code [minLon, minLat, maxLon, maxLat]} [deg],
     * null for an empty map), {@code segments} and {@code nodes} [1], the road {@code profile}, and
     * the bounds the page must keep: {@code max_segments} per roads answer, {@code max_points} per trip
     * [1], {@code max_body_bytes} per request [B]; and the {@code variants} a trip may be matched with.
     */
    HttpAnswer map(HttpCall call) {
        RoadNetwork network = ctx.network();
        ObjectNode out = HttpAnswer.JSON.createObjectNode();
        Envelope e = network.extent();
        if (e.isNull()) {
            out.putNull("bbox");
        } else {
            out.putArray("bbox").add(e.getMinX()).add(e.getMinY()).add(e.getMaxX()).add(e.getMaxY());
        }
        out.put("segments", network.edges().size());
        out.put("nodes", network.nodes().size());
        out.put("profile", network.profile());
        out.put("max_segments", maxSegments);
        out.put("max_points", ctx.limits().maxPoints());
        out.put("max_body_bytes", ctx.limits().maxBodyBytes());
        ArrayNode variants = out.putArray("variants");
        for (Strategy s : Strategy.values()) {
            variants.add(s.code());
        }
        return HttpAnswer.json(200, out).withHeader("Cache-Control", "no-cache");
    }

    /**
     * {@code GET /v1/roads?bbox=minLon,minLat,maxLon,maxLat}: a GeoJSON FeatureCollection of the
     * segments whose bounding box meets the box, each run of consecutive segments of one way a
     * LineString with {@code way_id}, {@code name} and {@code highway}; with {@code segments}, their
     * count, and the {@code bbox} asked.
     *
     * @throws io.github.stpiwc.server.HttpProblem 400 for a bad box, or one holding more than
     *                                             {@code maxSegments} segments
     */
    HttpAnswer roads(HttpCall call) {
        Bbox box = Bbox.parse(call.param("bbox"));
        List<RoadEdge> found = new ArrayList<>();
        int[] count = {0};
        ctx.network().visitSegments(box.minLon(), box.minLat(), box.maxLon(), box.maxLat(), SegmentIndex.GRID, e -> {
            if (box.meetsBoxOf(e.first().lonDeg(), e.first().latDeg(), e.second().lonDeg(), e.second().latDeg())) {
                count[0]++;
                if (count[0] <= maxSegments) {
                    found.add(e);
                }
            }
        });
        if (count[0] > maxSegments) {
            throw Problems.badRequest(Problems.TOO_BIG, "the box holds " + count[0] + " road segments, more than the " + maxSegments
                    + " one answer carries: zoom in (ask for a smaller bbox)",
                    Map.of("segments", count[0], "max_segments", maxSegments));
        }
        found.sort(Comparator.comparingLong(RoadEdge::wayId).thenComparingInt(RoadEdge::segmentIndex));
        ObjectNode out = HttpAnswer.JSON.createObjectNode();
        out.put("type", "FeatureCollection");
        ArrayNode bbox = out.putArray("bbox");
        for (double v : box.toArray()) {
            bbox.add(v);
        }
        out.put("segments", found.size());
        ArrayNode features = out.putArray("features");
        ArrayNode line = null;
        RoadEdge last = null;
        for (RoadEdge e : found) {
            boolean continues = last != null && last.wayId() == e.wayId()
                    && last.segmentIndex() + 1 == e.segmentIndex() && last.second().equals(e.first());
            if (!continues) {
                line = GeoJson.lineFeature(features, e.wayId(), e.name(), e.highway());
                GeoJson.addPosition(line, e.first().lonDeg(), e.first().latDeg());
            }
            GeoJson.addPosition(line, e.second().lonDeg(), e.second().latDeg());
            last = e;
        }
        return HttpAnswer.json(200, out).withHeader("Cache-Control", "no-cache");
    }
}
