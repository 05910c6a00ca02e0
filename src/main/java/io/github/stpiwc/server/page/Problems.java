package io.github.stpiwc.server.page;

import io.github.stpiwc.server.HttpAnswer;
import io.github.stpiwc.server.HttpProblem;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * The client's mistakes the page's endpoints refuse: a 400 whose JSON body is
 * {@code {"error": "one line"}} (plus any fields that help, such as the bound passed), never a
 * stack trace or a path of the server's disk.
 */
final class Problems {

    /** The HTTP status of a request the client must change. */
    static final int BAD_REQUEST = 400;

    private Problems() {
    }

    /** A 400 saying {@code message}. */
    static HttpProblem badRequest(String message) {
        return badRequest(message, Map.of());
    }

    /** A 400 saying {@code message}, with more fields in the body. */
    static HttpProblem badRequest(String message, Map<String, Object> more) {
        Map<String, Object> body = new LinkedHashMap<>();
        body.put("error", message);
        body.putAll(more);
        return new HttpProblem(HttpAnswer.json(BAD_REQUEST, body).withHeader("Cache-Control", "no-store"));
    }
}
