package io.github.stpiwc.server;

import java.util.Set;
import java.util.function.Function;
import java.util.regex.Pattern;

/**
 * One route of the server: the methods and paths it answers, and the function that answers.
 *
 * @param name    its name in the access log and {@code /metrics} ({@code match}, {@code health}, …)
 * @param methods the HTTP methods it takes
 * @param path    the paths it answers, matched whole against the decoded path
 * @param handler the answer to a call; it may throw {@link HttpProblem} for a client's mistake
 */
public record Endpoint(String name, Set<String> methods, Pattern path, Function<HttpCall, HttpAnswer> handler) {

    public Endpoint {
        methods = Set.copyOf(methods);
    }

    /** Whether a path is this endpoint's, whatever the method. */
    public boolean answers(String decodedPath) {
        return path.matcher(decodedPath).matches();
    }
}
