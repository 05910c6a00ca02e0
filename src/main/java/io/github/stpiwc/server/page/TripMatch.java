package io.github.stpiwc.server.page;

import io.github.stpiwc.InputException;
import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.api.TripTooShortException;
import io.github.stpiwc.matching.MatchResult;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.server.HttpAnswer;
import io.github.stpiwc.server.HttpCall;
import io.github.stpiwc.server.ServerContext;
import io.github.stpiwc.trajectory.TripOptions;
import io.github.stpiwc.trajectory.Trajectory;
import java.io.ByteArrayInputStream;
import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.Locale;

/**
 * {@code POST /v1/trips/match}: matches the trip of the body (a CSV or GPX file, or with
 * {@code ?input=coordinates} pasted {@code lon,lat} lines) with one strategy and answers what the
 * page draws ({@link MatchJson}).
 *
 * <p>Query parameters: {@code variant} (TP, S0, GV, AV, iwc or nearest; TP by default, matched over
 * the whole trip at once), {@code name} (the file's name, for messages; its last path part, plain
 * characters only), {@code input} ({@code file} or {@code coordinates}), {@code skip_bad_rows}
 * ({@code true} to skip unreadable CSV rows instead of refusing the file).
 */
final class TripMatch {

    /** Longest file name kept for messages [characters]. */
    private static final int NAME_CHARS = 80;

    private final ServerContext ctx;

    TripMatch(ServerContext ctx) {
        this.ctx = ctx;
    }

    /**
     * Reads, checks and matches the trip.
     *
     * @throws io.github.stpiwc.server.HttpProblem 400 with one line: the reader's message for a file
     *                                             it cannot read, too many fixes, several trips, too
     *                                             few fixes or no times for the variant, a bad parameter
     */
    HttpAnswer answer(HttpCall call) {
        Strategy strategy = strategy(call.param("variant"));
        String name = fileName(call.param("name"));
        byte[] body = call.body();
        if (body.length == 0) {
            throw Problems.badRequest(Problems.INVALID_INPUT, "the request has no body: send a trip file (CSV or GPX) or lon,lat lines");
        }
        String input = call.param("input") == null ? "file" : call.param("input").toLowerCase(Locale.ROOT);
        if (input.equals("coordinates")) {
            body = PastedCoordinates.toCsv(name, call.bodyText()).getBytes(StandardCharsets.UTF_8);
        } else if (!input.equals("file")) {
            throw Problems.badRequest(Problems.INVALID_QUERY, "input must be file or coordinates, got '" + shorten(input) + "'");
        }
        Trajectory trip = read(body, name, tripOptions(call.param("skip_bad_rows")));
        MatchOptions options = ctx.wholeTrace();
        long start = System.nanoTime();
        MatchResult result;
        try {
            result = MapMatching.match(ctx.network(), trip, strategy, options);
        } catch (TripTooShortException e) {
            throw Problems.badRequest(Problems.INVALID_INPUT, e.getMessage());
        }
        double ms = (System.nanoTime() - start) / 1e6;
        return HttpAnswer.json(200, MatchJson.of(ctx.network(), trip, result, ms), result.points().size())
                .withHeader("Cache-Control", "no-store");
    }

    private Trajectory read(byte[] body, String name, TripOptions trips) {
        List<Trajectory> all;
        try {
            all = MapMatching.readTrips(new ByteArrayInputStream(body), name, trips);
        } catch (InputException e) {
            throw Problems.badRequest(Problems.INVALID_INPUT, e.messageWithRemedy(remedy(e.remedy())));
        }
        if (all.size() != 1) {
            throw Problems.badRequest(Problems.INVALID_INPUT, name + ": holds " + all.size() + " trips (a trip column or several GPX "
                    + "tracks): send one at a time");
        }
        Trajectory trip = all.get(0);
        int max = ctx.limits().maxPoints();
        if (trip.size() > max) {
            throw Problems.badRequest(Problems.TOO_BIG, name + ": " + trip.size() + " fixes, more than the " + max
                    + " this server matches in one request: split the trip");
        }
        return trip;
    }

    /** The remedy in this endpoint's words: a query parameter, or nothing the client can set. */
    private static String remedy(InputException.Remedy remedy) {
        return switch (remedy) {
            case SKIP_BAD_ROWS -> " (or skip bad rows: skip_bad_rows=true)";
            case NAME_COLUMNS -> " (name the columns latitude, longitude and time in the header)";
            default -> "";
        };
    }

    private TripOptions tripOptions(String skip) {
        TripOptions t = ctx.trips();
        if (skip == null || skip.equalsIgnoreCase("false")) {
            return t;
        }
        if (!skip.equalsIgnoreCase("true")) {
            throw Problems.badRequest(Problems.INVALID_QUERY, "skip_bad_rows must be true or false, got '" + shorten(skip) + "'");
        }
        return new TripOptions(t.speedUnit(), true, t.zone(), t.epochUnit(), t.columns());
    }

    /** The strategy of {@code ?variant=}, TP when absent. */
    static Strategy strategy(String variant) {
        if (variant == null || variant.isBlank()) {
            return Strategy.TP;
        }
        for (Strategy s : Strategy.values()) {
            if (s.code().equalsIgnoreCase(variant.trim())) {
                return s;
            }
        }
        throw Problems.badRequest(Problems.INVALID_QUERY, "unknown variant '" + shorten(variant) + "': choose one of TP, S0, GV, AV, iwc, "
                + "nearest");
    }

    /**
     * The name messages call the trip: the last part of {@code name} (after any {@code /} or
     * {@code \}), with letters, digits, {@code . _ -} and spaces only; {@code trip} when that leaves
     * nothing, so that no path of the client's or the server's disk is ever echoed.
     */
    static String fileName(String name) {
        if (name == null) {
            return "trip";
        }
        String last = name.substring(Math.max(name.lastIndexOf('/'), name.lastIndexOf('\\')) + 1);
        StringBuilder sb = new StringBuilder();
        for (int i = 0; i < last.length() && sb.length() < NAME_CHARS; i++) {
            char c = last.charAt(i);
            if (Character.isLetterOrDigit(c) || c == '.' || c == '_' || c == '-' || c == ' ') {
                sb.append(c);
            }
        }
        String n = sb.toString().strip();
        return n.isEmpty() || n.chars().allMatch(c -> c == '.') ? "trip" : n;
    }

    private static String shorten(String s) {
        String v = s.length() > 40 ? s.substring(0, 40) + "..." : s;
        return v.replaceAll("\\p{Cntrl}", "?");
    }
}
