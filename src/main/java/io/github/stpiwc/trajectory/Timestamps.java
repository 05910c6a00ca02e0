package io.github.stpiwc.trajectory;

import io.github.stpiwc.InputException;
import java.math.BigDecimal;
import java.time.DateTimeException;
import java.time.Instant;
import java.time.LocalDateTime;
import java.time.OffsetDateTime;
import java.time.ZoneId;
import java.time.format.DateTimeFormatter;
import java.time.format.DateTimeFormatterBuilder;
import java.time.format.DateTimeParseException;
import java.time.temporal.ChronoField;
import java.util.Locale;
import java.util.Map;
import java.util.regex.Pattern;

/**
 * The timestamp forms a trip may use: the MATLAB Mobile export's {@code dd-MMM-yyyy HH:mm:ss.SSS}
 * with Italian (or English) month abbreviations, ISO-8601 with or without an offset, and epoch
 * seconds (fractional allowed). A timestamp without an offset is taken in the given zone. A leap
 * second ({@code 23:59:60}, as a receiver counting UTC writes it) is read as the last instant of its
 * minute, {@code 23:59:59.999999999}, whatever its fraction; a timestamp longer than
 * {@link #MAX_CHARS} is refused before it is parsed.
 */
public final class Timestamps {

    private static final Pattern EPOCH = Pattern.compile("[+-]?\\d+(\\.\\d+)?");
    /** Epoch timestamps outside [1970, 2200) are taken as read in the wrong unit. */
    private static final Instant EPOCH_FIRST = Instant.parse("1970-01-01T00:00:00Z");
    private static final Instant EPOCH_LAST = Instant.parse("2200-01-01T00:00:00Z");
    private static final Pattern MATLAB = Pattern.compile("\\d{1,2}-\\p{L}{3}-\\d{4} .*");
    /**
     * The longest text read as a timestamp [characters]: ISO-8601 with nanoseconds and an offset takes
     * 35, epoch nanoseconds with decimals about 30. A longer one is refused before it is parsed (a
     * number of a million digits took {@link BigDecimal} tens of seconds).
     */
    public static final int MAX_CHARS = 64;
    /** A leap second, {@code hh:mm:60} with its fraction: read as the last instant of its minute. */
    private static final Pattern LEAP_SECOND = Pattern.compile("(\\d{2}:\\d{2}):60(\\.\\d+)?(?!\\d)");

    /** Italian month abbreviations as MATLAB writes them with DateLocale it_IT. */
    private static final Map<Long, String> ITALIAN_MONTHS = Map.ofEntries(
            Map.entry(1L, "gen"), Map.entry(2L, "feb"), Map.entry(3L, "mar"), Map.entry(4L, "apr"),
            Map.entry(5L, "mag"), Map.entry(6L, "giu"), Map.entry(7L, "lug"), Map.entry(8L, "ago"),
            Map.entry(9L, "set"), Map.entry(10L, "ott"), Map.entry(11L, "nov"), Map.entry(12L, "dic"));

    private static final DateTimeFormatter MATLAB_IT = matlab(true);
    private static final DateTimeFormatter MATLAB_EN = matlab(false);

    private Timestamps() {
    }

    private static DateTimeFormatter matlab(boolean italian) {
        DateTimeFormatterBuilder b = new DateTimeFormatterBuilder().parseCaseInsensitive()
                .appendValue(ChronoField.DAY_OF_MONTH, 1, 2, java.time.format.SignStyle.NOT_NEGATIVE)
                .appendLiteral('-');
        if (italian) {
            b.appendText(ChronoField.MONTH_OF_YEAR, ITALIAN_MONTHS);
        } else {
            b.appendPattern("MMM");
        }
        return b.appendLiteral('-').appendPattern("yyyy HH:mm:ss")
                .optionalStart().appendFraction(ChronoField.NANO_OF_SECOND, 1, 9, true).optionalEnd()
                .toFormatter(Locale.ENGLISH);
    }

    /**
     * The instant a timestamp names, epoch values in seconds.
     *
     * @throws IllegalArgumentException naming the forms accepted when it is none of them
     */
    public static Instant parse(String text, ZoneId zone) {
        return parse(text, zone, EpochUnit.S);
    }

    /** Whether a timestamp is an epoch number (in some unit), not a date and time. */
    public static boolean isEpoch(String text) {
        return EPOCH.matcher(text.trim()).matches();
    }

    /**
     * The instant a timestamp names, epoch values in {@code unit} ({@link EpochUnit#AUTO}: by their
     * magnitude).
     *
     * @throws IllegalArgumentException naming the forms accepted when it is none of them
     */
    public static Instant parse(String text, ZoneId zone, EpochUnit unit) {
        String s = text.trim();
        if (s.length() > MAX_CHARS) {
            throw new IllegalArgumentException("timestamp " + InputException.excerpt(s) + " has " + s.length()
                    + " characters, more than any timestamp (at most " + MAX_CHARS + ")");
        }
        // a leap second (23:59:60 UTC; 00:59:60 at +01:00): the last nanosecond of its minute, as
        // java.time has no second 60 and the fix is no less real for it
        s = LEAP_SECOND.matcher(s).replaceFirst("$1:59.999999999");
        try {
            if (EPOCH.matcher(s).matches()) {
                BigDecimal value = new BigDecimal(s);
                EpochUnit u = unit.of(value);
                BigDecimal seconds = u.seconds(value);
                long whole = seconds.setScale(0, java.math.RoundingMode.FLOOR).longValueExact();
                int nanos = seconds.subtract(BigDecimal.valueOf(whole)).movePointRight(9).intValue();
                Instant t = Instant.ofEpochSecond(whole, nanos);
                if (t.isBefore(EPOCH_FIRST) || !t.isBefore(EPOCH_LAST)) {
                    throw new IllegalArgumentException("epoch " + InputException.excerpt(text) + " read as "
                            + u.label() + " is " + t + ", outside 1970..2199: is its unit another (s, ms, µs, ns)?");
                }
                return t;
            }
            if (MATLAB.matcher(s).matches()) {
                try {
                    return LocalDateTime.parse(s, MATLAB_IT).atZone(zone).toInstant();
                } catch (DateTimeParseException e) {
                    return LocalDateTime.parse(s, MATLAB_EN).atZone(zone).toInstant();
                }
            }
            String iso = s.indexOf('T') < 0 && s.length() > 10 && s.charAt(10) == ' '
                    ? s.substring(0, 10) + 'T' + s.substring(11) : s;
            try {
                return OffsetDateTime.parse(iso).toInstant();
            } catch (DateTimeParseException e) {
                return LocalDateTime.parse(iso).atZone(zone).toInstant();
            }
        } catch (DateTimeException | ArithmeticException | NumberFormatException e) {
            // DateTimeException: parsed, but beyond the instants Java can hold (found by fuzzing)
            throw new IllegalArgumentException("unreadable timestamp " + InputException.excerpt(text)
                    + " (expected ISO-8601 such as 2015-01-01T00:00:01Z, epoch seconds or milliseconds, or MATLAB's "
                    + "01-gen-2015 00:00:01.000)");
        }
    }
}
