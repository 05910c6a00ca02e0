package io.github.stpiwc.cli;

import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.iwc.IwcParameters;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.network.SegmentIndex;
import io.github.stpiwc.osm.RoadProfile;
import io.github.stpiwc.stp.CandidateRule;
import io.github.stpiwc.stp.StpParameters;
import io.github.stpiwc.tp.TpParameters;
import io.github.stpiwc.trajectory.EpochUnit;
import io.github.stpiwc.trajectory.SpeedUnit;
import io.github.stpiwc.trajectory.TripOptions;
import java.time.DateTimeException;
import java.time.ZoneId;
import java.util.ArrayList;
import java.util.EnumSet;
import java.util.List;
import java.util.Set;
import picocli.CommandLine.ITypeConverter;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Spec;
import picocli.CommandLine.TypeConversionException;

/**
 * The options every matching command shares: road profile, STP window, IWC weights, TP, trip
 * reading. Their defaults come from the parameter records ({@link Defaults}); enums are parsed by
 * picocli, case-insensitive.
 */
final class MatchingOptions {

    @Spec(Spec.Target.MIXEE)
    CommandSpec spec;

    @Option(names = "--profile", paramLabel = "car|all", defaultValue = "car",
            description = "Which OSM ways are roads: car (motor roads; default) or all (every highway, "
                    + "footways included: the thesis's behaviour).")
    RoadProfile profile;

    @Option(names = "--variant", split = ",", paramLabel = "V",
            description = "Strategies to run, comma-separated: S0 (constant weights), GV (generalized), "
                    + "AV (advanced), iwc (classic STP-IWC), TP (topology-aware, beyond the thesis), nearest "
                    + "(nearest road, the reference), or all (default: the four variants and TP).")
    List<String> variants = new ArrayList<>(List.of("all"));

    @Option(names = "--window", paramLabel = "intersects|endpoints",
            description = "Candidates of the STP window: segments that intersect it (default) or, as the thesis, "
                    + "only segments with both end nodes inside it.")
    CandidateRule window;

    @Option(names = "--window-index", paramLabel = "grid|strtree|none",
            description = "Find window segments in a uniform grid (default), a JTS STR-tree, or scan every segment "
                    + "of the map for every point, as the thesis does (none).")
    SegmentIndex windowIndex;

    @Option(names = "--min-distance", paramLabel = "M",
            description = "Least semi-major axis L of the window, and the margin when a fix jumps farther than its "
                    + "speed allows [m] (default: ${DEFAULT-VALUE}).")
    double minDistanceM;

    @Option(names = "--min-axis", paramLabel = "M",
            description = "Least semi-minor axis and half-side of the window [m] (default: ${DEFAULT-VALUE}).")
    double minAxisM;

    @Option(names = "--max-axis", paramLabel = "M",
            description = "Greatest semi-major axis L, so a long time gap cannot make a huge window [m] "
                    + "(default: ${DEFAULT-VALUE}).")
    double maxAxisM;

    @Option(names = "--grow-if-empty", paramLabel = "N",
            description = "Times an empty window is doubled about its centre before the point is reported "
                    + "unmatched; 0 is the thesis's behaviour (default: ${DEFAULT-VALUE}).")
    int growIfEmpty;

    @Option(names = "--wd", paramLabel = "W",
            description = "Constant distance weight W_d of variant S0, in [0, 1]; W_a = 1 - W_d "
                    + "(default: ${DEFAULT-VALUE}).")
    double wd;

    @Option(names = "--eps-distance", paramLabel = "M",
            description = "Floor of the distance d before its reciprocal is taken (AV, iwc) [m] "
                    + "(default: ${DEFAULT-VALUE}).")
    double epsDistanceM;

    @Option(names = "--eps-angle", paramLabel = "RAD",
            description = "Floor of the angles a and b before their reciprocals are taken (AV, iwc) [rad] "
                    + "(default: ${DEFAULT-VALUE}, about 3 degrees).")
    double epsAngleRad;

    @Option(names = "--tp-lag", paramLabel = "0|1|2|full", converter = LagConverter.class,
            description = "TP: points a match waits for before it is decided online (0, 1 or 2), or full for the "
                    + "offline best path over the whole trip (default: ${DEFAULT-VALUE}).")
    int tpLag;

    @Option(names = "--tp-radius", paramLabel = "M",
            description = "TP: candidates are the segments within this distance of a fix [m] (default: ${DEFAULT-VALUE}).")
    double tpRadiusM;

    @Option(names = "--tp-sigma", paramLabel = "M",
            description = "TP: standard deviation of GPS error, scale of the distance term [m] (default: ${DEFAULT-VALUE}).")
    double tpSigmaM;

    @Option(names = "--tp-heading", paramLabel = "K",
            description = "TP: weight of the heading term -K(1 - cos a) [1] (default: ${DEFAULT-VALUE}).")
    double tpHeading;

    @Option(names = "--tp-beta", paramLabel = "M",
            description = "TP: scale of the transition term -|route - straight| / beta [m] (default: ${DEFAULT-VALUE}).")
    double tpBetaM;

    @Option(names = "--tp-uturn", paramLabel = "M",
            description = "TP: route length charged for a U-turn inside a segment [m] (default: ${DEFAULT-VALUE}).")
    double tpUturnM;

    @Option(names = "--tp-max-speed", paramLabel = "M/S",
            description = "TP: the fastest a vehicle drives; in a time gap dt it reaches at most this times dt of "
                    + "road (or the STP window's 2L when more), and a fix that no candidate can reach restarts the "
                    + "path [m/s] (default: ${DEFAULT-VALUE}).")
    double tpMaxSpeedMps;

    @Option(names = "--tp-detour", paramLabel = "K",
            description = "TP: a route between two fixes is at most K times their straight distance (or the STP "
                    + "window's 2L when more) [1] (default: ${DEFAULT-VALUE}).")
    double tpDetour;

    @Option(names = "--tp-min-move", paramLabel = "M",
            description = "TP: a fix closer than this to the last fix used is no new observation and shares its "
                    + "match [m] (default: ${DEFAULT-VALUE}).")
    double tpMinMoveM;

    @Option(names = "--speed-unit", paramLabel = "mps|kmh",
            description = "Unit of the speed column of a plain CSV trip: mps (m/s, default) or kmh (km/h).")
    SpeedUnit speedUnit;

    @Option(names = "--time-unit", paramLabel = "auto|s|ms|us|ns",
            description = "Unit of epoch timestamps: auto (told by magnitude: seconds below 10^11, then "
                    + "milliseconds, microseconds, nanoseconds; default), s, ms, us or ns.")
    EpochUnit timeUnit;

    @Option(names = "--trip-column", paramLabel = "NAME",
            description = "The CSV column that says which trip a row belongs to (default: the first of track_id, "
                    + "trip_id, trip, vehicle_id, id that the header has; none: one trip per file).")
    String tripColumn;

    @Option(names = "--lat-column", paramLabel = "NAME",
            description = "The latitude column of a CSV trip, in degrees (default: latitude or lat).")
    String latColumn;

    @Option(names = "--lon-column", paramLabel = "NAME",
            description = "The longitude column of a CSV trip, in degrees (default: longitude, lon, lng or long).")
    String lonColumn;

    @Option(names = "--time-column", paramLabel = "NAME",
            description = "The time column of a CSV trip (default: timestamp, time or datetime; a trip without one is "
                    + "matched by TP and nearest only).")
    String timeColumn;

    @Option(names = "--speed-column", paramLabel = "NAME",
            description = "The speed column of a CSV trip (default: speed, or speed_mps/speed_kmh and the like, whose "
                    + "name sets the unit; else --speed-unit).")
    String speedColumn;

    @Option(names = "--skip-bad-rows",
            description = "Skip trip rows that cannot be read (and report how many) instead of stopping at the first.")
    boolean skipBadRows;

    @Option(names = "--zone", paramLabel = "ZONE", converter = ZoneConverter.class,
            description = "Time zone of trip timestamps that carry no offset, such as the MATLAB export's "
                    + "(default: ${DEFAULT-VALUE}).")
    ZoneId zone;

    RoadProfile roadProfile() {
        return profile;
    }

    /** The strategies asked, in strategy order; an unknown code is a bad command line. */
    Set<Strategy> variantSet() {
        Set<Strategy> out = EnumSet.noneOf(Strategy.class);
        for (String v : variants) {
            if (v.trim().equalsIgnoreCase("all")) {
                out.addAll(Strategy.all());
            } else {
                try {
                    out.add(Strategy.ofCode(v));
                } catch (IllegalArgumentException e) {
                    throw new ParameterException(spec.commandLine(), "--variant: " + e.getMessage());
                }
            }
        }
        return out;
    }

    /** The parameter records of the options; a value a record refuses is a bad command line. */
    MatchOptions matchOptions() {
        try {
            return new MatchOptions(new StpParameters(minDistanceM, minAxisM, maxAxisM, growIfEmpty, window, windowIndex),
                    new IwcParameters(wd, epsDistanceM, epsAngleRad),
                    new TpParameters(tpLag, tpRadiusM, tpSigmaM, tpHeading, tpBetaM, tpUturnM,
                            tpMaxSpeedMps, tpDetour, tpMinMoveM));
        } catch (IllegalArgumentException e) {
            throw new ParameterException(spec.commandLine(), Defaults.inFlags(e.getMessage()));
        }
    }

    TripOptions tripOptions() {
        return new TripOptions(speedUnit, skipBadRows, zone, timeUnit,
                new TripOptions.Columns(latColumn, lonColumn, timeColumn, speedColumn, tripColumn));
    }

    /** 0, 1, 2 or full. */
    static final class LagConverter implements ITypeConverter<Integer> {
        @Override
        public Integer convert(String value) {
            if (value.trim().equalsIgnoreCase("full")) {
                return TpParameters.FULL_LAG;
            }
            try {
                int lag = Integer.parseInt(value.trim());
                if (lag >= 0 && lag <= TpParameters.MAX_ONLINE_LAG) {
                    return lag;
                }
            } catch (NumberFormatException e) {
                // told below
            }
            throw new TypeConversionException("must be 0, 1, 2 or full, got '" + value + "'");
        }
    }

    /** A time zone by its id. */
    static final class ZoneConverter implements ITypeConverter<ZoneId> {
        @Override
        public ZoneId convert(String value) {
            try {
                return ZoneId.of(value);
            } catch (DateTimeException e) {
                throw new TypeConversionException("unknown time zone '" + value + "' (e.g. UTC, Europe/Rome)");
            }
        }
    }
}
