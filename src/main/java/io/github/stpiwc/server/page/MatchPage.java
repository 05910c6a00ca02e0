package io.github.stpiwc.server.page;

import io.github.stpiwc.server.Endpoint;
import io.github.stpiwc.server.ServerContext;
import java.util.List;
import java.util.Set;
import java.util.regex.Pattern;

/**
 * A page to see a match, served by {@code stp-iwc serve}: drop a trip (GPX or CSV), or paste
 * {@code lon,lat} lines, and see its fixes, the route matched and each fix's snapped point drawn
 * over the map's roads. Its endpoints:
 * <ul>
 * <li>{@code GET /}, {@code GET /page.js}, {@code GET /page.css}: the page ({@link PageAssets});</li>
 * <li>{@code GET /v1/map}: the map's box and size; {@code GET /v1/roads?bbox=…}: its roads in a box as
 * GeoJSON, at most {@link MapRoads#MAX_SEGMENTS} segments ({@link MapRoads});</li>
 * <li>{@code POST /v1/trips/match}: a trip matched ({@link TripMatch}, {@link MatchJson}).</li>
 * </ul>
 */
public final class MatchPage {

    private MatchPage() {
    }

    /** The page's endpoints on a server's map and limits. */
    public static List<Endpoint> endpoints(ServerContext ctx) {
        return endpoints(ctx, MapRoads.MAX_SEGMENTS);
    }

    /**
     * The same, with another bound on the road segments one roads answer may carry [1].
     *
     * @param maxSegments at least 1
     */
    public static List<Endpoint> endpoints(ServerContext ctx, int maxSegments) {
        if (maxSegments < 1) {
            throw new IllegalArgumentException("maxSegments must be at least 1, got " + maxSegments);
        }
        PageAssets assets = new PageAssets();
        MapRoads roads = new MapRoads(ctx, maxSegments);
        TripMatch match = new TripMatch(ctx);
        Set<String> get = Set.of("GET");
        return List.of(
                new Endpoint("page", get, Pattern.compile("/"), assets::page),
                new Endpoint("page-script", get, Pattern.compile("/page\\.js"), assets::script),
                new Endpoint("page-style", get, Pattern.compile("/page\\.css"), assets::style),
                new Endpoint("map", get, Pattern.compile("/v1/map"), roads::map),
                new Endpoint("roads", get, Pattern.compile("/v1/roads"), roads::roads),
                new Endpoint("trip-match", Set.of("POST"), Pattern.compile("/v1/trips/match"), match::answer));
    }
}
