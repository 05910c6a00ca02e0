package io.github.stpiwc.server.live;

import io.github.stpiwc.matching.MatchedPoint;
import io.github.stpiwc.matching.SnappedPosition;
import java.time.format.DateTimeFormatter;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/** A session's matches and state as JSON, a match under the column names of {@code matches.csv}. */
final class SessionJson {

    private SessionJson() {
    }

    /** A match: {@code index} (from 0 per session), {@code timestamp}, {@code way_id}, … , {@code status}. */
    static Map<String, Object> match(MatchedPoint p) {
        Map<String, Object> m = new LinkedHashMap<>();
        boolean ok = p.isMatched();
        SnappedPosition s = SnappedPosition.of(p);
        m.put("index", p.fix().index());
        m.put("timestamp", p.fix().hasTime() ? DateTimeFormatter.ISO_INSTANT.format(p.fix().time()) : null);
        m.put("lat", p.fix().latDeg());
        m.put("lon", p.fix().lonDeg());
        m.put("variant", p.strategy().code());
        m.put("way_id", ok ? p.segment().wayId() : null);
        m.put("segment_index", ok ? p.segment().segmentIndex() : null);
        m.put("source_node", ok ? p.source().osmId() : null);
        m.put("target_node", ok ? p.target().osmId() : null);
        m.put("d_m", ok ? p.distanceM() : null);
        m.put("status", p.status().name().toLowerCase(Locale.ROOT));
        m.put("snap_lat", ok ? s.latDeg() : null);
        m.put("snap_lon", ok ? s.lonDeg() : null);
        m.put("name", ok ? p.segment().name() : null);
        return m;
    }

    static List<Map<String, Object>> matches(List<MatchedPoint> points) {
        List<Map<String, Object>> out = new ArrayList<>(points.size());
        for (MatchedPoint p : points) {
            out.add(match(p));
        }
        return out;
    }

    /** {@code {"id": …, "matches": [...]}} plus the session's state. */
    static Map<String, Object> answer(VehicleSession s, List<MatchedPoint> decided) {
        Map<String, Object> m = state(s);
        m.put("matches", matches(decided));
        return m;
    }

    /** What {@code GET /v1/vehicles/{id}} says of a session. */
    static Map<String, Object> state(VehicleSession s) {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("id", s.id);
        m.put("state", s.finished() ? "finished" : "live");
        m.put("variant", s.strategy.code());
        m.put("fixes", s.fixes);
        m.put("decided", s.decided);
        m.put("waiting", s.fixes - s.decided);
        m.put("matched", s.matched);
        m.put("created", DateTimeFormatter.ISO_INSTANT.format(s.created));
        m.put("last_fix_time", s.lastTime == null ? null : DateTimeFormatter.ISO_INSTANT.format(s.lastTime));
        m.put("idle_s", Math.round((System.nanoTime() - s.lastSeenNanos) / 1e8) / 10.0);
        if (s.finished()) {
            m.put("finished_by", s.finishedBy);
            m.put("last_matches", matches(s.finalAnswer));
        }
        return m;
    }
}
