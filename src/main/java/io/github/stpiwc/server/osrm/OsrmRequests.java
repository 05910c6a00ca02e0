package io.github.stpiwc.server.osrm;

import io.github.stpiwc.server.Polyline;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.server.Answers;
import io.github.stpiwc.server.HttpCall;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Reads a request of OSRM's match service: {@code GET /match/v1/{profile}/{coordinates}[.json]?options}
 * or {@code POST /match/v1/{profile}} with the same options as keys of a JSON object (and
 * {@code coordinates} as an array of {@code [lon, lat]} or a string in the URL's form). A value it
 * cannot read is OSRM's {@code InvalidUrl}, {@code InvalidQuery} or {@code InvalidValue}; an option it
 * cannot honour ({@code steps=true}, {@code bearings}, …) {@code InvalidOptions}, never ignored.
 */
final class OsrmRequests {

    static final Pattern PATH = Pattern.compile("/match/(v[^/]*)/([^/]*)(?:/(.*))?");
    private static final Pattern NUMBER = Pattern.compile("-?(\\d{1,12}(\\.\\d{0,20})?|\\.\\d{1,20})");
    /** Options OSRM has that we cannot honour: refused by name. */
    private static final Set<String> NOT_HONOURED = Set.of("bearings", "approaches", "exclude", "snapping", "hints",
            "skip_waypoints", "continue_straight", "alternatives", "number", "sources", "destinations");
    private static final Set<String> KNOWN = Set.of("timestamps", "radiuses", "gaps", "tidy", "geometries", "overview",
            "annotations", "waypoints", "steps", "generate_hints", "variant", "coordinates");

    private final int maxPoints;

    OsrmRequests(int maxPoints) {
        this.maxPoints = maxPoints;
    }

    /** The query of a call, GET or POST. */
    OsrmQuery read(HttpCall call) {
        Matcher m = PATH.matcher(call.path());
        if (!m.matches()) {
            throw OsrmErrors.invalidUrl("URL string malformed: expected /match/v1/{profile}/{coordinates}");
        }
        if (m.group(2).isEmpty()) {
            throw OsrmErrors.invalidUrl("URL string malformed: no profile after /match/v1/");
        }
        if (!m.group(1).equals("v1")) {
            throw OsrmErrors.fail("InvalidVersion", "Service match not found! (version " + Answers.quote(m.group(1))
                    + "; this server has /match/v1)");
        }
        Map<String, String> options = new LinkedHashMap<>();
        String coordinates;
        if (call.method().equals("POST")) {
            if (!call.contentType().toLowerCase(Locale.ROOT).startsWith("application/json")) {
                throw new io.github.stpiwc.server.HttpProblem(Answers.error(415, "InvalidContentType",
                        "POST requests require a Content-Type of application/json."));
            }
            if (!call.query().isEmpty()) {
                throw OsrmErrors.invalidUrl("URL string malformed: a POST takes its options in its body, not the query");
            }
            if (m.group(3) != null && !m.group(3).isEmpty() && !m.group(3).equals("")) {
                throw OsrmErrors.invalidUrl("URL string malformed: a POST names no coordinates in its path, its body has them");
            }
            coordinates = OsrmBody.read(call, options);
        } else {
            coordinates = m.group(3);
            if ((coordinates == null || coordinates.isEmpty()) && !call.query().isEmpty()) {
                throw OsrmErrors.invalidQuery("Query string malformed: no coordinates before the options");
            }
            if (coordinates == null || coordinates.isEmpty()) {
                throw OsrmErrors.invalidUrl("URL string malformed: no coordinates after /match/v1/" + m.group(2) + "/");
            }
            if (coordinates.endsWith(".json")) {
                coordinates = coordinates.substring(0, coordinates.length() - 5);
            }
            for (Map.Entry<String, List<String>> e : call.query().entrySet()) {
                // as OSRM: the last of a repeated option wins
                options.put(e.getKey(), e.getValue().get(e.getValue().size() - 1));
            }
        }
        for (String k : options.keySet()) {
            if (NOT_HONOURED.contains(k)) {
                throw OsrmErrors.invalidOptions("option '" + k + "' is not supported by this server (stp-iwc matches "
                        + "from the coordinates, timestamps and radiuses alone)");
            }
            if (!KNOWN.contains(k) || k.equals("coordinates")) {
                throw OsrmErrors.invalidQuery("Query string malformed: unknown option " + Answers.quote(k));
            }
        }
        double[][] trace = coordinates(coordinates);
        int n = trace[0].length;
        long[] timestamps = options.containsKey("timestamps") ? timestamps(options.get("timestamps"), n) : null;
        double[] radiuses = options.containsKey("radiuses") ? radiuses(options.get("radiuses"), n) : null;
        Strategy strategy = strategy(options.getOrDefault("variant", "TP"));
        if (strategy.needsTime() && timestamps == null) {
            throw OsrmErrors.invalidOptions("variant=" + strategy + " needs timestamps: its STP window is a space-time "
                    + "cone (TP and nearest match a trace without them)");
        }
        int[] waypoints = options.containsKey("waypoints") ? waypoints(options.get("waypoints"), n) : null;
        boolean tidy = bool(options, "tidy", false);
        if (tidy && waypoints != null) {
            throw OsrmErrors.invalidOptions("tidy cannot be used with waypoints: tidying may leave out a waypoint");
        }
        if (bool(options, "steps", false)) {
            throw OsrmErrors.invalidOptions("steps=true is not supported by this server: it gives no turn-by-turn "
                    + "instructions (steps=false)");
        }
        return new OsrmQuery(trace[0], trace[1], timestamps, radiuses,
                choice(options, "gaps", "split", "split", "ignore").equals("split"), tidy,
                OsrmQuery.Geometry.valueOf(choice(options, "geometries", "polyline", "polyline", "polyline6", "geojson")
                        .toUpperCase(Locale.ROOT)),
                OsrmQuery.Overview.valueOf(choice(options, "overview", "simplified", "simplified", "full", "false")
                        .toUpperCase(Locale.ROOT)),
                annotations(options.getOrDefault("annotations", "false")), waypoints,
                bool(options, "generate_hints", true), strategy);
    }

    private double[][] coordinates(String text) {
        if (text.startsWith("polyline(") || text.startsWith("polyline6(")) {
            int precision = text.startsWith("polyline6(") ? 6 : 5;
            int open = text.indexOf('(');
            if (!text.endsWith(")") || text.length() == open + 2) {
                throw OsrmErrors.invalidQuery("Query string malformed: polyline( is not closed by ), or holds nothing");
            }
            double[][] d;
            try {
                d = Polyline.decode(text.substring(open + 1, text.length() - 1), precision, maxPoints);
            } catch (Polyline.Malformed e) {
                throw OsrmErrors.invalidUrl("URL string malformed: " + e.getMessage());
            }
            if (d == null) {
                throw tooMany();
            }
            for (int i = 0; i < d[0].length; i++) {
                checkRange(d[0][i], d[1][i], i);
            }
            return minimum(d);
        }
        String[] pairs = text.split(";", -1);
        if (pairs.length > maxPoints) {
            throw tooMany();
        }
        double[] lon = new double[pairs.length];
        double[] lat = new double[pairs.length];
        for (int i = 0; i < pairs.length; i++) {
            if (pairs[i].indexOf('+') >= 0 || pairs[i].indexOf(' ') >= 0) {
                throw OsrmErrors.invalidUrl("URL string malformed: coordinate " + i + " " + Answers.quote(pairs[i])
                        + " holds a sign or a space");
            }
            String[] xy = pairs[i].split(",", -1);
            if (xy.length != 2 || !NUMBER.matcher(xy[0]).matches() || !NUMBER.matcher(xy[1]).matches()) {
                throw OsrmErrors.invalidQuery("Query string malformed: coordinate " + i + " " + Answers.quote(pairs[i])
                        + " is not longitude,latitude in degrees");
            }
            lon[i] = Double.parseDouble(xy[0]);
            lat[i] = Double.parseDouble(xy[1]);
            checkRange(lon[i], lat[i], i);
        }
        return minimum(new double[][] {lon, lat});
    }

    private static double[][] minimum(double[][] d) {
        if (d[0].length < 2) {
            throw OsrmErrors.invalidOptions("Number of coordinates needs to be at least two, got " + d[0].length);
        }
        return d;
    }

    private static void checkRange(double lon, double lat, int i) {
        if (!(lon >= -180 && lon <= 180) || !(lat >= -90 && lat <= 90)) {
            throw OsrmErrors.invalidValue("Invalid coordinate value: coordinate " + i + " (" + lon + ", " + lat
                    + ") is outside longitude -180 to 180, latitude -90 to 90");
        }
    }

    private RuntimeException tooMany() {
        return OsrmErrors.tooBig("Too many trace coordinates: more than the " + maxPoints + " that --max-points allows");
    }

    private static long[] timestamps(String text, int n) {
        String[] parts = text.split(";", -1);
        if (parts.length != n) {
            throw OsrmErrors.invalidOptions("Number of timestamps does not match number of coordinates: " + parts.length
                    + " timestamps for " + n + " coordinates");
        }
        long[] t = new long[n];
        for (int i = 0; i < n; i++) {
            if (!parts[i].matches("\\d{1,10}") || Long.parseLong(parts[i]) > 4294967295L) {
                throw OsrmErrors.invalidQuery("Query string malformed: timestamp " + i + " " + Answers.quote(parts[i])
                        + " is not whole UNIX seconds");
            }
            t[i] = Long.parseLong(parts[i]);
            if (i > 0 && t[i] < t[i - 1]) {
                throw OsrmErrors.invalidValue("Timestamps need to be monotonically increasing: timestamp " + i + " ("
                        + t[i] + ") is before timestamp " + (i - 1) + " (" + t[i - 1] + ")");
            }
        }
        return t;
    }

    private static double[] radiuses(String text, int n) {
        String[] parts = text.split(";", -1);
        if (parts.length != n) {
            throw OsrmErrors.invalidOptions("Number of radiuses does not match number of coordinates: " + parts.length
                    + " radiuses for " + n + " coordinates");
        }
        double[] r = new double[n];
        for (int i = 0; i < n; i++) {
            if (parts[i].isEmpty() || parts[i].equals("unlimited")) {
                r[i] = Double.NaN;
            } else if (NUMBER.matcher(parts[i]).matches() && Double.parseDouble(parts[i]) <= 10_000) {
                r[i] = Double.parseDouble(parts[i]);
            } else {
                throw OsrmErrors.invalidQuery("Query string malformed: radius " + i + " " + Answers.quote(parts[i])
                        + " is not a distance of at most 10000 m, empty or unlimited");
            }
        }
        return r;
    }

    private static int[] waypoints(String text, int n) {
        String[] parts = text.split(";", -1);
        int[] w = new int[parts.length];
        for (int i = 0; i < parts.length; i++) {
            if (!parts[i].matches("\\d{1,9}")) {
                throw OsrmErrors.invalidQuery("Query string malformed: waypoint " + i + " " + Answers.quote(parts[i])
                        + " is not an index of a coordinate");
            }
            w[i] = Integer.parseInt(parts[i]);
            if (w[i] >= n) {
                throw OsrmErrors.invalidOptions("waypoint " + w[i] + " is out of range: there are " + n + " coordinates");
            }
        }
        // as OSRM: the list is taken as a sorted set
        w = java.util.Arrays.stream(w).sorted().distinct().toArray();
        if (w[0] != 0 || w[w.length - 1] != n - 1) {
            throw OsrmErrors.invalidValue("First and last coordinates must be specified as waypoints");
        }
        return w;
    }

    private static Set<String> annotations(String text) {
        if (text.equals("false")) {
            return Set.of();
        }
        if (text.equals("true")) {
            return OsrmQuery.ALL_ANNOTATIONS;
        }
        Set<String> out = new LinkedHashSet<>();
        for (String a : text.split(",", -1)) {
            if (!OsrmQuery.ALL_ANNOTATIONS.contains(a)) {
                throw OsrmErrors.invalidQuery("Query string malformed: annotation " + Answers.quote(a) + " is not one of "
                        + "true, false, nodes, distance, duration, datasources, weight, speed");
            }
            out.add(a);
        }
        return out;
    }

    private static boolean bool(Map<String, String> options, String key, boolean dflt) {
        return choice(options, key, Boolean.toString(dflt), "true", "false").equals("true");
    }

    private static String choice(Map<String, String> options, String key, String dflt, String... allowed) {
        String v = options.getOrDefault(key, dflt);
        for (String a : allowed) {
            if (a.equals(v)) {
                return v;
            }
        }
        throw OsrmErrors.invalidQuery("Query string malformed: " + key + "=" + Answers.quote(v).replace("'", "")
                + " is not one of " + String.join(", ", allowed));
    }

    private static Strategy strategy(String code) {
        try {
            return Strategy.ofCode(code);
        } catch (IllegalArgumentException e) {
            throw OsrmErrors.invalidQuery("Query string malformed: variant " + Answers.quote(code)
                    + " is not one of TP, S0, GV, AV, iwc, nearest");
        }
    }
}
