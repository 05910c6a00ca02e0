package io.github.stpiwc.api;

import io.github.stpiwc.api.MatchParameter.Codec;
import io.github.stpiwc.api.MatchParameter.Group;
import io.github.stpiwc.osm.LoadOptions;
import io.github.stpiwc.tp.TpParameters;
import io.github.stpiwc.trajectory.TripOptions;
import java.lang.reflect.Constructor;
import java.lang.reflect.InvocationTargetException;
import java.lang.reflect.RecordComponent;
import java.time.DateTimeException;
import java.time.ZoneId;
import java.util.EnumSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Every matching parameter, declared once: the CLI's commands and the fleet launcher offer these as
 * flags, in this order, with the defaults of the records' {@code defaults()}. A parameter is one row
 * here naming its record component: its default is read from the default record, its value written
 * by building the records with their canonical constructors (so a record checks its parameters
 * together, as always), and a record's complaint naming the component is told with the parameter's
 * name ({@link #inNames}). Adding a parameter to a record and one row here is all a front end needs.
 */
public final class MatchParameters {

    /** TP's lag: 0, 1 or 2 online, or {@code full} offline. */
    private static final Codec LAG = new Codec() {
        @Override
        public Object parse(String text) {
            if (text.trim().equalsIgnoreCase("full")) {
                return TpParameters.FULL_LAG;
            }
            try {
                int lag = Integer.parseInt(text.trim());
                if (lag >= 0 && lag <= TpParameters.MAX_ONLINE_LAG) {
                    return lag;
                }
            } catch (NumberFormatException e) {
                // told below
            }
            throw new IllegalArgumentException("must be 0, 1, 2 or full, got '" + text + "'");
        }

        @Override
        public String format(Object value) {
            return value.equals(TpParameters.FULL_LAG) ? "full" : String.valueOf(value);
        }
    };

    /** A time zone by its id. */
    private static final Codec ZONE = new Codec() {
        @Override
        public Object parse(String text) {
            try {
                return ZoneId.of(text);
            } catch (DateTimeException e) {
                throw new IllegalArgumentException("unknown time zone '" + text + "' (e.g. UTC, Europe/Rome)");
            }
        }

        @Override
        public String format(Object value) {
            return value.toString();
        }
    };

    /** The most a map's budget of bytes may be raised to: 1 PiB [bytes]. */
    private static final double MAX_BYTES = 0x1p50;
    /** The most a map's budget of nodes, ways, relations or strings may be raised to: ten times the planet's nodes. */
    private static final double MAX_COUNT = 1e11;

    /** Every parameter, in the order of help; each number with the range of values it takes. */
    public static final List<MatchParameter> ALL = List.of(
            told("window", "intersects|endpoints", Group.STP, "stp.rule", "Candidates of the STP window: segments that "
                    + "intersect it (default) or, as the thesis, only segments with both end nodes inside it"),
            told("window-index", "grid|strtree|none", Group.STP, "stp.index", "Find window segments in a uniform grid "
                    + "(default), a JTS STR-tree, or scan every segment of the map for every point, as the thesis does "
                    + "(none)"),
            shown("min-distance", "M", Group.STP, "m", "stp.minDistanceM", "Least semi-major axis L of the window, and "
                    + "the margin when a fix jumps farther than its speed allows").within(0, true, 10_000),
            shown("min-axis", "M", Group.STP, "m", "stp.minAxisM", "Least semi-minor axis and half-side of the window")
                    .within(0, true, 10_000),
            shown("max-axis", "M", Group.STP, "m", "stp.maxAxisM", "Greatest semi-major axis L, so a long time gap "
                    + "cannot make a huge window").within(0, true, 100_000),
            shown("grow-if-empty", "N", Group.STP, null, "stp.growIfEmpty", "Times an empty window is doubled about "
                    + "its centre before the point is reported unmatched; 0 is the thesis's behaviour")
                    .within(0, false, 30),
            shown("wd", "W", Group.IWC, null, "iwc.constantWd", "Constant distance weight W_d of variant S0, in "
                    + "[0, 1]; W_a = 1 - W_d").within(0, false, 1),
            shown("eps-distance", "M", Group.IWC, "m", "iwc.epsDistanceM", "Floor of the distance d before its "
                    + "reciprocal is taken (AV, iwc)").within(0, true, 1_000),
            new MatchParameter("eps-angle", "RAD", Group.IWC, "rad", "Floor of the angles a and b before their "
                    + "reciprocals are taken (AV, iwc)", ", about 3 degrees", "iwc.epsAngleRad", null)
                    .within(0, true, Math.PI),
            new MatchParameter("tp-lag", "0|1|2|full", Group.TP, null, "TP: points a match waits for before it is "
                    + "decided online (0, 1 or 2), or full for the offline best path over the whole trip", "",
                    "tp.lag", LAG),
            shown("tp-radius", "M", Group.TP, "m", "tp.radiusM", "TP: candidates are the segments within this "
                    + "distance of a fix").within(0, true, 10_000),
            shown("tp-sigma", "M", Group.TP, "m", "tp.sigmaM", "TP: standard deviation of GPS error, scale of the "
                    + "distance term").within(0, true, 10_000),
            shown("tp-heading", "K", Group.TP, "1", "tp.headingWeight", "TP: weight of the heading term "
                    + "-K(1 - cos a)").within(0, false, 1_000),
            shown("tp-beta", "M", Group.TP, "m", "tp.betaM", "TP: scale of the transition term "
                    + "-|route - straight| / beta").within(0, true, 100_000),
            shown("tp-uturn", "M", Group.TP, "m", "tp.uTurnPenaltyM", "TP: route length charged for a U-turn inside "
                    + "a segment").within(0, false, 1_000_000),
            shown("tp-max-speed", "M/S", Group.TP, "m/s", "tp.maxSpeedMps", "TP: the fastest a vehicle drives; in a "
                    + "time gap dt it reaches at most this times dt of road (or the STP window's 2L when more), and a "
                    + "fix that no candidate can reach restarts the path").within(0, true, 1_000),
            shown("tp-detour", "K", Group.TP, "1", "tp.detourFactor", "TP: a route between two fixes is at most K "
                    + "times their straight distance (or the STP window's 2L when more)").within(1, false, 1_000),
            shown("tp-min-move", "M", Group.TP, "m", "tp.minMoveM", "TP: a fix closer than this to the last fix "
                    + "used is no new observation and shares its match").within(0, false, 10_000),
            shown("tp-node-uturn", "M", Group.TP, "m", "tp.nodeUTurnM", "TP: route length charged for a U-turn at a "
                    + "node (leaving it by the segment the drive came in on)").within(0, false, 1_000_000),
            shown("tp-back-step", "M", Group.TP, "m", "tp.backStepM", "TP: a step back along a segment up to this is "
                    + "GPS noise; a longer one is driven (round a loop, or two U-turns on a two-way segment; on a "
                    + "oneway without a loop back, not at all)").within(0, false, 10_000),
            shown("tp-sparse-sigma", "M", Group.TP, "m", "tp.sparseSigmaM", "TP: sigma of the distance term for a fix "
                    + "that came --tp-sparse-gap or more after the fix before it").within(0, true, 10_000),
            shown("tp-sparse-gap", "S", Group.TP, "s", "tp.sparseGapS", "TP: the time gap from which a fix is weighed "
                    + "with --tp-sparse-sigma").within(0, true, 1_000_000),
            shown("tp-turn-cost", "M", Group.TP, "m", "tp.turnCostM", "TP: F of the route length charged for a turn "
                    + "by an angle d at a junction, F(e^-(180 - d)/45 - e^-4) (d in degrees; Valhalla's map matching "
                    + "for cars: F = 200); 0 prices no turn and is faster").within(0, false, 1_000_000),
            shown("tp-max-wait", "S", Group.TP, "s", "tp.maxWaitS", "TP online: the longest a fix waits for its lag; "
                    + "while the vehicle stands its fixes bring no observation, so the last one used is decided this "
                    + "long after it and those that follow are given out as they come (Infinity: until it moves)")
                    .within(0, true, Double.POSITIVE_INFINITY),
            told("speed-unit", "mps|kmh", Group.TRIP, "speedUnit", "Unit of the speed column of a plain CSV trip: mps "
                    + "(m/s, default) or kmh (km/h)"),
            told("time-unit", "auto|s|ms|us|ns", Group.TRIP, "epochUnit", "Unit of epoch timestamps: auto (told by "
                    + "magnitude: seconds below 10^11, then milliseconds, microseconds, nanoseconds; default), s, ms, "
                    + "us or ns"),
            told("trip-column", "NAME", Group.TRIP, "columns.trip", "The CSV column that says which trip a row "
                    + "belongs to (default: the first of track_id, trip_id, trip, vehicle_id, id that the header has; "
                    + "none: one trip per file)"),
            told("lat-column", "NAME", Group.TRIP, "columns.latitude", "The latitude column of a CSV trip, in degrees "
                    + "(default: latitude or lat)"),
            told("lon-column", "NAME", Group.TRIP, "columns.longitude", "The longitude column of a CSV trip, in "
                    + "degrees (default: longitude, lon, lng or long)"),
            told("time-column", "NAME", Group.TRIP, "columns.time", "The time column of a CSV trip (default: "
                    + "timestamp, time or datetime; a trip without one is matched by TP and nearest only)"),
            told("speed-column", "NAME", Group.TRIP, "columns.speed", "The speed column of a CSV trip (default: "
                    + "speed, or speed_mps/speed_kmh and the like, whose name sets the unit; else --speed-unit)"),
            told("skip-bad-rows", "", Group.TRIP, "skipBadRows", "Skip trip rows that cannot be read (and report "
                    + "how many) instead of stopping at the first"),
            new MatchParameter("zone", "ZONE", Group.TRIP, null, "Time zone of trip timestamps that carry no offset, "
                    + "such as the MATLAB export's", "", "zone", ZONE),
            shown("max-map-bytes", "BYTES", Group.MAP, "bytes", "maxBytes", "A map's budget of uncompressed "
                    + "bytes, all PBF blocks together or the XML as inflated: past it the map is refused at once "
                    + "(the default holds a large country extract)").within(1, false, MAX_BYTES),
            shown("max-map-nodes", "N", Group.MAP, null, "maxNodes", "A map's budget of nodes")
                    .within(1, false, MAX_COUNT),
            shown("max-map-ways", "N", Group.MAP, null, "maxWays", "A map's budget of ways")
                    .within(1, false, MAX_COUNT),
            shown("max-map-relations", "N", Group.MAP, null, "maxRelations", "A map's budget of relations")
                    .within(1, false, MAX_COUNT),
            shown("max-map-strings", "N", Group.MAP, null, "maxStrings", "A map's budget of strings: all PBF "
                    + "string tables together, or the XML's tag keys and values").within(1, false, MAX_COUNT),
            shown("max-map-inflation", "K", Group.MAP, "1", "maxInflation", "How many times its compressed size a "
                    + "PBF block over 1 MiB may inflate to (real maps: about 2)").within(1, false, 1_000),
            shown("max-map-string-bytes", "BYTES", Group.MAP, "bytes", "maxStringBytes", "A map's budget of bytes "
                    + "for one string: a PBF string-table entry, or an XML tag with its attributes (OSM allows 255 "
                    + "characters a value)").within(1, false, 1 << 30));

    private MatchParameters() {
    }

    private static MatchParameter shown(String name, String label, Group group, String unit, String path, String text) {
        return new MatchParameter(name, label, group, unit, text, "", path, null);
    }

    private static MatchParameter told(String name, String label, Group group, String path, String text) {
        return new MatchParameter(name, label, group, null, text, null, path, null);
    }

    /** The parameters of some stages, in the order of help. */
    public static List<MatchParameter> of(Set<Group> groups) {
        return ALL.stream().filter(p -> groups.contains(p.group())).toList();
    }

    /** The parameters of every stage but trip reading: what shapes a match, as {@link MatchOptions} holds it. */
    public static Set<Group> matching() {
        return EnumSet.of(Group.STP, Group.IWC, Group.TP);
    }

    /** The default of a parameter, from the records' {@code defaults()}; {@code null} for none. */
    public static Object defaultValue(MatchParameter p) {
        return read(rootDefaults(p), p.path());
    }

    /** The type of a parameter's value: its record component's. */
    public static Class<?> type(MatchParameter p) {
        Class<?> c = rootDefaults(p).getClass();
        String[] parts = p.path().split("\\.");
        for (String part : parts) {
            c = component(c, part).getType();
        }
        return c;
    }

    /** The value a parameter has in some options: {@link MatchOptions} or {@link TripOptions}, as its group says. */
    public static Object valueIn(Record options, MatchParameter p) {
        return read(options, p.path());
    }

    /**
     * The match options of some parameter values; a parameter without a value keeps its default.
     *
     * @throws IllegalArgumentException when a record refuses the values, naming its components (see {@link #inNames})
     */
    public static MatchOptions matchOptions(Map<MatchParameter, Object> values) {
        MatchOptions built = build(MatchOptions.defaults(), "", values, matching());
        requireInRange(values, matching());
        return built;
    }

    /** The trip options of some parameter values, as {@link #matchOptions}. */
    public static TripOptions tripOptions(Map<MatchParameter, Object> values) {
        TripOptions built = build(TripOptions.defaults(), "", values, EnumSet.of(Group.TRIP));
        requireInRange(values, EnumSet.of(Group.TRIP));
        return built;
    }

    /**
     * The budgets of reading a map: the defaults with the values given (by parameter, of group
     * {@link Group#MAP}).
     *
     * @throws IllegalArgumentException when the record refuses a value (naming its component)
     */
    public static LoadOptions loadOptions(Map<MatchParameter, Object> values) {
        LoadOptions built = build(LoadOptions.defaults(), "", values, EnumSet.of(Group.MAP));
        requireInRange(values, EnumSet.of(Group.MAP));
        return built;
    }

    /**
     * Refuses the first value, in the order of help, outside its parameter's range: the message names
     * its component (told with the parameter's name by {@link #inNames}), the range and the unit.
     * Checked once the records are built, so that a value a record refuses is told in the record's
     * words, as before; the ranges add the bounds the records do not have (most of them upper ones).
     */
    private static void requireInRange(Map<MatchParameter, Object> values, Set<Group> groups) {
        for (MatchParameter p : ALL) {
            Object v = values.get(p);
            if (p.range() != null && groups.contains(p.group()) && v instanceof Number n && !p.range().contains(n)) {
                Class<?> t = type(p);
                boolean whole = t == int.class || t == long.class || t == Integer.class || t == Long.class;
                String unit = p.unit() == null || p.unit().equals("1") ? "" : " " + p.unit();
                throw new IllegalArgumentException(p.component() + " must be in " + p.range().text(whole) + unit
                        + ", got " + p.format(n));
            }
        }
    }

    private static final Pattern WORD = Pattern.compile("\\b[a-z][A-Za-z]*\\b");

    /**
     * A record's message with the names of its components replaced by the names of their parameters,
     * each with a prefix ({@code "--"} to speak in flags).
     */
    public static String inNames(String message, String prefix) {
        Matcher m = WORD.matcher(message);
        StringBuilder sb = new StringBuilder();
        while (m.find()) {
            String replacement = m.group();
            for (MatchParameter p : ALL) {
                if (p.component().equals(m.group())) {
                    replacement = prefix + p.name();
                    break;
                }
            }
            m.appendReplacement(sb, Matcher.quoteReplacement(replacement));
        }
        m.appendTail(sb);
        return sb.toString();
    }

    private static Record rootDefaults(MatchParameter p) {
        return switch (p.group()) {
            case TRIP -> TripOptions.defaults();
            case MAP -> LoadOptions.defaults();
            case STP, IWC, TP -> MatchOptions.defaults();
        };
    }

    private static Object read(Record r, String path) {
        Object v = r;
        for (String part : path.split("\\.")) {
            v = access(component(v.getClass(), part), v);
        }
        return v;
    }

    private static RecordComponent component(Class<?> record, String name) {
        for (RecordComponent c : record.getRecordComponents()) {
            if (c.getName().equals(name)) {
                return c;
            }
        }
        throw new IllegalStateException(record.getSimpleName() + " has no component " + name);
    }

    private static Object access(RecordComponent c, Object record) {
        try {
            return c.getAccessor().invoke(record);
        } catch (IllegalAccessException | InvocationTargetException e) {
            throw new IllegalStateException("cannot read " + c, e);
        }
    }

    /** A record like {@code defaults} with the values whose path lies under {@code prefix}; records inside built alike. */
    @SuppressWarnings("unchecked")
    private static <R extends Record> R build(R defaults, String prefix, Map<MatchParameter, Object> values,
                                              Set<Group> groups) {
        RecordComponent[] cs = defaults.getClass().getRecordComponents();
        Object[] args = new Object[cs.length];
        Class<?>[] types = new Class<?>[cs.length];
        boolean changed = false;
        for (int i = 0; i < cs.length; i++) {
            String path = prefix + cs[i].getName();
            types[i] = cs[i].getType();
            args[i] = access(cs[i], defaults);
            for (Map.Entry<MatchParameter, Object> e : values.entrySet()) {
                boolean mine = groups.contains(e.getKey().group()) && e.getValue() != null;
                if (mine && e.getKey().path().equals(path)) {
                    args[i] = e.getValue();
                    changed = true;
                } else if (mine && e.getKey().path().startsWith(path + ".") && args[i] instanceof Record inner) {
                    args[i] = build(inner, path + ".", values, groups);
                    changed = true;
                    break;
                }
            }
        }
        if (!changed) {
            return defaults;
        }
        try {
            Constructor<?> canonical = defaults.getClass().getDeclaredConstructor(types);
            return (R) canonical.newInstance(args);
        } catch (InvocationTargetException e) {
            if (e.getCause() instanceof IllegalArgumentException iae) {
                throw iae;
            }
            throw new IllegalStateException(e.getCause());
        } catch (ReflectiveOperationException e) {
            throw new IllegalStateException("cannot build " + defaults.getClass().getSimpleName(), e);
        }
    }
}
