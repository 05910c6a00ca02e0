package io.github.stpiwc.server.valhalla;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

/**
 * Valhalla's {@code filters}: {@code {"attributes": ["edge.way_id", …], "action": "include"}} keeps
 * only the attributes named, {@code "exclude"} drops them; without filters (or with another
 * action, which Valhalla ignores too) every attribute is sent. Attributes are named as Valhalla
 * names them ({@code edge.*}, {@code matched.*}, {@code shape}); {@code edge.length} also governs
 * {@code source_percent_along} and {@code target_percent_along}, as in Valhalla.
 */
final class AttributeFilter {

    /** Every attribute this endpoint can send. */
    static final List<String> KNOWN = List.of("edge.way_id", "edge.names", "edge.length", "edge.begin_shape_index",
            "edge.end_shape_index", "edge.begin_heading", "edge.end_heading", "edge.road_class",
            "edge.traversability", "edge.travel_mode", "edge.vehicle_type", "edge.forward", "shape",
            "matched.point", "matched.type", "matched.edge_index", "matched.distance_along_edge",
            "matched.distance_from_trace_point", "matched.begin_route_discontinuity",
            "matched.end_route_discontinuity");

    /** No filter: every attribute. */
    static final AttributeFilter ALL = new AttributeFilter(Set.of(), false);

    private final Set<String> named;
    private final boolean include;

    private AttributeFilter(Set<String> named, boolean include) {
        this.named = named;
        this.include = include;
    }

    /** The filter of a request's {@code filters} value; {@link #ALL} when it is absent or not understood. */
    static AttributeFilter of(JsonNode filters) {
        if (filters == null || !filters.isObject()) {
            return ALL;
        }
        String action = filters.path("action").asText("");
        JsonNode list = filters.path("attributes");
        if (!list.isArray() || !(action.equals("include") || action.equals("exclude"))) {
            return ALL;
        }
        Set<String> names = new HashSet<>();
        list.forEach(n -> names.add(n.asText()));
        return new AttributeFilter(names, action.equals("include"));
    }

    /** Whether an attribute ({@code edge.way_id}, {@code shape}, …) is sent. */
    boolean on(String attribute) {
        return include == named.contains(attribute);
    }

    /** Whether any attribute of a category ({@code matched.}) is sent: Valhalla leaves the list out when none is. */
    boolean anyOn(String prefix) {
        for (String a : KNOWN) {
            if (a.startsWith(prefix) && on(a)) {
                return true;
            }
        }
        return false;
    }
}
