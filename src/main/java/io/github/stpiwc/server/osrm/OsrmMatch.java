package io.github.stpiwc.server.osrm;

import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.matching.MatchLoop;
import io.github.stpiwc.matching.MatchedPoint;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.server.Endpoint;
import io.github.stpiwc.server.HttpAnswer;
import io.github.stpiwc.server.HttpCall;
import io.github.stpiwc.server.ServerContext;
import io.github.stpiwc.tp.TpParameters;
import io.github.stpiwc.trajectory.GpsFix;
import java.time.Instant;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Set;

/**
 * OSRM's match service (v5) over our matchers: the trace is tidied and cut at gaps as asked, each
 * piece matched whole by one fresh matcher (TP offline by default: the best path over the piece), and
 * the matches written as OSRM writes them ({@link OsrmAnswer}).
 */
public final class OsrmMatch {

    /** {@code gaps=split} cuts the trace where two consecutive fixes are more than this apart [s]. */
    public static final double GAP_S = 60;
    /** {@code tidy=true} leaves out a fix closer than this to the last fix kept [m]. */
    public static final double TIDY_M = 10;

    private final ServerContext ctx;
    private final OsrmRequests requests;

    private OsrmMatch(ServerContext ctx) {
        this.ctx = ctx;
        this.requests = new OsrmRequests(ctx.limits().maxPoints());
    }

    /** {@code GET /match/v1/{profile}/{coordinates}} and {@code POST /match/v1/{profile}}. */
    public static Endpoint endpoint(ServerContext ctx) {
        OsrmMatch m = new OsrmMatch(ctx);
        return new Endpoint("match", Set.of("GET", "POST"), OsrmRequests.PATH, m::answer);
    }

    HttpAnswer answer(HttpCall call) {
        OsrmQuery q = requests.read(call);
        MatchOptions options = options(q);
        boolean[] kept = kept(q);
        MatchedPoint[] matches = new MatchedPoint[q.size()];
        int[] traceOf = new int[q.size()];
        Arrays.fill(traceOf, -1);
        int traces = 0;
        int start = -1;
        int matched = 0;
        for (int i = 0; i <= q.size(); i++) {
            boolean cut = i == q.size() || (start >= 0 && q.splitGaps() && q.timestamps() != null
                    && kept[i] && q.timestamps()[i] - q.timestamps()[last(kept, i)] > GAP_S);
            if (cut && start >= 0) {
                matched += match(q, kept, start, i, options, matches);
                for (int k = start; k < i; k++) {
                    traceOf[k] = traces;
                }
                traces++;
                start = -1;
            }
            if (i < q.size() && kept[i] && start < 0) {
                start = i;
            }
        }
        if (matched == 0) {
            if (noRoadNear(q, kept, options)) {
                throw OsrmErrors.noSegment("Could not find a matching segment for any coordinate: none lies within "
                        + Math.round(options.tp().radiusM()) + " m of a road of the map");
            }
            throw OsrmErrors.noMatch("Could not match the trace: no fix was matched");
        }
        return HttpAnswer.json(200, new OsrmAnswer(ctx.network(), q, options.tp().sigmaM()).write(matches, traceOf),
                matched);
    }

    /**
     * The fixes kept: all, or with {@code tidy} those at least {@link #TIDY_M} from the last kept; a fix
     * whose radius is at most 0 is searched nowhere, so it is left out (OSRM gives it no tracepoint).
     */
    private static boolean[] kept(OsrmQuery q) {
        boolean[] kept = new boolean[q.size()];
        int last = -1;
        for (int i = 0; i < q.size(); i++) {
            boolean searched = q.radiuses() == null || !(q.radiuses()[i] <= 0);
            kept[i] = searched && (!q.tidy() || last < 0 || i == q.size() - 1
                    || LocalFrame.distanceM(q.lat()[last], q.lon()[last], q.lat()[i], q.lon()[i]) >= TIDY_M);
            if (kept[i]) {
                last = i;
            }
        }
        return kept;
    }

    private static int last(boolean[] kept, int i) {
        int k = i - 1;
        while (k > 0 && !kept[k]) {
            k--;
        }
        return k;
    }

    /** Matches the kept fixes of {@code [from, to)} with a fresh matcher; returns how many were matched. */
    private int match(OsrmQuery q, boolean[] kept, int from, int to, MatchOptions options, MatchedPoint[] out) {
        MatchLoop loop = new MatchLoop(MapMatching.matcher(ctx.network(), q.strategy(), options));
        int[] original = new int[to - from];
        int n = 0;
        List<MatchedPoint> got = new ArrayList<>();
        for (int i = from; i < to; i++) {
            if (!kept[i]) {
                continue;
            }
            Instant t = q.timestamps() == null ? null : Instant.ofEpochSecond(q.timestamps()[i]);
            original[n] = i;
            got.addAll(loop.feed(new GpsFix(n, t, q.lat()[i], q.lon()[i], Double.NaN, 0)));
            n++;
        }
        if (n < q.strategy().minFixes()) {
            return 0;
        }
        got.addAll(loop.finish());
        int matched = 0;
        for (MatchedPoint p : got) {
            if (p.isMatched()) {
                out[original[p.fix().index()]] = p;
                matched++;
            }
        }
        return matched;
    }

    /**
     * The request's matching options: TP offline (the whole piece decides each match, as OSRM's
     * whole-trace matching); radiuses, the GPS accuracy the client states, give TP's σ (their median)
     * and widen its search to three times the largest where that is wider than the default.
     */
    private MatchOptions options(OsrmQuery q) {
        TpParameters tp = ctx.wholeTrace().tp();
        if (q.radiuses() != null) {
            double[] r = Arrays.stream(q.radiuses()).filter(x -> x > 0).sorted().toArray();
            if (r.length > 0) {
                double sigma = Math.max(1, r[r.length / 2]);
                tp = tp.withGps(sigma, Math.max(tp.radiusM(), Math.min(3 * r[r.length - 1], 500)));
            }
        }
        return ctx.options().withTp(tp);
    }

    private boolean noRoadNear(OsrmQuery q, boolean[] kept, MatchOptions options) {
        for (int i = 0; i < q.size(); i++) {
            if (!kept[i] && q.radiuses() != null && q.radiuses()[i] <= 0) {
                continue;
            }
            var near = ctx.network().nearest(q.lat()[i], q.lon()[i], options.tp().radiusM());
            if (near != null && near.distanceM() <= options.tp().radiusM()) {
                return false;
            }
        }
        return true;
    }

    /** Whether the strategy keeps a path (its matches carry the road driven between them). */
    static boolean followsPath(Strategy s) {
        return s == Strategy.TP;
    }
}
