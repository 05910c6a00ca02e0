package io.github.stpiwc.server.osrm;

import com.fasterxml.jackson.databind.JsonNode;
import io.github.stpiwc.server.Answers;
import io.github.stpiwc.server.HttpAnswer;
import io.github.stpiwc.server.HttpCall;
import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;

/**
 * The JSON body of a {@code POST /match/v1/{profile}}, as OSRM 26 takes it: {@code coordinates} as
 * {@code [[lon, lat], …]} or a polyline string, and the options as keys, each of the JSON type OSRM
 * checks; read into the options' URL text, so that GET and POST are checked alike after it.
 */
final class OsrmBody {

    private OsrmBody() {
    }

    /** The options of a POST's JSON body into {@code options}, as their URL text; returns the coordinates' text. */
    static String read(HttpCall call, Map<String, String> options) {
        JsonNode root;
        try {
            root = HttpAnswer.JSON.readTree(call.body());
        } catch (com.fasterxml.jackson.core.JsonProcessingException e) {
            throw OsrmErrors.invalidQuery("the body is not JSON: " + Answers.clean(String.valueOf(e.getOriginalMessage())));
        } catch (IOException e) {
            throw OsrmErrors.invalidQuery("the body could not be read as JSON");
        }
        if (root == null || !root.isObject()) {
            throw OsrmErrors.invalidQuery("the body must be a JSON object with 'coordinates' and the options as keys");
        }
        JsonNode c = root.get("coordinates");
        if (c == null) {
            throw OsrmErrors.invalidQuery("the body has no 'coordinates'");
        }
        String coordinates;
        if (c.isTextual()) {
            coordinates = c.asText();
            if (!coordinates.startsWith("polyline(") && !coordinates.startsWith("polyline6(")) {
                throw OsrmErrors.invalidQuery("coordinates string must be of the form polyline(...) or polyline6(...)");
            }
        } else if (c.isArray()) {
            List<String> pairs = new ArrayList<>();
            for (JsonNode p : c) {
                if (!p.isArray() || p.size() != 2 || !p.get(0).isNumber() || !p.get(1).isNumber()) {
                    throw OsrmErrors.invalidQuery("each coordinate must be an array of two numbers [longitude, latitude] (coordinate "
                            + pairs.size() + ")");
                }
                pairs.add(p.get(0).asText() + "," + p.get(1).asText());
            }
            coordinates = String.join(";", pairs);
        } else {
            throw OsrmErrors.invalidQuery("'coordinates' must be an array of [longitude, latitude] or a polyline string");
        }
        root.fields().forEachRemaining(e -> {
            if (!e.getKey().equals("coordinates")) {
                options.put(e.getKey(), text(e.getKey(), e.getValue()));
            }
        });
        return coordinates;
    }

    /** The JSON type each option of a POST body must have, as OSRM 26 checks it. */
    private enum BodyType { BOOLEAN, STRING, INTEGERS, RADIUSES, ANNOTATIONS }

    private static final Map<String, BodyType> BODY_TYPES = Map.of("tidy", BodyType.BOOLEAN, "steps", BodyType.BOOLEAN,
            "generate_hints", BodyType.BOOLEAN, "gaps", BodyType.STRING, "geometries", BodyType.STRING,
            "overview", BodyType.STRING, "variant", BodyType.STRING, "timestamps", BodyType.INTEGERS,
            "waypoints", BodyType.INTEGERS, "radiuses", BodyType.RADIUSES);

    /**
     * A body option as its URL text, once its JSON type is checked: a list joined by ';' (annotations
     * by ','), a scalar as written, a null or {@code "unlimited"} radius as an empty one.
     */
    private static String text(String key, JsonNode v) {
        BodyType type = key.equals("annotations") ? BodyType.ANNOTATIONS : BODY_TYPES.get(key);
        if (type == null) {
            return v.isValueNode() ? v.asText() : v.toString();
        }
        switch (type) {
            case BOOLEAN -> {
                if (!v.isBoolean()) {
                    throw OsrmErrors.invalidQuery(key + " must be a boolean");
                }
                return v.asText();
            }
            case STRING -> {
                if (!v.isTextual()) {
                    throw OsrmErrors.invalidQuery(key + " must be a string");
                }
                return v.asText();
            }
            case ANNOTATIONS -> {
                if (v.isBoolean()) {
                    return v.asText();
                }
                if (!v.isArray()) {
                    throw OsrmErrors.invalidQuery("annotations must be a boolean or an array of strings");
                }
            }
            default -> {
                if (!v.isArray()) {
                    throw OsrmErrors.invalidQuery(key + " must be an array");
                }
            }
        }
        List<String> parts = new ArrayList<>();
        for (JsonNode x : v) {
            boolean ok = switch (type) {
                case INTEGERS -> x.isIntegralNumber() && x.asLong() >= 0;
                case RADIUSES -> x.isNull() || x.isNumber() || (x.isTextual() && x.asText().equals("unlimited"));
                default -> x.isTextual();
            };
            if (!ok) {
                throw OsrmErrors.invalidQuery(key + (type == BodyType.INTEGERS ? " entries must be non-negative integers"
                        : type == BodyType.RADIUSES ? ": each radius must be null, a number or \"unlimited\""
                        : " must be an array of strings"));
            }
            parts.add(x.isNull() ? "" : x.asText());
        }
        return String.join(key.equals("annotations") ? "," : ";", parts);
    }
}
