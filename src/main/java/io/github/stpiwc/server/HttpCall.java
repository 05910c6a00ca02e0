package io.github.stpiwc.server;

import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.Map;

/**
 * One HTTP request as an endpoint sees it: read whole, its body within {@code --max-body}, its query
 * decoded. Endpoints are functions of a call to an {@link HttpAnswer}, so they are tested without a
 * socket.
 *
 * @param method      the HTTP method, upper case
 * @param path        the path, percent-decoded ({@code /match/v1/driving/7.5,42.5;7.6,42.5})
 * @param rawPath     the path as sent, not decoded
 * @param query       the query's parameters in order of their first appearance, each with its values
 * @param body        the request body; empty when none
 * @param contentType the {@code Content-Type} header; empty when none
 */
public record HttpCall(String method, String path, String rawPath, Map<String, List<String>> query, byte[] body,
                       String contentType) {

    /** The body as UTF-8 text. */
    public String bodyText() {
        return new String(body, StandardCharsets.UTF_8);
    }

    /** The first value of a query parameter, or {@code null} when absent. */
    public String param(String name) {
        List<String> v = query.get(name);
        return v == null || v.isEmpty() ? null : v.get(0);
    }
}
