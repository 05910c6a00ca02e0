package io.github.stpiwc.server.valhalla;

import static io.github.stpiwc.server.valhalla.ValhallaCalls.call;
import static io.github.stpiwc.server.valhalla.ValhallaCalls.post;
import static io.github.stpiwc.server.valhalla.ValhallaCalls.request;
import static io.github.stpiwc.server.valhalla.ValhallaCalls.tripShape;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.server.Endpoint;
import io.github.stpiwc.server.HttpAnswer;
import io.github.stpiwc.server.valhalla.ValhallaCalls.Answer;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** {@code /trace_attributes} on the Andorra map and trip: the answer's parts agree with each other and with the road. */
class TraceAttributesTest {

    private static final Endpoint ENDPOINT = TraceAttributes.endpoint(ValhallaCalls.context());

    private static JsonNode ok(ObjectNode req) {
        Answer a = call(ENDPOINT, post(req.toString()));
        assertEquals(200, a.status(), a.body().toString());
        return a.body();
    }

    /** Distance from a point to the polyline of shape points from..to [m]. */
    private static double toShapeM(List<double[]> shape, int from, int to, double lat, double lon) {
        LocalFrame f = LocalFrame.at(lat, lon);
        double best = Double.POSITIVE_INFINITY;
        for (int i = from; i < to; i++) {
            double ax = f.x(shape.get(i)[1]);
            double ay = f.y(shape.get(i)[0]);
            double bx = f.x(shape.get(i + 1)[1]);
            double by = f.y(shape.get(i + 1)[0]);
            double len2 = (bx - ax) * (bx - ax) + (by - ay) * (by - ay);
            double u = len2 == 0 ? 0 : Math.max(0, Math.min(1, -(ax * (bx - ax) + ay * (by - ay)) / len2));
            best = Math.min(best, Math.hypot(ax + u * (bx - ax), ay + u * (by - ay)));
        }
        return best;
    }

    private static double lengthM(List<double[]> shape, int from, int to) {
        double sum = 0;
        for (int i = from; i < to; i++) {
            sum += LocalFrame.distanceM(shape.get(i)[0], shape.get(i)[1], shape.get(i + 1)[0], shape.get(i + 1)[1]);
        }
        return sum;
    }

    @Test
    void everyMatchedPointLiesOnTheShapeOfItsOwnEdge() {
        JsonNode a = ok(request(tripShape(true)));
        List<double[]> shape = Polyline6.decode(a.get("shape").asText());
        JsonNode edges = a.get("edges");
        assertEquals(21, a.get("matched_points").size());
        for (JsonNode p : a.get("matched_points")) {
            assertEquals("matched", p.get("type").asText().replace("interpolated", "matched"));
            int k = p.get("edge_index").asInt();
            assertTrue(k >= 0 && k < edges.size(), "edge index " + k + " of " + edges.size());
            JsonNode e = edges.get(k);
            double off = toShapeM(shape, e.get("begin_shape_index").asInt(), e.get("end_shape_index").asInt(),
                    p.get("lat").asDouble(), p.get("lon").asDouble());
            assertTrue(off < 0.5, "point " + p + " lies " + off + " m from its edge");
            double along = p.get("distance_along_edge").asDouble();
            assertTrue(along >= 0 && along <= 1, "a fraction of the edge: " + along);
            assertTrue(p.get("distance_from_trace_point").asDouble() < 30, p.toString());
        }
    }

    @Test
    void edgesChainAlongTheShapeFromItsFirstPointToItsLast() {
        JsonNode a = ok(request(tripShape(false)));
        int shapePoints = Polyline6.decode(a.get("shape").asText()).size();
        JsonNode edges = a.get("edges");
        assertEquals(0, edges.get(0).get("begin_shape_index").asInt());
        assertEquals(shapePoints - 1, edges.get(edges.size() - 1).get("end_shape_index").asInt());
        for (int i = 0; i < edges.size(); i++) {
            JsonNode e = edges.get(i);
            assertTrue(e.get("begin_shape_index").asInt() < e.get("end_shape_index").asInt(), e.toString());
            if (i > 0) {
                assertEquals(edges.get(i - 1).get("end_shape_index").asInt(), e.get("begin_shape_index").asInt());
            }
        }
        assertTrue(edges.get(0).has("source_percent_along"));
        assertTrue(edges.get(edges.size() - 1).has("target_percent_along"));
    }

    @Test
    void edgeLengthsAreTheShapeInKilometresOrMiles() {
        ObjectNode req = request(tripShape(true));
        JsonNode km = ok(req);
        List<double[]> shape = Polyline6.decode(km.get("shape").asText());
        double sum = 0;
        for (JsonNode e : km.get("edges")) {
            double m = lengthM(shape, e.get("begin_shape_index").asInt(), e.get("end_shape_index").asInt());
            assertEquals(m / 1000, e.get("length").asDouble(), 0.0015, e.toString());
            sum += e.get("length").asDouble();
        }
        assertEquals(lengthM(shape, 0, shape.size() - 1) / 1000, sum, 0.003);
        assertEquals("kilometers", km.get("units").asText());
        req.put("units", "miles");
        JsonNode mi = ok(req);
        assertEquals("miles", mi.get("units").asText());
        assertEquals(km.get("edges").get(1).get("length").asDouble() / 1.609344,
                mi.get("edges").get(1).get("length").asDouble(), 0.0015);
    }

    @Test
    void theTripDrivesTheMainRoadThenTheSecondaryOneAsValhallaDoes() {
        JsonNode a = ok(request(tripShape(true)));
        List<Long> ways = new ArrayList<>();
        a.get("edges").forEach(e -> ways.add(e.get("way_id").asLong()));
        assertEquals(List.of(177526454L, 23857247L), ways);
        assertEquals("Carretera General", a.get("edges").get(0).get("names").get(0).asText());
        assertFalse(a.get("edges").get(1).has("names"), "a way without a name has no names");
        assertFalse(a.get("edges").get(0).get("forward").asBoolean());
        assertEquals("primary", a.get("edges").get(0).get("road_class").asText());
        assertEquals(0, a.get("alternate_paths").size());
    }

    @Test
    void aPointWithinTheLeastMoveOfTheLastOneIsInterpolatedUnlessTheDistanceIsZero() {
        ObjectNode req = request(tripShape(true));
        JsonNode a = ok(req);
        assertEquals("interpolated", a.get("matched_points").get(12).get("type").asText(), "2 m after point 11");
        req.putObject("trace_options").put("interpolation_distance", 0);
        for (JsonNode p : ok(req).get("matched_points")) {
            assertEquals("matched", p.get("type").asText());
        }
    }

    @Test
    void anEncodedPolylineAndAGetWithJsonAnswerAsTheShapeDoes() {
        JsonNode byShape = ok(request(tripShape(false)));
        List<double[]> pts = new ArrayList<>();
        tripShape(false).forEach(p -> pts.add(new double[] {p.get("lat").asDouble(), p.get("lon").asDouble()}));
        ObjectNode poly = HttpAnswer.JSON.createObjectNode();
        poly.put("encoded_polyline", Polyline6.encode(pts));
        poly.put("costing", "auto");
        assertEquals(byShape.get("edges"), ok(poly).get("edges"));
        Answer got = call(ENDPOINT, ValhallaCalls.get(request(tripShape(false)).toString()));
        assertEquals(200, got.status());
        assertEquals(byShape, got.body());
    }

    @Test
    void theMatchedShapeWalksAsAnEdgeWalkWithoutMatchedPointsAndTheRawTraceDoesNot() {
        JsonNode matched = ok(request(tripShape(false)));
        ObjectNode walk = HttpAnswer.JSON.createObjectNode();
        walk.put("encoded_polyline", matched.get("shape").asText());
        walk.put("costing", "auto");
        walk.put("shape_match", "edge_walk");
        JsonNode walked = ok(walk);
        assertFalse(walked.has("matched_points"), "Valhalla's edge walk has no matched points");
        assertEquals(matched.get("edges").size(), walked.get("edges").size());
        ObjectNode raw = request(tripShape(false));
        raw.put("shape_match", "edge_walk");
        Answer a = call(ENDPOINT, post(raw.toString()));
        assertEquals(400, a.status());
        assertEquals(443, a.body().get("error_code").asInt());
        raw.put("shape_match", "walk_or_snap");
        assertTrue(ok(raw).has("matched_points"), "a raw GPS trace through a junction falls back to map matching");
    }

    @Test
    void aFewFixesOnOneEdgeWalkItAsInValhalla() {
        ArrayNode all = tripShape(true);
        ArrayNode five = HttpAnswer.JSON.createArrayNode();
        for (int i = 0; i < 5; i++) {
            five.add(all.get(i));
        }
        JsonNode a = ok(request(five));
        assertFalse(a.has("matched_points"), "no graph node to pass, the lengths agree: the walk holds");
        assertEquals(1, a.get("edges").size());
        five.add(all.get(5));
        assertTrue(ok(request(five)).has("matched_points"), "the sixth crosses a junction no fix lies on");
    }

    @Test
    void aGapWiderThanTheBreakageDistanceBreaksTheRouteAndFlagsBothSides() {
        ArrayNode all = tripShape(true);
        ArrayNode six = HttpAnswer.JSON.createArrayNode();
        for (int i : new int[] {0, 1, 2, 18, 19, 20}) {
            six.add(all.get(i));
        }
        ObjectNode req = request(six);
        req.putObject("trace_options").put("breakage_distance", 50);
        JsonNode a = ok(req);
        JsonNode mp = a.get("matched_points");
        assertTrue(mp.get(2).get("begin_route_discontinuity").asBoolean(), mp.toString());
        assertTrue(mp.get(3).get("end_route_discontinuity").asBoolean(), mp.toString());
        assertFalse(mp.get(1).has("begin_route_discontinuity"));
        JsonNode edges = a.get("edges");
        JsonNode before = edges.get(mp.get(2).get("edge_index").asInt());
        JsonNode after = edges.get(mp.get(3).get("edge_index").asInt());
        assertEquals(before.get("end_shape_index").asInt() + 1, after.get("begin_shape_index").asInt(),
                "the shape runs on from one part to the next");
        assertTrue(before.has("target_percent_along") && after.has("source_percent_along"));
    }

    @Test
    void aPointWithNoRoadInReachIsUnmatchedAndKeepsItsOwnPosition() {
        ArrayNode shape = tripShape(false);
        ObjectNode far = HttpAnswer.JSON.createObjectNode();
        far.put("lat", 42.5);
        far.put("lon", 1.9);
        shape.insert(5, far);
        JsonNode p = ok(request(shape)).get("matched_points").get(5);
        assertEquals("unmatched", p.get("type").asText());
        assertEquals(42.5, p.get("lat").asDouble());
        assertFalse(p.has("edge_index"));
    }

    @Test
    void anIncludeFilterKeepsOnlyTheAttributesItNames() {
        ObjectNode req = request(tripShape(true));
        ObjectNode filters = req.putObject("filters");
        filters.putArray("attributes").add("edge.way_id").add("matched.type");
        filters.put("action", "include");
        JsonNode a = ok(req);
        assertFalse(a.has("shape"));
        assertEquals(List.of("way_id"), names(a.get("edges").get(0)));
        assertEquals(List.of("type"), names(a.get("matched_points").get(0)));
        filters.put("action", "exclude");
        JsonNode b = ok(req);
        assertFalse(b.get("edges").get(0).has("way_id"));
        assertTrue(b.get("edges").get(0).has("length"));
    }

    private static List<String> names(JsonNode o) {
        List<String> out = new ArrayList<>();
        o.fieldNames().forEachRemaining(out::add);
        return out;
    }

    @Test
    void theTraceOptionsSetTpsRadiusSigmaAndLeastMoveAndTheRestComeFromTheServer() {
        ObjectNode req = request(tripShape(true));
        req.putObject("trace_options").put("search_radius", 30).put("gps_accuracy", 40).put("interpolation_distance", 2);
        TraceRequest r = TraceRequest.read(post(req.toString()), 100);
        var tp = TraceAttributes.options(io.github.stpiwc.api.MatchOptions.defaults(), r).tp();
        assertEquals(40, tp.radiusM(), "widened to the GPS accuracy as Meili widens it");
        assertEquals(40, tp.sigmaM());
        assertEquals(2, tp.minMoveM());
        assertTrue(tp.offline());
        var defaults = TraceAttributes.options(io.github.stpiwc.api.MatchOptions.defaults(),
                TraceRequest.read(post(request(tripShape(true)).toString()), 100)).tp();
        assertEquals(io.github.stpiwc.tp.TpParameters.defaults().radiusM(), defaults.radiusM());
        assertEquals(TraceRequest.DEFAULT_BREAKAGE_M, r.breakageM());
    }
}
