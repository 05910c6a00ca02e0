package io.github.stpiwc.api;

import java.util.Locale;

/**
 * One matching parameter as a front end offers it: its name, the label and unit of its value, what
 * it means, and the record component it sets. The list of them is {@link MatchParameters#ALL}; the
 * default, the type and the validation are the record's own.
 *
 * @param name        the name, also the flag without its {@code --} ({@code min-distance})
 * @param label       what the value is called in a synopsis ({@code M}, {@code 0|1|2|full})
 * @param group       the stage it shapes
 * @param unit        the unit of the value ({@code m}, {@code rad}, {@code 1}); {@code null} for none
 * @param text        what it means, one sentence without its unit, default or final stop
 * @param defaultNote said after the default ({@code ", about 3 degrees"}); {@code null} when the text
 *                    itself tells the default (or the parameter has none)
 * @param path        the record component it sets, from {@link MatchOptions} for STP, IWC and TP
 *                    ({@code stp.minDistanceM}), from {@link io.github.stpiwc.trajectory.TripOptions}
 *                    for trip reading ({@code columns.time}), from {@link io.github.stpiwc.osm.LoadOptions}
 *                    for a map's budgets ({@code maxNodes})
 * @param codec       how its value is written, where the type's usual text is not enough; {@code null}
 *                    for the usual text (numbers, enum constants case-insensitive, strings)
 * @param range       the values a number may take, beyond those its record refuses (a radius of 10^308 m
 *                    passes {@code > 0}); {@code null} for a parameter that is no number or has a codec
 */
public record MatchParameter(String name, String label, Group group, String unit, String text, String defaultNote,
                             String path, Codec codec, Range range) {

    /**
     * The values a numeric parameter takes: from {@code least} (excluded when {@code leastExcluded})
     * to {@code most}, both as doubles (every bound here is exact as one).
     */
    public record Range(double least, boolean leastExcluded, double most) {

        public Range {
            if (!(least <= most)) {
                throw new IllegalArgumentException("empty range: " + least + " to " + most);
            }
        }

        /** Whether a value lies in the range (NaN never does). */
        public boolean contains(Number value) {
            double d = value.doubleValue();
            return (leastExcluded ? d > least : d >= least) && d <= most;
        }

        /**
         * The range as a message says it: {@code 0..30} for whole numbers, {@code (0, 10000]} or
         * {@code [1, 1000]} for others.
         */
        public String text(boolean whole) {
            if (whole) {
                return plain(leastExcluded ? least + 1 : least) + ".." + plain(most);
            }
            return (leastExcluded ? "(" : "[") + plain(least) + ", " + plain(most) + "]";
        }

        private static String plain(double d) {
            return d == Math.rint(d) && Math.abs(d) < 1e18 ? Long.toString((long) d) : Double.toString(d);
        }
    }

    /** The stage a parameter shapes. */
    public enum Group {
        /** The STP window and candidate stage ({@link io.github.stpiwc.stp.StpParameters}). */
        STP,
        /** The IWC scoring stage ({@link io.github.stpiwc.iwc.IwcParameters}). */
        IWC,
        /** The topology-aware strategy ({@link io.github.stpiwc.tp.TpParameters}). */
        TP,
        /** How trip files are read ({@link io.github.stpiwc.trajectory.TripOptions}). */
        TRIP,
        /** The budgets of reading a map ({@link io.github.stpiwc.osm.LoadOptions}). */
        MAP
    }

    /** A value's text both ways. */
    public interface Codec {
        /**
         * The value a text means.
         *
         * @throws IllegalArgumentException saying what the text should be
         */
        Object parse(String text);

        /** The text of a value, as a user types it. */
        String format(Object value);
    }

    public MatchParameter {
        if (name == null || label == null || group == null || text == null || path == null) {
            throw new IllegalArgumentException("name, label, group, text and path must be given");
        }
    }

    /** A parameter without a range. */
    public MatchParameter(String name, String label, Group group, String unit, String text, String defaultNote,
                          String path, Codec codec) {
        this(name, label, group, unit, text, defaultNote, path, codec, null);
    }

    /** The same, its values from {@code least} ({@code leastExcluded}: not itself) to {@code most}. */
    public MatchParameter within(double least, boolean leastExcluded, double most) {
        return new MatchParameter(name, label, group, unit, text, defaultNote, path, codec,
                new Range(least, leastExcluded, most));
    }

    /** The command-line flag: {@code --} and the name. */
    public String flag() {
        return "--" + name;
    }

    /** The record component it sets: the last part of its path ({@code minDistanceM}). */
    public String component() {
        return path.substring(path.lastIndexOf('.') + 1);
    }

    /**
     * The sentence of help: the text, the unit in brackets, the default and its note.
     *
     * @param defaultText the default as {@link #format} writes it, or however the front end shows it
     */
    public String description(String defaultText) {
        StringBuilder sb = new StringBuilder(text);
        if (unit != null) {
            sb.append(" [").append(unit).append(']');
        }
        if (defaultNote != null) {
            sb.append(" (default: ").append(defaultText).append(defaultNote).append(')');
        }
        return sb.append('.').toString();
    }

    /** A value as a user types it: 5 rather than 5.0, enum constants in lower case. */
    public String format(Object value) {
        if (codec != null) {
            return codec.format(value);
        }
        if (value instanceof Double d && d == Math.rint(d) && Math.abs(d) < 1e15) {
            return Long.toString(d.longValue());
        }
        if (value instanceof Enum<?> e) {
            return e.name().toLowerCase(Locale.ROOT);
        }
        return String.valueOf(value);
    }
}
