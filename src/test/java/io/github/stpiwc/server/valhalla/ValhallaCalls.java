package io.github.stpiwc.server.valhalla;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.osm.LoadedNetwork;
import io.github.stpiwc.osm.RoadProfile;
import io.github.stpiwc.server.Endpoint;
import io.github.stpiwc.server.HttpAnswer;
import io.github.stpiwc.server.HttpCall;
import io.github.stpiwc.server.HttpProblem;
import io.github.stpiwc.server.ServeOptions;
import io.github.stpiwc.server.ServerContext;
import io.github.stpiwc.trajectory.TripOptions;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.URLEncoder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

/** The Andorra map and trip, and calls of the endpoint as the server makes them, for the tests of this package. */
final class ValhallaCalls {

    static final Path MAP = Path.of("src/test/resources/io/github/stpiwc/osm/andorra.osm.pbf");
    static final Path TRIP = Path.of("src/test/resources/io/github/stpiwc/osm/andorra_trip.csv");
    private static LoadedNetwork network;

    private ValhallaCalls() {
    }

    /** The Andorra map, read once for every test of the package. */
    static synchronized LoadedNetwork andorra() {
        if (network == null) {
            network = MapMatching.loadNetwork(MAP, RoadProfile.CAR);
        }
        return network;
    }

    /** A server context on the Andorra map with the default options. */
    static ServerContext context() {
        return new ServerContext(andorra(), MatchOptions.defaults(), TripOptions.defaults(), ServeOptions.defaults());
    }

    /** The trip's fixes as Valhalla's shape: {@code [{"lat", "lon", "time"}]}, times only when asked. */
    static ArrayNode tripShape(boolean times) {
        ArrayNode shape = HttpAnswer.JSON.createArrayNode();
        try {
            List<String> lines = Files.readAllLines(TRIP);
            for (String line : lines.subList(1, lines.size())) {
                String[] c = line.split(",");
                ObjectNode p = shape.addObject();
                p.put("lat", Double.parseDouble(c[1]));
                p.put("lon", Double.parseDouble(c[2]));
                if (times) {
                    p.put("time", Long.parseLong(c[0]));
                }
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return shape;
    }

    /** A request of a shape with costing auto. */
    static ObjectNode request(ArrayNode shape) {
        ObjectNode r = HttpAnswer.JSON.createObjectNode();
        r.set("shape", shape);
        r.put("costing", "auto");
        return r;
    }

    /** A POST of a body. */
    static HttpCall post(String body) {
        return new HttpCall("POST", "/trace_attributes", "/trace_attributes", Map.of(),
                body.getBytes(StandardCharsets.UTF_8), "application/json");
    }

    /** A GET with the request in {@code ?json=}. */
    static HttpCall get(String json) {
        return new HttpCall("GET", "/trace_attributes", "/trace_attributes?json="
                + URLEncoder.encode(json, StandardCharsets.UTF_8), Map.of("json", List.of(json)), new byte[0], "");
    }

    /**
     * The endpoint's answer to a call, an error thrown as {@link HttpProblem} taken as its answer, as
     * the server does: status and JSON body.
     */
    static Answer call(Endpoint endpoint, HttpCall call) {
        HttpAnswer a;
        try {
            a = endpoint.handler().apply(call);
        } catch (HttpProblem p) {
            a = p.answer();
        }
        try {
            return new Answer(a.status(), HttpAnswer.JSON.readTree(a.body()));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** A status and its JSON body. */
    record Answer(int status, JsonNode body) {
    }
}
