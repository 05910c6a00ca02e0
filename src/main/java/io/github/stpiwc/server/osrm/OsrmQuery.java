package io.github.stpiwc.server.osrm;

import io.github.stpiwc.matching.Strategy;
import java.util.Set;

/**
 * One request of OSRM's match service (v5), read and checked: the trace and the options that shape
 * the answer.
 *
 * @param lon         longitudes of the trace [deg]
 * @param lat         latitudes of the trace [deg]
 * @param timestamps  UNIX time of each fix [s]; {@code null} when not given
 * @param radiuses    the GPS accuracy stated for each fix [m] ({@code NaN} for the default, as an
 *                    empty or {@code unlimited} one; at most 0, as OSRM, leaves the fix unmatched);
 *                    {@code null} when not given
 * @param splitGaps   {@code gaps=split}: a trace is cut where two fixes are more than
 *                    {@link OsrmMatch#GAP_S} apart; {@code gaps=ignore}: never
 * @param tidy        whether fixes that bring nothing new (closer than {@link OsrmMatch#TIDY_M} to the
 *                    last fix kept) are left out before matching
 * @param geometry    how geometries are written
 * @param overview    how much of the route's geometry a matching carries
 * @param annotations which per-piece annotations a leg carries; empty for none
 * @param waypoints   the fixes that end legs; {@code null}: every matched fix
 * @param hints       whether tracepoints carry a {@code hint}
 * @param strategy    the strategy that matches (ours: {@code variant=}); TP by default
 */
public record OsrmQuery(double[] lon, double[] lat, long[] timestamps, double[] radiuses, boolean splitGaps,
                        boolean tidy, Geometry geometry, Overview overview, Set<String> annotations, int[] waypoints,
                        boolean hints, Strategy strategy) {

    /** OSRM's {@code geometries}. */
    public enum Geometry { POLYLINE, POLYLINE6, GEOJSON }

    /** OSRM's {@code overview}. */
    public enum Overview { SIMPLIFIED, FULL, FALSE }

    /** The annotations {@code annotations=true} asks for, in OSRM's order. */
    public static final Set<String> ALL_ANNOTATIONS = Set.of("nodes", "distance", "duration", "datasources", "weight",
            "speed");

    /** How many fixes. */
    public int size() {
        return lon.length;
    }
}
