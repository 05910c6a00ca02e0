package io.github.stpiwc.server.osrm;

import com.fasterxml.jackson.databind.JsonNode;
import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.network.RoadNode;
import java.util.HashMap;
import java.util.Map;

/**
 * The OSM node pair under each tracepoint of a match answer with {@code annotations=nodes}, and the
 * class of a disagreement between two answers' pairs, by the segments of our map.
 */
final class NodePairs {

    /** An OSM node pair in travel order. */
    record Pair(long a, long b) {
        Pair reversed() {
            return new Pair(b, a);
        }

        Pair unordered() {
            return a <= b ? this : reversed();
        }
    }

    private final Map<Pair, RoadEdge> segments = new HashMap<>();
    private final Map<Long, RoadNode> nodes = new HashMap<>();

    NodePairs(RoadNetwork network) {
        for (RoadNode n : network.nodes()) {
            nodes.put(n.osmId(), n);
        }
        for (RoadEdge e : network.edges()) {
            segments.put(new Pair(e.first().osmId(), e.second().osmId()).unordered(), e);
        }
    }

    /**
     * Per tracepoint of an answer with {@code annotations=nodes}, the OSM node pair it is matched on:
     * the first pair of the leg its waypoint starts, or for the last waypoint of a matching the last
     * pair of the leg before; null where it is not matched or not a waypoint.
     */
    static Pair[] of(JsonNode answer) {
        JsonNode tps = answer.get("tracepoints");
        Pair[] out = new Pair[tps.size()];
        for (int i = 0; i < tps.size(); i++) {
            JsonNode tp = tps.get(i);
            if (tp == null || tp.isNull() || tp.get("waypoint_index").isNull()) {
                continue;
            }
            int w = tp.get("waypoint_index").asInt();
            JsonNode legs = answer.get("matchings").get(tp.get("matchings_index").asInt()).get("legs");
            if (w < legs.size()) {
                JsonNode nodes = legs.get(w).get("annotation").get("nodes");
                out[i] = new Pair(nodes.get(0).asLong(), nodes.get(1).asLong());
            } else if (w == legs.size() && w > 0) {
                JsonNode nodes = legs.get(w - 1).get("annotation").get("nodes");
                int n = nodes.size();
                out[i] = new Pair(nodes.get(n - 2).asLong(), nodes.get(n - 1).asLong());
            }
        }
        return out;
    }

    /** Within this of the node two segments share, a snapped point is "at" that node [m]. */
    static final double AT_NODE_M = 5;

    /** The class of a tracepoint's outcome: agreeing, or how ours and OSRM's differ. */
    String classify(Pair ours, Pair theirs, JsonNode ourTp, JsonNode theirTp) {
        boolean ourNull = ourTp == null || ourTp.isNull();
        boolean theirNull = theirTp == null || theirTp.isNull();
        if (ourNull && theirNull) {
            return "both null";
        }
        if (ourNull) {
            return "ours null, OSRM matched";
        }
        if (theirNull) {
            return "OSRM null, ours matched";
        }
        if (ours == null || theirs == null) {
            return (ours == null ? "ours" : "OSRM's") + " matched with no leg to read a pair from";
        }
        if (ours.equals(theirs)) {
            return "agree";
        }
        if (ours.equals(theirs.reversed())) {
            return "same segment, opposite direction";
        }
        RoadEdge e = segments.get(ours.unordered());
        RoadEdge f = segments.get(theirs.unordered());
        if (f == null) {
            return "OSRM's pair is no segment of our map";
        }
        if (e == null) {
            return "our pair is no segment of our map";
        }
        Long shared = ours.a() == theirs.a() || ours.a() == theirs.b() ? Long.valueOf(ours.a())
                : ours.b() == theirs.a() || ours.b() == theirs.b() ? Long.valueOf(ours.b()) : null;
        String where = "";
        if (shared != null) {
            RoadNode n = nodes.get(shared);
            boolean near = metres(ourTp.get("location"), n) <= AT_NODE_M && metres(theirTp.get("location"), n) <= AT_NODE_M;
            where = near ? ", both within " + (int) AT_NODE_M + " m of the node they share"
                    : ", farther than " + (int) AT_NODE_M + " m from the node they share";
        }
        if (e.wayId() == f.wayId()) {
            return (Math.abs(e.segmentIndex() - f.segmentIndex()) == 1 ? "same way, neighbouring segment"
                    : "same way, further along") + where;
        }
        if (shared != null) {
            return "junction: segments of two ways" + where;
        }
        if (!e.name().isEmpty() && e.name().equals(f.name())) {
            return "another way of the same name";
        }
        return "another road";
    }

    static double metres(JsonNode lonLat, RoadNode n) {
        return LocalFrame.distanceM(lonLat.get(1).asDouble(), lonLat.get(0).asDouble(), n.latDeg(), n.lonDeg());
    }
}
