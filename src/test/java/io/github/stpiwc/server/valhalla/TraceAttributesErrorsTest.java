package io.github.stpiwc.server.valhalla;

import static io.github.stpiwc.server.valhalla.ValhallaCalls.call;
import static io.github.stpiwc.server.valhalla.ValhallaCalls.post;
import static io.github.stpiwc.server.valhalla.ValhallaCalls.request;
import static io.github.stpiwc.server.valhalla.ValhallaCalls.tripShape;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.server.Endpoint;
import io.github.stpiwc.server.HttpAnswer;
import io.github.stpiwc.server.HttpProblem;
import io.github.stpiwc.server.ServeOptions;
import io.github.stpiwc.server.ServerContext;
import io.github.stpiwc.server.valhalla.ValhallaCalls.Answer;
import io.github.stpiwc.trajectory.TripOptions;
import java.time.Duration;
import java.util.List;
import org.junit.jupiter.api.Test;

/** What {@code /trace_attributes} refuses, each with Valhalla's error JSON and HTTP 400, thrown as {@link HttpProblem}. */
class TraceAttributesErrorsTest {

    private static final Endpoint ENDPOINT = TraceAttributes.endpoint(ValhallaCalls.context());

    /** Asserts the body is refused with Valhalla's error {@code code}, and returns the error's text. */
    private static String refused(String body, int code) {
        Answer a = call(ENDPOINT, post(body));
        JsonNode e = a.body();
        assertEquals(400, a.status(), e.toString());
        assertEquals(code, e.get("error_code").asInt(), e.toString());
        assertEquals(400, e.get("status_code").asInt());
        assertEquals("Bad Request", e.get("status").asText());
        assertEquals(List.of("error_code", "error", "status_code", "status"), List.copyOf(names(e)));
        return e.get("error").asText();
    }

    private static List<String> names(JsonNode o) {
        java.util.ArrayList<String> out = new java.util.ArrayList<>();
        o.fieldNames().forEachRemaining(out::add);
        return out;
    }

    private static ObjectNode point(double lat, double lon) {
        ObjectNode p = HttpAnswer.JSON.createObjectNode();
        p.put("lat", lat);
        p.put("lon", lon);
        return p;
    }

    @Test
    void aBodyThatIsNoJsonObjectIs100() {
        refused("this is not json", 100);
        refused("[1, 2]", 100);
        refused("{\"shape\": [{\"lat\": NaN, \"lon\": 1.5}], \"costing\": \"auto\"}", 100);
    }

    @Test
    void aRequestWithoutShapeIs114AndAnEmptyShapeToo() {
        ObjectNode r = HttpAnswer.JSON.createObjectNode();
        r.put("costing", "auto");
        assertTrue(refused(r.toString(), 114).contains("'shape' or 'encoded_polyline'"));
        r.putArray("shape");
        refused(r.toString(), 114);
        r.put("shape", "abc");
        refused(r.toString(), 114);
    }

    @Test
    void aShapePointOutOfRangeOrWithoutLongitudeOrNoObjectIs134() {
        ArrayNode shape = tripShape(false);
        shape.set(0, point(100, 1.5));
        refused(request(shape).toString(), 134);
        shape.set(0, HttpAnswer.JSON.createObjectNode().put("lat", 42.6));
        refused(request(shape).toString(), 134);
        shape.set(0, HttpAnswer.JSON.createObjectNode().put("lat", "x").put("lon", 1.5));
        refused(request(shape).toString(), 134);
        shape.set(0, HttpAnswer.JSON.getNodeFactory().numberNode(1));
        refused(request(shape).toString(), 134);
        ObjectNode poly = HttpAnswer.JSON.createObjectNode().put("encoded_polyline", "qgphpAg}p|A\u0001").put("costing", "auto");
        refused(poly.toString(), 134);
    }

    @Test
    void aCostingOtherThanAutoIs125AndNoCostingIs124() {
        ObjectNode r = request(tripShape(false));
        r.put("costing", "spaceship");
        assertEquals("No costing method found: 'spaceship'", refused(r.toString(), 125));
        r.put("costing", "bicycle");
        refused(r.toString(), 125);
        r.remove("costing");
        refused(r.toString(), 124);
        refused("", 124);
    }

    @Test
    void morePointsThanTheServerTakesIs153() {
        ServeOptions five = ServeOptions.defaults().withRequestLimits(5, ServeOptions.DEFAULT_MAX_BODY,
                Duration.ofSeconds(10), 4096);
        Endpoint small = TraceAttributes.endpoint(new ServerContext(ValhallaCalls.andorra(), MatchOptions.defaults(),
                TripOptions.defaults(), five));
        Answer a = call(small, post(request(tripShape(true)).toString()));
        assertEquals(400, a.status());
        assertEquals(153, a.body().get("error_code").asInt());
        assertEquals("Too many shape points: (21). The limit is 5", a.body().get("error").asText());
        ArrayNode four = HttpAnswer.JSON.createArrayNode();
        for (int i = 0; i < 4; i++) {
            four.add(tripShape(true).get(i));
        }
        assertEquals(200, call(small, post(request(four).toString())).status());
    }

    @Test
    void onePointIs123() {
        ArrayNode one = HttpAnswer.JSON.createArrayNode();
        one.add(tripShape(false).get(0));
        refused(request(one).toString(), 123);
    }

    @Test
    void aTraceOptionOutOfValhallasBoundsIs158AndAnUnknownShapeMatch445() {
        ObjectNode r = request(tripShape(false));
        r.putObject("trace_options").put("search_radius", 1000);
        refused(r.toString(), 158);
        r.putObject("trace_options").put("gps_accuracy", -1);
        refused(r.toString(), 158);
        r.remove("trace_options");
        r.put("shape_match", "teleport");
        refused(r.toString(), 445);
    }

    @Test
    void aTraceFarFromEveryRoadIs444ForMapSnapAnd443ForEdgeWalk() {
        ArrayNode sea = HttpAnswer.JSON.createArrayNode().add(point(10, 10)).add(point(10.001, 10.001));
        ObjectNode r = request(sea);
        r.put("shape_match", "map_snap");
        assertTrue(refused(r.toString(), 444).contains("map_snap algorithm"));
        r.put("shape_match", "edge_walk");
        refused(r.toString(), 443);
    }

    @Test
    void theHandlerThrowsHttpProblemForAClientsMistake() {
        HttpProblem p = assertThrows(HttpProblem.class, () -> ENDPOINT.handler().apply(post("{")));
        assertEquals(400, p.answer().status());
        assertTrue(p.answer().contentType().startsWith("application/json"));
    }
}
