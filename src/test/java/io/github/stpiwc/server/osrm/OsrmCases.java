package io.github.stpiwc.server.osrm;

import io.github.stpiwc.server.Polyline;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.github.stpiwc.server.HttpAnswer;
import java.io.IOException;
import java.math.BigDecimal;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * The requests {@link OsrmDifferentialTest} sends to both servers, over two recorded traces: the 21
 * points of {@code andorra_trip.csv}, and {@code andorra_route.csv}, an on-road route from Andorra la
 * Vella to Encamp resampled every 40 m (168 points, timestamps at about 14 m/s) that OSRM's study used.
 */
final class OsrmCases {

    static final String M = "/match/v1/driving/";
    static final String JSON = "application/json";

    private OsrmCases() {
    }

    /** A trace: coordinates [deg] and UNIX seconds. */
    record Trace(double[] lon, double[] lat, long[] time) {
        int size() {
            return lon.length;
        }

        Trace first(int n) {
            return new Trace(Arrays.copyOf(lon, n), Arrays.copyOf(lat, n), Arrays.copyOf(time, n));
        }

        /** A CSV of {@code timestamp,latitude,longitude} with a header line. */
        static Trace read(Path csv) throws IOException {
            List<String> lines = Files.readAllLines(csv);
            int n = lines.size() - 1;
            Trace t = new Trace(new double[n], new double[n], new long[n]);
            for (int i = 0; i < n; i++) {
                String[] f = lines.get(i + 1).split(",");
                t.time()[i] = Long.parseLong(f[0].trim());
                t.lat()[i] = Double.parseDouble(f[1].trim());
                t.lon()[i] = Double.parseDouble(f[2].trim());
            }
            return t;
        }

        Trace every(int k) {
            int n = (size() + k - 1) / k;
            Trace t = new Trace(new double[n], new double[n], new long[n]);
            for (int i = 0; i < n; i++) {
                t.lon[i] = lon[i * k];
                t.lat[i] = lat[i * k];
                t.time[i] = time[i * k];
            }
            return t;
        }
    }

    /** One request, sent the same to both servers. */
    record Req(String name, String method, String target, String contentType, String body) {
        Req withType(String type) {
            return new Req(name, method, target, type, body);
        }
    }

    /** Requests OSRM answers Ok: every option, alone and together, GET and POST. */
    static List<Req> valid(Trace trip, Trace route) {
        Trace t = trip;
        Trace r = route.first(100);
        Trace r2 = route.every(2);
        String c = coords(t);
        String ts = "timestamps=" + join(t.time());
        List<Req> v = new ArrayList<>();
        v.add(get("plain", M + c));
        v.add(get("plain-json-suffix", M + c + ".json"));
        v.add(get("profile-car", "/match/v1/car/" + c));
        v.add(get("percent-encoded-semicolons", M + c.replace(";", "%3B")));
        v.add(get("two-points", M + coords(t.first(2))));
        v.add(get("polyline", M + polyline(t, 5)));
        v.add(get("polyline6", M + polyline(t, 6)));
        v.add(get("polyline-json-suffix", M + polyline(t, 5) + ".json"));
        v.add(get("timestamps", M + c + "?" + ts));
        v.add(get("timestamps-equal-neighbours", M + coords(t.first(4)) + "?timestamps=10;12;12;14"));
        v.add(get("gaps-split", M + c + "?" + ts + "&gaps=split"));
        v.add(get("gaps-ignore", M + c + "?" + ts + "&gaps=ignore"));
        String gap = "timestamps=" + join(shifted(r.first(30).time(), 15, 300));
        v.add(get("gaps-split-300s", M + coords(r.first(30)) + "?" + gap + "&gaps=split"));
        v.add(get("gaps-ignore-300s", M + coords(r.first(30)) + "?" + gap + "&gaps=ignore"));
        v.add(get("gaps-split-31s", M + coords(r.first(30)) + "?timestamps=" + join(shifted(r.first(30).time(), 15, 31))
                + "&gaps=split"));
        v.add(get("radiuses-10", M + c + "?radiuses=" + repeat("10", t.size())));
        v.add(get("radiuses-default-elements", M + c + "?radiuses=" + repeat("", t.size() - 1) + ";7.5"));
        v.add(get("radiuses-float", M + c + "?radiuses=" + repeat("12.5", t.size())));
        v.add(get("radius-zero-one-point", M + coords(r.first(10)) + "?radiuses=10;10;10;10;0;10;10;10;10;10"));
        v.add(get("tidy-true", M + c + "?tidy=true"));
        v.add(get("tidy-true-timestamps", M + c + "?tidy=true&" + ts));
        v.add(get("tidy-false", M + c + "?tidy=false"));
        v.add(get("geometries-polyline", M + c + "?geometries=polyline"));
        v.add(get("geometries-polyline6", M + c + "?geometries=polyline6"));
        v.add(get("geometries-geojson", M + c + "?geometries=geojson"));
        v.add(get("overview-simplified", M + c + "?overview=simplified"));
        v.add(get("overview-full", M + c + "?overview=full"));
        v.add(get("overview-false", M + c + "?overview=false"));
        v.add(get("overview-repeated-last-wins", M + c + "?overview=false&overview=full"));
        v.add(get("annotations-true", M + c + "?annotations=true"));
        v.add(get("annotations-false", M + c + "?annotations=false"));
        v.add(get("annotations-nodes", M + c + "?annotations=nodes"));
        v.add(get("annotations-distance", M + c + "?annotations=distance"));
        v.add(get("annotations-duration", M + c + "?annotations=duration"));
        v.add(get("annotations-nodes-distance-duration", M + c + "?annotations=nodes,distance,duration"));
        v.add(get("annotations-nodes-twice", M + c + "?annotations=nodes,nodes"));
        v.add(get("waypoints", M + c + "?waypoints=0;10;20"));
        v.add(get("waypoints-timestamps", M + c + "?waypoints=0;5;10;15;20&" + ts));
        v.add(get("waypoints-unsorted", M + c + "?waypoints=0;15;10;20"));
        v.add(get("generate-hints-false", M + c + "?generate_hints=false"));
        v.add(get("route-100-all-options", M + coords(r) + "?timestamps=" + join(r.time()) + "&radiuses="
                + repeat("8", r.size()) + "&geometries=geojson&overview=full&annotations=true&generate_hints=false"));
        v.add(get("route-polyline6-waypoints", M + polyline(r2, 6) + "?waypoints=0;20;40;" + (r2.size() - 1)
                + "&annotations=nodes,distance&overview=false&geometries=polyline6"));
        v.add(get("route-tidy-gaps-ignore", M + coords(r) + "?timestamps=" + join(r.time())
                + "&tidy=true&gaps=ignore&annotations=duration&geometries=polyline6&overview=simplified"));
        v.add(post("post", "/match/v1/driving", body(t, true)));
        v.add(post("post-trailing-slash", "/match/v1/driving/", body(t, false)));
        v.add(post("post-json-suffix", "/match/v1/driving.json", body(t, false)));
        ObjectNode all = body(t, true);
        all.put("coordinates", "polyline6(" + Polyline.encode(t.lon(), t.lat(), t.size(), 6) + ")");
        ArrayNode radiuses = all.putArray("radiuses");
        for (int i = 0; i < t.size(); i++) {
            radiuses.add(10);
        }
        all.put("gaps", "ignore").put("tidy", false).put("geometries", "geojson").put("overview", "full")
                .put("generate_hints", false).put("steps", false);
        all.putArray("annotations").add("nodes").add("duration");
        all.putArray("waypoints").add(0).add(10).add(20);
        v.add(post("post-polyline6-options", "/match/v1/driving", all));
        v.add(post("post-annotations-true-charset", "/match/v1/driving", body(t, false).put("annotations", true))
                .withType("application/json; charset=utf-8"));
        // OSRM answers these Ok
        v.add(get("radius-negative", M + coords(r.first(5)) + "?radiuses=10;10;-1;10;10"));
        v.add(get("radiuses-unlimited-one", M + coords(r.first(5)) + "?radiuses=10;10;unlimited;10;10"));
        String p = Polyline.encode(t.lon(), t.lat(), t.size(), 5);
        v.add(get("polyline-truncated", M + "polyline(" + urlEncoded(p.substring(0, p.length() - 1)) + ")"));
        v.add(post("post-unknown-key-ignored", "/match/v1/driving", body(t, false).put("foo", "bar")));
        ObjectNode nulls = body(r.first(5), false);
        nulls.putArray("radiuses").add(10).addNull().add(10).add("unlimited").add(10);
        v.add(post("post-radiuses-null-and-unlimited", "/match/v1/driving", nulls));
        return v;
    }

    /** Requests OSRM refuses: bad numbers, lengths, options, URLs, bodies, methods. */
    static List<Req> invalid(Trace trip) {
        Trace t = trip;
        String c = coords(t);
        int n = t.size();
        String ts = "timestamps=" + join(t.time());
        String two = "1.532909,42.623636;1.53312,42.623543";
        List<Req> v = new ArrayList<>();
        v.add(get("number-abc", M + "abc,42.623636;1.53312,42.623543"));
        v.add(get("number-trailing-letter", M + "1.53x,42.62;1.53312,42.623543"));
        v.add(get("number-exponent", M + "1.5e0,42.62;1.53312,42.623543"));
        v.add(get("number-plus-sign", M + "+1.532909,42.623636;1.53312,42.623543"));
        v.add(get("number-space", M + "1.532909,%2042.623636;1.53312,42.623543"));
        v.add(get("three-numbers", M + "1.532909,42.623636,3;1.53312,42.623543"));
        v.add(get("trailing-semicolon", M + two + ";"));
        v.add(get("one-coordinate", M + "1.532909,42.623636"));
        v.add(get("no-coordinates", M));
        v.add(get("no-coordinates-query", M + "?overview=false"));
        v.add(get("lat-out-of-range", M + "1.532909,95;1.53312,42.623543"));
        v.add(get("lon-out-of-range", M + "200,42.623636;1.53312,42.623543"));
        v.add(get("timestamps-wrong-length", M + c + "?timestamps=" + join(Arrays.copyOf(t.time(), n - 1))));
        v.add(get("timestamps-decreasing", M + c + "?timestamps=" + join(swapped(t.time(), 5))));
        v.add(get("timestamps-fraction", M + two + "?timestamps=1420070400.5;1420070402"));
        v.add(get("timestamps-milliseconds", M + two + "?timestamps=1420070400000;1420070402000"));
        v.add(get("timestamps-negative", M + two + "?timestamps=-1;2"));
        v.add(get("timestamps-all-equal", M + c + "?timestamps=" + repeat("1420070400", n)));
        v.add(get("radiuses-wrong-length", M + c + "?radiuses=" + repeat("10", n - 1)));
        v.add(get("radiuses-empty", M + c + "?radiuses="));
        v.add(get("radius-abc", M + two + "?radiuses=10;abc"));
        v.add(get("polyline-broken", M + "polyline(!!!!)"));
        v.add(get("polyline-unclosed", M + "polyline(" + polyline(t, 5).substring("polyline(".length()).replace(")", "")));
        v.add(get("polyline-empty", M + "polyline()"));
        v.add(get("polyline-short", M + "polyline(abc)"));
        v.add(get("unknown-option", M + c + "?foo=bar"));
        v.add(get("option-without-value", M + c + "?overview"));
        v.add(get("trailing-ampersand", M + c + "?overview=false&"));
        v.add(get("geometries-wkt", M + c + "?geometries=wkt"));
        v.add(get("overview-yes", M + c + "?overview=yes"));
        v.add(get("gaps-maybe", M + c + "?" + ts + "&gaps=maybe"));
        v.add(get("tidy-maybe", M + c + "?tidy=maybe"));
        v.add(get("steps-1", M + c + "?steps=1"));
        v.add(get("annotations-foo", M + c + "?annotations=foo"));
        v.add(get("annotations-true-nodes", M + c + "?annotations=true,nodes"));
        v.add(get("generate-hints-maybe", M + c + "?generate_hints=maybe"));
        v.add(get("waypoints-empty", M + c + "?waypoints="));
        v.add(get("waypoints-negative", M + c + "?waypoints=-1;20"));
        v.add(get("waypoints-missing-first", M + c + "?waypoints=1;10;20"));
        v.add(get("waypoints-missing-last", M + c + "?waypoints=0;10;19"));
        v.add(get("waypoints-only-first", M + c + "?waypoints=0"));
        v.add(get("waypoint-out-of-range", M + c + "?waypoints=0;10;21"));
        v.add(get("suffix-xml", M + two + ".xml"));
        v.add(get("ocean", M + "0,0;0.001,0"));
        v.add(get("version-v2", "/match/v2/driving/" + two));
        v.add(get("version-v5", "/match/v5/driving/" + two));
        v.add(get("service-matchx", "/matchx/v1/driving/" + two));
        v.add(get("profile-empty", "/match/v1//" + two));
        v.add(new Req("method-put", "PUT", M + two, null, null));
        v.add(new Req("method-delete", "DELETE", M + two, null, null));
        v.add(post("post-not-json", "/match/v1/driving", "this is not json"));
        v.add(post("post-empty-body", "/match/v1/driving", ""));
        v.add(post("post-array", "/match/v1/driving", "[[1.532909,42.623636],[1.53312,42.623543]]"));
        v.add(post("post-no-coordinates", "/match/v1/driving", "{\"timestamps\":[1,2]}"));
        v.add(new Req("post-text-plain", "POST", "/match/v1/driving", "text/plain", body(t, false).toString()));
        v.add(new Req("post-no-content-type", "POST", "/match/v1/driving", null, body(t, false).toString()));
        v.add(post("post-coordinates-string", "/match/v1/driving", "{\"coordinates\":\"" + two + "\"}"));
        v.add(post("post-coordinates-objects", "/match/v1/driving",
                "{\"coordinates\":[{\"lon\":1.532909,\"lat\":42.623636},{\"lon\":1.53312,\"lat\":42.623543}]}"));
        v.add(post("post-one-coordinate", "/match/v1/driving", "{\"coordinates\":[[1.532909,42.623636]]}"));
        v.add(post("post-lat-out-of-range", "/match/v1/driving", "{\"coordinates\":[[1.532909,95],[1.53312,42.623543]]}"));
        v.add(post("post-query-string", "/match/v1/driving?overview=false", body(t, false)));
        v.add(post("post-version-v2", "/match/v2/driving", body(t, false)));
        v.add(post("post-timestamps-strings", "/match/v1/driving", body(t.first(2), false)
                .set("timestamps", HttpAnswer.JSON.createArrayNode().add("1").add("2"))));
        v.add(post("post-waypoints-negative", "/match/v1/driving", body(t.first(3), false)
                .set("waypoints", HttpAnswer.JSON.createArrayNode().add(-1).add(2))));
        v.add(post("post-gaps-maybe", "/match/v1/driving", body(t, true).put("gaps", "maybe")));
        v.add(post("post-tidy-string", "/match/v1/driving", body(t, false).put("tidy", "true")));
        v.add(post("post-overview-boolean", "/match/v1/driving", body(t, false).put("overview", false)));
        v.add(post("post-annotations-string", "/match/v1/driving", body(t, false).put("annotations", "nodes")));
        return v;
    }

    /** Requests OSRM answers Ok that we refuse by design (see {@link OsrmDifferentialTest#BY_DESIGN}). */
    static List<Req> byDesign(Trace trip) {
        String c = coords(trip);
        return List.of(
                get("steps-true", M + c + "?steps=true"),
                get("bearings", M + coords(trip.first(2)) + "?bearings=120,45;120,45"),
                get("skip-waypoints", M + c + "?skip_waypoints=true"),
                get("tidy-with-waypoints", M + c + "?tidy=true&waypoints=0;10;20"));
    }

    static Req get(String name, String target) {
        return new Req(name, "GET", target, null, null);
    }

    static Req post(String name, String target, Object body) {
        return new Req(name, "POST", target, JSON, body.toString());
    }

    static String coords(Trace t) {
        List<String> s = new ArrayList<>(t.size());
        for (int i = 0; i < t.size(); i++) {
            s.add(deg(t.lon()[i]) + "," + deg(t.lat()[i]));
        }
        return String.join(";", s);
    }

    static String deg(double v) {
        return BigDecimal.valueOf(Math.round(v * 1e6)).movePointLeft(6).stripTrailingZeros().toPlainString();
    }

    /** {@code polyline(…)} or {@code polyline6(…)}, its characters that a URL cannot carry percent-encoded. */
    static String polyline(Trace t, int precision) {
        String p = Polyline.encode(t.lon(), t.lat(), t.size(), precision);
        return (precision == 6 ? "polyline6(" : "polyline(") + urlEncoded(p) + ")";
    }

    static String urlEncoded(String s) {
        StringBuilder b = new StringBuilder(s.length() * 2);
        for (char ch : s.toCharArray()) {
            if (Character.isLetterOrDigit(ch) || "-._~".indexOf(ch) >= 0) {
                b.append(ch);
            } else {
                b.append('%').append(String.format(Locale.ROOT, "%02X", (int) ch));
            }
        }
        return b.toString();
    }

    /** A POST body: the coordinates, with the timestamps if asked. */
    static ObjectNode body(Trace t, boolean timestamps) {
        ObjectNode o = HttpAnswer.JSON.createObjectNode();
        ArrayNode c = o.putArray("coordinates");
        for (int i = 0; i < t.size(); i++) {
            c.addArray().add(Double.parseDouble(deg(t.lon()[i]))).add(Double.parseDouble(deg(t.lat()[i])));
        }
        if (timestamps) {
            ArrayNode ts = o.putArray("timestamps");
            for (long x : t.time()) {
                ts.add(x);
            }
        }
        return o;
    }

    static String join(long[] v) {
        return String.join(";", Arrays.stream(v).mapToObj(Long::toString).toList());
    }

    static String repeat(String s, int n) {
        return String.join(";", java.util.Collections.nCopies(n, s));
    }

    static long[] shifted(long[] t, int from, long by) {
        long[] s = t.clone();
        for (int i = from; i < s.length; i++) {
            s[i] += by;
        }
        return s;
    }

    static long[] swapped(long[] t, int i) {
        long[] s = t.clone();
        long x = s[i];
        s[i] = s[i + 1];
        s[i + 1] = x;
        return s;
    }
}
