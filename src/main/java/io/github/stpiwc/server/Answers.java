package io.github.stpiwc.server;

import java.io.PrintStream;
import java.util.LinkedHashMap;
import java.util.Map;

/** The answers every endpoint shares: errors in OSRM's shape ({@code code}, {@code message}), and a call run safely. */
public final class Answers {

    private Answers() {
    }

    /** An error answer: {@code {"code": code, "message": message}}. */
    public static HttpAnswer error(int status, String code, String message) {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("code", code);
        m.put("message", message);
        return HttpAnswer.json(status, m);
    }

    /**
     * Runs an endpoint on a call: a client's mistake ({@link HttpProblem}) gives its answer; anything
     * else is a 500 whose body says nothing of the code, the failure logged on the server's side.
     */
    static HttpAnswer of(Endpoint endpoint, HttpCall call, PrintStream log) {
        try {
            return endpoint.handler().apply(call);
        } catch (HttpProblem p) {
            return p.answer();
        } catch (OutOfMemoryError e) {
            return error(503, "TooBusy", "the server ran short of memory for this request; send fewer points")
                    .withHeader("Retry-After", "5");
        } catch (RuntimeException | StackOverflowError e) {
            if (log != null) {
                log.println("internal error answering " + endpoint.name() + ": " + e);
                e.printStackTrace(log);
            }
            return error(500, "InternalError", "the server could not answer this request; its log says why");
        }
    }

    /** A value quoted for a message, cut at 80 characters, control characters replaced. */
    public static String quote(String s) {
        String c = clean(s);
        return "'" + (c.length() > 80 ? c.substring(0, 80) + "…" : c) + "'";
    }

    /** A text with its control characters replaced by '?', so that it cannot forge a line. */
    public static String clean(String s) {
        StringBuilder b = new StringBuilder(Math.min(s.length(), 200));
        for (int i = 0; i < s.length() && i < 200; i++) {
            char ch = s.charAt(i);
            b.append(Character.isISOControl(ch) ? '?' : ch);
        }
        return b.toString();
    }
}
