package io.github.stpiwc.trajectory;

import io.github.stpiwc.InputException;
import java.util.regex.Pattern;

/**
 * Coordinates and speeds as people write them: plain decimal numbers ({@code 41.7266},
 * {@code -0.5}, {@code 1.2e-3}), not Java's further syntax, which {@link Double#parseDouble} also
 * takes ({@code 0x1.4dp5} is 41.625; {@code 41.7266f} and {@code 12.6158d} pass as 41.7266 and
 * 12.6158). {@code NaN} and {@code Infinity} are read, for the caller to refuse as not finite.
 */
final class Decimals {

    private static final Pattern DECIMAL = Pattern.compile("[+-]?(\\d+\\.?\\d*|\\.\\d+)([eE][+-]?\\d+)?");
    private static final Pattern NOT_FINITE = Pattern.compile("[+-]?(NaN|Infinity)");
    private static final Pattern JAVA_ONLY = Pattern.compile("(?i)[+-]?(0x.*|.*[\\d.][fd])");

    /**
     * The longest text read as a number [characters]: a double needs 17 significant digits, and
     * people who pad them with zeros stay well below this. A longer one is refused before it is parsed.
     */
    static final int MAX_CHARS = 100;

    private Decimals() {
    }

    /**
     * The number a plain decimal text names.
     *
     * @throws NumberFormatException when it is not one; {@link TooLong} when it is longer than
     *                               {@link #MAX_CHARS}, whose message says so
     */
    static double parse(String text) {
        if (text.length() > MAX_CHARS) {
            throw new TooLong(text);
        }
        if (DECIMAL.matcher(text).matches() || NOT_FINITE.matcher(text).matches()) {
            return Double.parseDouble(text);
        }
        throw new NumberFormatException("not a plain decimal number: " + text);
    }

    /** A text too long to be read as a number: its message, after the field's name, says how long. */
    static final class TooLong extends NumberFormatException {
        TooLong(String text) {
            super(InputException.excerpt(text) + " has " + text.length() + " characters, more than any number "
                    + "(at most " + MAX_CHARS + ")");
        }
    }

    /** What a message adds about a text Java would read as a number: empty for any other. */
    static String hint(String text) {
        return JAVA_ONLY.matcher(text.trim()).matches()
                ? " (plain decimal numbers only: no hexadecimal, no f or d suffix)" : "";
    }
}
