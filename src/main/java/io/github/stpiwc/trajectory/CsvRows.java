package io.github.stpiwc.trajectory;

import io.github.stpiwc.InputException;
import java.io.IOException;
import java.io.StringReader;
import java.math.BigDecimal;
import java.nio.file.Path;
import java.time.Instant;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.apache.commons.csv.CSVFormat;
import org.apache.commons.csv.CSVParser;
import org.apache.commons.csv.CSVRecord;

/**
 * The rows of a trip CSV, one line at a time: the columns a header names ({@link CsvLayout}: the
 * usual names or those {@link TripOptions#columns()} gives), each row read by the rules every trip
 * reader keeps (coordinates in degrees with '.' as the decimal separator and in range, timestamps by
 * {@link Timestamps} in {@link TripOptions#zone()} and {@link TripOptions#epochUnit()}, the speed in
 * its column's unit). {@link CsvTripReader} reads a whole file with it; a stream of lines (a fleet's
 * fixes, a file read as it comes, a topic whose records are rows) reads each line as it arrives.
 * Not thread-safe: it remembers the unit of the first epoch timestamp it read.
 */
public final class CsvRows {

    private final CsvLayout layout;
    private final char delimiter;
    private final TripOptions options;
    private final CSVFormat quoted;
    /** Splits an unquoted line at the delimiter: compiled once, a fleet reads a line per fix. */
    private final java.util.regex.Pattern splitter;
    private EpochUnit epochSeen;
    /** The header's names by index, as messages name a column. */
    private final List<String> names;
    /** The speed of the last row read, as written, when it was read as unknown; {@code null} when not. */
    private String speedDropped;

    private CsvRows(Path source, CsvLayout layout, List<String> names, char delimiter, TripOptions options) {
        this.layout = layout;
        this.names = names;
        this.delimiter = delimiter;
        this.options = options;
        this.quoted = CSVFormat.DEFAULT.builder().setDelimiter(delimiter).setTrim(true).get();
        this.splitter = java.util.regex.Pattern.compile(java.util.regex.Pattern.quote(String.valueOf(delimiter)));
    }

    /** A row read: the value of its trip column ({@code ""} without one) and its fix. */
    public record Row(String trip, GpsFix fix) {
    }

    /**
     * The columns a header line names, its delimiter ({@code ,} {@code ;} or tab) the one that splits
     * it into the most fields.
     *
     * @param source what messages call the input
     * @throws InputException naming the source when the header has no latitude or longitude column,
     *                        or lacks a column the options name
     */
    public static CsvRows ofHeader(Path source, String header, TripOptions options) {
        String h = header.startsWith("\uFEFF") ? header.substring(1) : header;
        if (h.isBlank()) {
            throw new InputException(source, 1, 0, "empty header: expected one such as timestamp,latitude,longitude,speed");
        }
        char delimiter = CsvLayout.detectDelimiter(h);
        CsvRows plain = new CsvRows(source, null, List.of(), delimiter, options);
        String[] names = plain.fields(h);
        Map<String, Integer> columns = new LinkedHashMap<>();
        for (int i = 0; i < names.length; i++) {
            columns.putIfAbsent(names[i], i);
        }
        return of(source, columns, List.of(names), delimiter, options);
    }

    /** The columns of a header already parsed (its names by index). */
    static CsvRows of(Path source, Map<String, Integer> columns, List<String> names, char delimiter,
                      TripOptions options) {
        return new CsvRows(source, CsvLayout.of(source, columns, names, delimiter, options), List.copyOf(names),
                delimiter, options);
    }

    /** How the columns were read ({@code columns lat=..., lon=..., time=...}), as the summary says it. */
    public String readAs() {
        return layout.readAs();
    }

    /** Whether the header has a time column. */
    public boolean hasTime() {
        return layout.time() >= 0;
    }

    /** Whether the header has a trip column (one that splits the rows into trips, or vehicles). */
    public boolean hasTrip() {
        return layout.trip() >= 0;
    }

    /** The unit of the first epoch timestamp read; {@code null} before one (or with dates only). */
    public EpochUnit epochSeen() {
        return epochSeen;
    }

    CsvLayout layout() {
        return layout;
    }

    /**
     * The speed of the last row read as it was written, when it was read as unknown (negative, or
     * faster than sound: {@link Speeds}); {@code null} when it was kept or the row had none.
     */
    public String speedDropped() {
        return speedDropped;
    }

    /**
     * Reads one line (no line break) as a row.
     *
     * @param index the index its fix gets in its trip
     * @param line  the line number the fix keeps
     * @throws IllegalArgumentException saying in one line what is wrong with it
     */
    public Row read(String text, int index, long line) {
        String[] f = fields(text);
        return new Row(trip(f), fix(f, index, line));
    }

    /** The fields of a line, trimmed; quoted fields as CSV quotes them. */
    String[] fields(String text) {
        if (text.indexOf('"') < 0) {
            String[] f = splitter.split(text, -1);
            for (int i = 0; i < f.length; i++) {
                f[i] = f[i].trim();
            }
            return f;
        }
        try (CSVParser p = CSVParser.parse(new StringReader(text), quoted)) {
            List<CSVRecord> records = p.getRecords();
            if (records.size() != 1) {
                throw new IllegalArgumentException("not one CSV row");
            }
            return records.get(0).values();
        } catch (IOException | java.io.UncheckedIOException e) {
            throw new IllegalArgumentException("malformed CSV: " + CsvProblem.of(e).problem());
        }
    }

    /**
     * The value of the trip column of a row ({@code ""} without a trip column or beyond the row's end).
     */
    String trip(String[] f) {
        return layout.trip() < 0 ? "" : (layout.trip() < f.length ? f[layout.trip()] : "");
    }

    /**
     * The fix of a row's fields.
     *
     * @throws IllegalArgumentException saying what is wrong with the row
     */
    GpsFix fix(String[] f, int index, long line) {
        CsvLayout l = layout;
        if (l.trip() >= 0 && trip(f).isEmpty()) {
            throw new IllegalArgumentException("no trip in the trip column");
        }
        int needed = Math.max(Math.max(l.lat(), l.lon()), l.time());
        if (f.length <= needed) {
            throw new IllegalArgumentException("row has " + f.length + " fields, expected at least " + (needed + 1));
        }
        speedDropped = null;
        double lat = number(f[l.lat()], "latitude");
        double lon = number(f[l.lon()], "longitude");
        if (!(lat >= -90 && lat <= 90)) {
            throw new IllegalArgumentException("latitude " + lat + " is outside [-90, 90]");
        }
        if (!(lon >= -180 && lon <= 180)) {
            throw new IllegalArgumentException("longitude " + lon + " is outside [-180, 180]");
        }
        Instant time = null;
        if (l.time() >= 0 && !f[l.time()].isEmpty()) {
            // an empty time: the trip has none, or the row is refused, once every row is read
            String t = f[l.time()];
            if (t.length() > Timestamps.MAX_CHARS) {
                // said with its column: the reader's message names the line, this the field
                throw new IllegalArgumentException("the time (column " + (l.time() + 1) + ", " + columnName(l.time())
                        + ") has " + t.length() + " characters, more than any timestamp (at most "
                        + Timestamps.MAX_CHARS + "): " + InputException.excerpt(t));
            }
            time = Timestamps.parse(t, options.zone(), options.epochUnit());
            if (epochSeen == null && Timestamps.isEpoch(t)) {
                epochSeen = options.epochUnit().of(new BigDecimal(t.trim()));
            }
        }
        double speed = Double.NaN;
        if (l.speed() >= 0 && l.speed() < f.length) {
            String s = f[l.speed()];
            if (!s.isEmpty() && !s.equalsIgnoreCase("nan")) {
                speed = l.speedUnit().toMps(number(s, "speed"));
                if (!Speeds.usable(speed)) {
                    speedDropped = s;
                    speed = Double.NaN;
                }
            }
        }
        return new GpsFix(index, time, lat, lon, speed, line);
    }

    /** A column as messages name it: its header name, or its number when the header has none there. */
    private String columnName(int index) {
        String n = index < names.size() ? names.get(index) : null;
        return n == null || n.isBlank() ? "#" + (index + 1) : "'" + InputException.printable(n) + "'";
    }

    private static double number(String text, String what) {
        try {
            double d = Decimals.parse(text);
            if (Double.isNaN(d) || Double.isInfinite(d)) {
                throw new IllegalArgumentException(what + " is " + InputException.excerpt(text)
                        + ", not a finite number");
            }
            return d;
        } catch (Decimals.TooLong e) {
            throw new IllegalArgumentException(what + " " + e.getMessage());
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(what + " " + InputException.excerpt(text) + " is not a number"
                    + (text.contains(",") ? " (use '.' as the decimal separator)" : Decimals.hint(text)));
        }
    }

}
