package io.github.stpiwc;

import java.nio.file.Path;
import java.util.Locale;

/**
 * Bad input: a file that cannot be read as what it should be. The message is one line naming the
 * file, the line (and column, for XML) where known, and the problem, as
 * {@code file:line:column: problem}. Line breaks and other control characters in the problem are
 * escaped, so a value quoted from the file can never spread the message over several lines.
 */
public final class InputException extends RuntimeException {

    /** Longest value from the file that {@link #excerpt} quotes whole [characters]. */
    private static final int EXCERPT_CHARS = 40;
    /** Longest problem kept in the message [characters]. */
    private static final int PROBLEM_CHARS = 1000;

    /**
     * What the user may change so that the input is read anyway: said in the library's words in the
     * message, and in its own words (a flag) by a front end that asks {@link #remedy()}.
     */
    public enum Remedy {
        /** Nothing but mending the file. */
        NONE(""),
        /** Skipping unreadable rows ({@code TripOptions.skipBadRows}). */
        SKIP_BAD_ROWS(" (or skip bad rows: TripOptions.skipBadRows)"),
        /** Reading with the road profile {@code ALL}, which keeps every highway. */
        PROFILE_ALL(" (try the road profile ALL)"),
        /** Naming the columns the reader does not know ({@code TripOptions.columns}). */
        NAME_COLUMNS(" (or name the columns: TripOptions.columns)"),
        /** Raising the map's budget of uncompressed bytes ({@code LoadOptions.maxBytes}). */
        MAP_BYTES(" (or raise the budget: LoadOptions.withMaxBytes)"),
        /** Raising the map's budget of nodes ({@code LoadOptions.maxNodes}). */
        MAP_NODES(" (or raise the budget: LoadOptions.withMaxNodes)"),
        /** Raising the map's budget of ways ({@code LoadOptions.maxWays}). */
        MAP_WAYS(" (or raise the budget: LoadOptions.withMaxWays)"),
        /** Raising the map's budget of relations ({@code LoadOptions.maxRelations}). */
        MAP_RELATIONS(" (or raise the budget: LoadOptions.withMaxRelations)"),
        /** Raising the map's budget of strings ({@code LoadOptions.maxStrings}). */
        MAP_STRINGS(" (or raise the budget: LoadOptions.withMaxStrings)"),
        /** Raising how far a map's block may inflate ({@code LoadOptions.maxInflation}). */
        MAP_INFLATION(" (or raise the bound: LoadOptions.withMaxInflation)"),
        /** Raising the map's budget of bytes for one string ({@code LoadOptions.maxStringBytes}). */
        MAP_STRING_BYTES(" (or raise the budget: LoadOptions.withMaxStringBytes)");

        private final String words;

        Remedy(String words) {
            this.words = words;
        }
    }

    private final transient Path file;
    private final Remedy remedy;
    private final long line;
    private final long column;
    private final String problem;

    /**
     * @param file    the file at fault
     * @param line    1-based line, or 0 when the problem is not on one line
     * @param column  1-based column, or 0 when unknown
     * @param problem what is wrong, and what to change where that is clear
     */
    public InputException(Path file, long line, long column, String problem) {
        this(file, line, column, problem, Remedy.NONE);
    }

    /** The same, with what the user may change so that the input is read anyway. */
    public InputException(Path file, long line, long column, String problem, Remedy remedy) {
        super(format(file, line, column, oneLine(problem) + remedy.words));
        this.file = file;
        this.line = line;
        this.column = column;
        this.problem = oneLine(problem);
        this.remedy = remedy;
    }

    /** The same, caused by a lower-level failure (kept for debugging, never printed by the CLI). */
    public InputException(Path file, long line, long column, String problem, Throwable cause) {
        this(file, line, column, problem);
        initCause(cause);
    }

    /**
     * A value from the file as a message quotes it: in single quotes, control characters escaped,
     * cut after {@value #EXCERPT_CHARS} characters.
     */
    public static String excerpt(String value) {
        String v = String.valueOf(value);
        return "'" + oneLine(v.length() > EXCERPT_CHARS ? v.substring(0, EXCERPT_CHARS) + "..." : v) + "'";
    }

    /** The text with line breaks, tabs and other control characters escaped, cut after {@value #PROBLEM_CHARS}. */
    static String oneLine(String text) {
        return escaped(text, PROBLEM_CHARS);
    }

    /**
     * A text from a file (a trip's name, a file name) as a line of output may hold it: line breaks,
     * tabs, NUL and the other control characters escaped ({@code \n}, {@code \u0000}), so that it can
     * neither break the line nor forge another.
     */
    public static String printable(String text) {
        return escaped(text, Integer.MAX_VALUE);
    }

    private static String escaped(String text, int maxChars) {
        String t = String.valueOf(text);
        StringBuilder sb = new StringBuilder(Math.min(t.length(), maxChars) + 8);
        for (int i = 0; i < t.length(); i++) {
            if (sb.length() >= maxChars) {
                sb.append("...");
                break;
            }
            char c = t.charAt(i);
            switch (c) {
                case '\n' -> sb.append("\\n");
                case '\r' -> sb.append("\\r");
                case '\t' -> sb.append("\\t");
                default -> {
                    if (Character.isISOControl(c) || c == '\u2028' || c == '\u2029') {
                        sb.append(String.format(Locale.ROOT, "\\u%04x", (int) c));
                    } else {
                        sb.append(c);
                    }
                }
            }
        }
        return sb.toString();
    }

    private static String format(Path file, long line, long column, String problem) {
        StringBuilder sb = new StringBuilder(String.valueOf(file));
        if (line > 0) {
            sb.append(':').append(line);
            if (column > 0) {
                sb.append(':').append(column);
            }
        }
        return sb.append(": ").append(problem).toString();
    }

    public Path file() {
        return file;
    }

    public long line() {
        return line;
    }

    public long column() {
        return column;
    }

    /** What the user may change so that the input is read anyway. */
    public Remedy remedy() {
        return remedy;
    }

    /** The message with the remedy in a front end's words instead of the library's. */
    public String messageWithRemedy(String words) {
        return format(file, line, column, problem + words);
    }

    /** The problem, as one line, without the remedy. */
    public String problem() {
        return problem;
    }
}
