package io.github.stpiwc.server.valhalla;

import com.fasterxml.jackson.databind.node.ObjectNode;
import io.github.stpiwc.server.HttpAnswer;
import io.github.stpiwc.server.HttpProblem;

/**
 * Valhalla's error answer: {@code {"error_code": N, "error": "...", "status_code": 400, "status":
 * "Bad Request"}}, with the codes and texts of Valhalla 3.9 ({@code src/exceptions.cc}) for the
 * mistakes {@code /trace_attributes} refuses.
 */
final class ValhallaError {

    /** The body is not a JSON object. */
    static final int NOT_JSON = 100;
    /** Neither {@code shape} nor {@code encoded_polyline} holds points. */
    static final int NO_SHAPE = 114;
    /** Fewer than two points. */
    static final int TOO_FEW_POINTS = 123;
    /** No {@code costing}. */
    static final int NO_COSTING = 124;
    /** A {@code costing} this server has not. */
    static final int UNKNOWN_COSTING = 125;
    /** A shape point that is no object with a latitude and a longitude in range. */
    static final int BAD_SHAPE = 134;
    /** More points than the server takes. */
    static final int TOO_MANY_POINTS = 153;
    /** A trace option out of its bounds. */
    static final int TRACE_OPTION = 158;
    /** The shape does not follow the roads (edge walk). */
    static final int EDGE_WALK_FAILED = 443;
    /** No point could be matched. */
    static final int MAP_MATCH_FAILED = 444;
    /** A {@code shape_match} that is none of Valhalla's. */
    static final int BAD_SHAPE_MATCH = 445;

    private ValhallaError() {
    }

    /** Valhalla's text for a code, before any detail it appends. */
    static String text(int code) {
        return switch (code) {
            case NOT_JSON -> "Failed to parse json request";
            case NO_SHAPE -> "Insufficiently specified required parameter 'shape' or 'encoded_polyline'";
            case TOO_FEW_POINTS -> "Insufficient shape provided";
            case NO_COSTING -> "No edge/node costing provided";
            case UNKNOWN_COSTING -> "No costing method found";
            case BAD_SHAPE -> "Failed to parse shape";
            case TOO_MANY_POINTS -> "Too many shape points";
            case TRACE_OPTION -> "Input trace option is out of bounds";
            case EDGE_WALK_FAILED -> "Exact route match algorithm failed to find path";
            case MAP_MATCH_FAILED -> "Map Match algorithm failed to find path";
            case BAD_SHAPE_MATCH -> "Shape match algorithm specification in api request is incorrect. Please see "
                    + "documentation for valid shape_match input.";
            default -> throw new IllegalArgumentException("no Valhalla error " + code);
        };
    }

    /** The client's mistake {@code code}, answered with HTTP 400 and Valhalla's text. */
    static HttpProblem of(int code) {
        return of(code, "");
    }

    /**
     * The client's mistake {@code code}, answered with HTTP 400 and Valhalla's text followed by
     * {@code detail} (as Valhalla appends one: {@code ": 'bicycle'"}); empty for none.
     */
    static HttpProblem of(int code, String detail) {
        ObjectNode body = HttpAnswer.JSON.createObjectNode();
        body.put("error_code", code);
        body.put("error", text(code) + detail);
        body.put("status_code", 400);
        body.put("status", "Bad Request");
        return new HttpProblem(HttpAnswer.json(400, body));
    }
}
