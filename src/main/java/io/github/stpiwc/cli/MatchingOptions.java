package io.github.stpiwc.cli;

import io.github.stpiwc.iwc.IwcParameters;
import io.github.stpiwc.iwc.Variant;
import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.network.SegmentIndex;
import io.github.stpiwc.osm.RoadProfile;
import io.github.stpiwc.stp.CandidateRule;
import io.github.stpiwc.stp.StpParameters;
import io.github.stpiwc.tp.TpParameters;
import io.github.stpiwc.trajectory.SpeedUnit;
import io.github.stpiwc.trajectory.TripOptions;
import java.time.ZoneId;
import java.util.ArrayList;
import java.util.EnumSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import picocli.CommandLine.Option;

/** The options every matching command shares: road profile, STP window, IWC weights, trip reading. */
final class MatchingOptions {

    @Option(names = "--profile", paramLabel = "car|all", defaultValue = "car",
            description = "Which OSM ways are roads: car (motor roads; default) or all (every highway, "
                    + "footways included: the thesis's behaviour).")
    String profile;

    @Option(names = "--variant", split = ",", paramLabel = "V",
            description = "IWC variants to run, comma-separated: S0 (constant weights), GV (generalized), "
                    + "AV (advanced), iwc (classic STP-IWC), TP (topology-aware, beyond the thesis), or all (default).")
    List<String> variants = new ArrayList<>(List.of("all"));

    @Option(names = "--window", paramLabel = "intersects|endpoints", defaultValue = "intersects",
            description = "Candidates of the STP window: segments that intersect it (default) or, as the thesis, "
                    + "only segments with both end nodes inside it.")
    String window;

    @Option(names = "--window-index", paramLabel = "grid|strtree|none", defaultValue = "grid",
            description = "Find window segments in a uniform grid (default), a JTS STR-tree, or scan every segment "
                    + "of the map for every point, as the thesis does (none).")
    String windowIndex;

    @Option(names = "--min-distance", paramLabel = "M", defaultValue = "5",
            description = "Least semi-major axis L of the window, and the margin when a fix jumps farther than its "
                    + "speed allows [m] (default: ${DEFAULT-VALUE}).")
    double minDistanceM;

    @Option(names = "--min-axis", paramLabel = "M", defaultValue = "5",
            description = "Least semi-minor axis and half-side of the window [m] (default: ${DEFAULT-VALUE}).")
    double minAxisM;

    @Option(names = "--max-axis", paramLabel = "M", defaultValue = "300",
            description = "Greatest semi-major axis L, so a long time gap cannot make a huge window [m] "
                    + "(default: ${DEFAULT-VALUE}).")
    double maxAxisM;

    @Option(names = "--grow-if-empty", paramLabel = "N", defaultValue = "4",
            description = "Times an empty window is doubled about its centre before the point is reported "
                    + "unmatched; 0 is the thesis's behaviour (default: ${DEFAULT-VALUE}).")
    int growIfEmpty;

    @Option(names = "--wd", paramLabel = "W", defaultValue = "0.5",
            description = "Constant distance weight W_d of variant S0, in [0, 1]; W_a = 1 - W_d "
                    + "(default: ${DEFAULT-VALUE}).")
    double wd;

    @Option(names = "--eps-distance", paramLabel = "M", defaultValue = "0.1",
            description = "Floor of the distance d before its reciprocal is taken (AV, iwc) [m] "
                    + "(default: ${DEFAULT-VALUE}).")
    double epsDistanceM;

    @Option(names = "--eps-angle", paramLabel = "RAD", defaultValue = "0.05",
            description = "Floor of the angles a and b before their reciprocals are taken (AV, iwc) [rad] "
                    + "(default: ${DEFAULT-VALUE}, about 3 degrees).")
    double epsAngleRad;

    @Option(names = "--tp-lag", paramLabel = "0|1|2|full", defaultValue = "2",
            description = "TP: points a match waits for before it is decided online (0, 1 or 2), or full for the "
                    + "offline best path over the whole trip (default: ${DEFAULT-VALUE}).")
    String tpLag;

    @Option(names = "--tp-radius", paramLabel = "M", defaultValue = "80",
            description = "TP: candidates are the segments within this distance of a fix [m] (default: ${DEFAULT-VALUE}).")
    double tpRadiusM;

    @Option(names = "--tp-sigma", paramLabel = "M", defaultValue = "8",
            description = "TP: standard deviation of GPS error, scale of the distance term [m] (default: ${DEFAULT-VALUE}).")
    double tpSigmaM;

    @Option(names = "--tp-heading", paramLabel = "K", defaultValue = "2",
            description = "TP: weight of the heading term -K(1 - cos a) [1] (default: ${DEFAULT-VALUE}).")
    double tpHeading;

    @Option(names = "--tp-beta", paramLabel = "M", defaultValue = "5",
            description = "TP: scale of the transition term -|route - straight| / beta [m] (default: ${DEFAULT-VALUE}).")
    double tpBetaM;

    @Option(names = "--tp-uturn", paramLabel = "M", defaultValue = "50",
            description = "TP: route length charged for a U-turn inside a segment [m] (default: ${DEFAULT-VALUE}).")
    double tpUturnM;

    @Option(names = "--tp-max-gap", paramLabel = "S", defaultValue = "60",
            description = "TP: a time gap longer than this restarts the path [s] (default: ${DEFAULT-VALUE}).")
    double tpMaxGapS;

    @Option(names = "--tp-min-move", paramLabel = "M", defaultValue = "6",
            description = "TP: a fix closer than this to the last fix used is no new observation and shares its "
                    + "match [m] (default: ${DEFAULT-VALUE}).")
    double tpMinMoveM;

    @Option(names = "--speed-unit", paramLabel = "mps|kmh", defaultValue = "mps",
            description = "Unit of the speed column of a plain CSV trip: mps (m/s, default) or kmh (km/h).")
    String speedUnit;

    @Option(names = "--skip-bad-rows",
            description = "Skip trip rows that cannot be read (and report how many) instead of stopping at the first.")
    boolean skipBadRows;

    @Option(names = "--zone", paramLabel = "ZONE", defaultValue = "UTC",
            description = "Time zone of trip timestamps that carry no offset, such as the MATLAB export's "
                    + "(default: ${DEFAULT-VALUE}).")
    String zone;

    RoadProfile roadProfile() {
        return switch (profile.toLowerCase(Locale.ROOT)) {
            case "car" -> RoadProfile.CAR;
            case "all" -> RoadProfile.ALL;
            default -> throw new IllegalArgumentException("--profile: unknown profile '" + profile
                    + "': choose one of car, all");
        };
    }

    Set<Variant> variantSet() {
        Set<Variant> out = EnumSet.noneOf(Variant.class);
        for (String v : variants) {
            if (v.trim().equalsIgnoreCase("all")) {
                out.addAll(EnumSet.allOf(Variant.class));
            } else {
                out.add(Variant.ofCode(v));
            }
        }
        return out;
    }

    MatchOptions matchOptions() {
        CandidateRule rule = switch (window.toLowerCase(Locale.ROOT)) {
            case "intersects" -> CandidateRule.INTERSECTS;
            case "endpoints" -> CandidateRule.ENDPOINTS;
            default -> throw new IllegalArgumentException("--window: unknown rule '" + window
                    + "': choose one of intersects, endpoints");
        };
        SegmentIndex index = switch (windowIndex.toLowerCase(Locale.ROOT)) {
            case "grid" -> SegmentIndex.GRID;
            case "strtree" -> SegmentIndex.STRTREE;
            case "none" -> SegmentIndex.NONE;
            default -> throw new IllegalArgumentException("--window-index: unknown index '" + windowIndex
                    + "': choose one of grid, strtree, none");
        };
        int lag;
        if (tpLag.equalsIgnoreCase("full")) {
            lag = TpParameters.FULL_LAG;
        } else {
            try {
                lag = Integer.parseInt(tpLag.trim());
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException("--tp-lag must be 0, 1, 2 or full, got '" + tpLag + "'");
            }
        }
        return new MatchOptions(new StpParameters(minDistanceM, minAxisM, maxAxisM, growIfEmpty, rule, index),
                new IwcParameters(wd, epsDistanceM, epsAngleRad),
                new TpParameters(lag, tpRadiusM, tpSigmaM, tpHeading, tpBetaM, tpUturnM, tpMaxGapS, tpMinMoveM));
    }

    TripOptions tripOptions() {
        SpeedUnit unit = switch (speedUnit.toLowerCase(Locale.ROOT)) {
            case "mps", "m/s" -> SpeedUnit.MPS;
            case "kmh", "km/h" -> SpeedUnit.KMH;
            default -> throw new IllegalArgumentException("--speed-unit: unknown unit '" + speedUnit
                    + "': choose one of mps, kmh");
        };
        ZoneId z;
        try {
            z = ZoneId.of(zone);
        } catch (java.time.DateTimeException e) {
            throw new IllegalArgumentException("--zone: unknown time zone '" + zone + "' (e.g. UTC, Europe/Rome)");
        }
        return new TripOptions(unit, skipBadRows, z);
    }
}
