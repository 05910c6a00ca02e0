package io.github.stpiwc.server.osrm;

import io.github.stpiwc.server.Answers;
import io.github.stpiwc.server.HttpProblem;

/** OSRM's error answers: HTTP 400 and a {@code code} of OSRM's with a message naming the problem. */
final class OsrmErrors {

    private OsrmErrors() {
    }

    static HttpProblem invalidUrl(String message) {
        return fail("InvalidUrl", message);
    }

    static HttpProblem invalidQuery(String message) {
        return fail("InvalidQuery", message);
    }

    static HttpProblem invalidValue(String message) {
        return fail("InvalidValue", message);
    }

    static HttpProblem invalidOptions(String message) {
        return fail("InvalidOptions", message);
    }

    static HttpProblem tooBig(String message) {
        return fail("TooBig", message);
    }

    static HttpProblem noSegment(String message) {
        return fail("NoSegment", message);
    }

    static HttpProblem noMatch(String message) {
        return fail("NoMatch", message);
    }

    static HttpProblem fail(String code, String message) {
        return new HttpProblem(Answers.error(400, code, message));
    }
}
