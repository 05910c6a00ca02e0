package io.github.stpiwc.server;

/**
 * A request the server will not answer as asked, and the answer it gets instead: thrown by an
 * endpoint for a client's mistake, turned into its {@link #answer()} by the server. It carries no
 * stack trace: it is no internal error.
 */
public final class HttpProblem extends RuntimeException {

    private final transient HttpAnswer answer;

    public HttpProblem(HttpAnswer answer) {
        super("HTTP " + answer.status(), null, false, false);
        this.answer = answer;
    }

    /** The answer the client gets. */
    public HttpAnswer answer() {
        return answer;
    }
}
