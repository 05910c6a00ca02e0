package io.github.stpiwc.server.page;

import com.fasterxml.jackson.databind.JsonNode;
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
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The Andorra map of the test resources as a server's context, read once for every test of the
 * page, and calls to the page's endpoints routed as the server routes them (path, then method), an
 * {@link HttpProblem} turned into its answer as the server turns it.
 */
final class Andorra {

    static final Path MAP = Path.of("src/test/resources/io/github/stpiwc/osm/andorra.osm.pbf");
    static final Path TRIP = Path.of("src/test/resources/io/github/stpiwc/osm/andorra_trip.csv");

    private static LoadedNetwork map;

    private Andorra() {
    }

    /** The map, read on first use. */
    static synchronized LoadedNetwork map() {
        if (map == null) {
            map = MapMatching.loadNetwork(MAP, RoadProfile.CAR);
        }
        return map;
    }

    /** The context {@code serve} would give with its defaults. */
    static ServerContext context() {
        return context(ServeOptions.defaults());
    }

    static ServerContext context(ServeOptions limits) {
        return new ServerContext(map(), MatchOptions.defaults(), TripOptions.defaults(), limits);
    }

    /** A GET with a query of single values (given as name, value, name, value …). */
    static HttpAnswer get(List<Endpoint> endpoints, String path, String... query) {
        return call(endpoints, "GET", path, new byte[0], "", query);
    }

    /** A POST of {@code body}. */
    static HttpAnswer post(List<Endpoint> endpoints, String path, String body, String... query) {
        return call(endpoints, "POST", path, body.getBytes(StandardCharsets.UTF_8), "text/plain", query);
    }

    static HttpAnswer call(List<Endpoint> endpoints, String method, String path, byte[] body, String type,
                           String... query) {
        Map<String, List<String>> q = new LinkedHashMap<>();
        for (int i = 0; i + 1 < query.length; i += 2) {
            q.put(query[i], List.of(query[i + 1]));
        }
        HttpCall call = new HttpCall(method, path, path, q, body, type);
        for (Endpoint e : endpoints) {
            if (e.answers(path) && e.methods().contains(method)) {
                try {
                    return e.handler().apply(call);
                } catch (HttpProblem p) {
                    return p.answer();
                }
            }
        }
        throw new AssertionError("no endpoint answers " + method + " " + path);
    }

    /** The answer's body as JSON. */
    static JsonNode json(HttpAnswer a) {
        try {
            return HttpAnswer.JSON.readTree(a.body());
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
