package io.github.stpiwc.server;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.charset.StandardCharsets;
import java.util.Map;

/**
 * The answer to one {@link HttpCall}: status, body and headers, and how many points it matched (for
 * the access log and {@code /metrics}).
 *
 * @param status      the HTTP status
 * @param contentType the body's media type
 * @param body        the body
 * @param headers     extra headers, such as {@code Retry-After}
 * @param points      fixes matched to answer it; 0 when it matched none
 */
public record HttpAnswer(int status, String contentType, byte[] body, Map<String, String> headers, int points) {

    /** Jackson, as every endpoint writes JSON: thread-safe once configured. */
    public static final ObjectMapper JSON = new ObjectMapper();

    public HttpAnswer {
        headers = Map.copyOf(headers);
    }

    /** A JSON answer of a tree or record Jackson writes. */
    public static HttpAnswer json(int status, Object value) {
        return json(status, value, 0);
    }

    /** A JSON answer that matched {@code points} fixes. */
    public static HttpAnswer json(int status, Object value, int points) {
        try {
            return new HttpAnswer(status, "application/json; charset=utf-8", JSON.writeValueAsBytes(value), Map.of(),
                    points);
        } catch (JsonProcessingException e) {
            throw new IllegalStateException("cannot write the answer as JSON", e);
        }
    }

    /** A plain-text answer. */
    public static HttpAnswer text(int status, String contentType, String body) {
        return new HttpAnswer(status, contentType, body.getBytes(StandardCharsets.UTF_8), Map.of(), 0);
    }

    /** The same answer with one more header. */
    public HttpAnswer withHeader(String name, String value) {
        Map<String, String> h = new java.util.LinkedHashMap<>(headers);
        h.put(name, value);
        return new HttpAnswer(status, contentType, body, h, points);
    }
}
