package io.github.stpiwc.server.page;

import io.github.stpiwc.server.Answers;
import io.github.stpiwc.server.HttpAnswer;
import io.github.stpiwc.server.HttpProblem;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * The client's mistakes the page's endpoints refuse: a 400 in the server's error shape
 * ({@link Answers#error}: {@code {"code": …, "message": "one line"}}, plus any fields that help, such
 * as the bound passed), never a stack trace or a path of the server's disk.
 */
final class Problems {

    /** A parameter of the query is missing or wrong. */
    static final String INVALID_QUERY = "InvalidQuery";
    /** The body cannot be read as a trip. */
    static final String INVALID_INPUT = "InvalidInput";
    /** The request asks more than one answer carries: more road segments or fixes than the bound. */
    static final String TOO_BIG = "TooBig";

    private Problems() {
    }

    /** A 400 of {@code code} saying {@code message}. */
    static HttpProblem badRequest(String code, String message) {
        return badRequest(code, message, Map.of());
    }

    /** A 400 of {@code code} saying {@code message}, with more fields in the body. */
    static HttpProblem badRequest(String code, String message, Map<String, Object> more) {
        Map<String, Object> body = new LinkedHashMap<>();
        body.put("code", code);
        body.put("message", message);
        body.putAll(more);
        return new HttpProblem(HttpAnswer.json(400, body).withHeader("Cache-Control", "no-store"));
    }
}
