package io.github.stpiwc.server.live;

import com.fasterxml.jackson.databind.JsonNode;
import io.github.stpiwc.server.Answers;
import io.github.stpiwc.server.HttpAnswer;
import io.github.stpiwc.server.HttpProblem;
import io.github.stpiwc.trajectory.GpsFix;
import java.io.IOException;
import java.time.Instant;
import java.time.OffsetDateTime;
import java.time.format.DateTimeParseException;
import java.util.ArrayList;
import java.util.List;

/**
 * The fixes of one {@code POST /v1/vehicles/{id}/fixes}: {@code {"fixes": [{"lat": …, "lon": …, "time": …,
 * "speed": …}, …]}}, {@code time} ISO-8601 ({@code 2026-12-21T10:00:00Z}, an offset allowed) or UNIX
 * seconds (a number, fractions allowed), {@code speed} optional [m/s]. Each is checked before any is
 * taken, so a refused call changes nothing.
 */
final class FixBatch {

    private FixBatch() {
    }

    /**
     * @param first    the index the first fix gets
     * @param after    the time of the session's last fix; null before its first
     * @param maxFixes fixes one call may carry
     */
    static List<GpsFix> read(byte[] body, int first, Instant after, int maxFixes) {
        JsonNode root;
        try {
            root = HttpAnswer.JSON.readTree(body);
        } catch (IOException e) {
            throw bad(400, "InvalidBody", "the body is not JSON: send {\"fixes\": [{\"lat\": …, \"lon\": …, \"time\": …}]}");
        }
        JsonNode fixes = root == null ? null : root.get("fixes");
        if (fixes == null || !fixes.isArray()) {
            throw bad(400, "InvalidBody", "the body has no \"fixes\" array: send {\"fixes\": [{\"lat\": …, \"lon\": …, "
                    + "\"time\": …}]}");
        }
        if (fixes.size() > maxFixes) {
            throw bad(400, "TooBig", fixes.size() + " fixes in one call, more than the " + maxFixes
                    + " that --max-points allows");
        }
        List<GpsFix> out = new ArrayList<>(fixes.size());
        Instant last = after;
        for (int i = 0; i < fixes.size(); i++) {
            JsonNode f = fixes.get(i);
            double lat = number(f, "lat", i);
            double lon = number(f, "lon", i);
            if (!(lat >= -90 && lat <= 90) || !(lon >= -180 && lon <= 180)) {
                throw bad(400, "InvalidValue", "fix " + i + ": lat " + lat + ", lon " + lon + " is outside -90 to 90, "
                        + "-180 to 180 [deg]");
            }
            Instant t = time(f.get("time"), i);
            double speed = Double.NaN;
            if (f.has("speed") && !f.get("speed").isNull()) {
                speed = number(f, "speed", i);
                if (!(speed >= 0 && speed <= 150)) {
                    throw bad(400, "InvalidValue", "fix " + i + ": speed " + speed + " is not 0 to 150 [m/s]");
                }
            }
            if (last != null && t.isBefore(last)) {
                throw bad(409, "OutOfOrder", "fix " + i + " (" + t + ") is older than the session's last fix (" + last
                        + "): a session takes its fixes in time order; nothing of this call was taken");
            }
            last = t;
            out.add(new GpsFix(first + i, t, lat, lon, speed, 0));
        }
        return out;
    }

    private static double number(JsonNode f, String key, int i) {
        JsonNode v = f == null ? null : f.get(key);
        if (v == null || !v.isNumber()) {
            throw bad(400, "InvalidValue", "fix " + i + " has no number \"" + key + "\"");
        }
        return v.asDouble();
    }

    private static Instant time(JsonNode v, int i) {
        if (v == null || v.isNull()) {
            throw bad(400, "InvalidValue", "fix " + i + " has no \"time\" (ISO-8601, or UNIX seconds)");
        }
        if (v.isNumber()) {
            double s = v.asDouble();
            if (!(s >= 0 && s < 1e11)) {
                throw bad(400, "InvalidValue", "fix " + i + ": time " + v.asText() + " is not UNIX seconds");
            }
            long whole = (long) Math.floor(s);
            return Instant.ofEpochSecond(whole, Math.round((s - whole) * 1e9));
        }
        String text = v.asText();
        try {
            if (text.length() > 40) {
                throw new DateTimeParseException("too long", text.substring(0, 40), 40);
            }
            return OffsetDateTime.parse(text).toInstant();
        } catch (DateTimeParseException e) {
            throw bad(400, "InvalidValue", "fix " + i + ": time " + Answers.quote(text) + " is not ISO-8601 "
                    + "(2026-12-21T10:00:00Z) or UNIX seconds");
        }
    }

    static HttpProblem bad(int status, String code, String message) {
        return new HttpProblem(Answers.error(status, code, message));
    }
}
