package io.github.stpiwc.trajectory;

import io.github.stpiwc.InputException;
import java.io.IOException;
import java.io.StringReader;
import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.CoderResult;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.apache.commons.csv.CSVFormat;
import org.apache.commons.csv.CSVParser;
import org.apache.commons.csv.CSVRecord;

/**
 * Reads a trip: the thesis's MATLAB Mobile export ({@code Timestamp;latitude;longitude;speed},
 * Italian-locale timestamps, {@code NaN} speed), a plain CSV ({@code ,} {@code ;} or tab, detected
 * from the header; columns {@code latitude|lat}, {@code longitude|lon|lng}, {@code timestamp|time},
 * optional {@code speed}), or a GPX 1.0/1.1 track ({@code .gpx}).
 */
public final class TripReader {

    private final TripOptions options;

    public TripReader(TripOptions options) {
        this.options = options;
    }

    /**
     * Reads every fix of a trip file, in file order. A file that is well formed but holds no fix
     * (a CSV header only, a GPX without track points) gives an empty trajectory: whether that is
     * enough to work on is the caller's call.
     *
     * @throws InputException naming the file, line and problem when the file cannot be read as a
     *                        trip
     */
    public Trajectory read(Path file) {
        byte[] bytes;
        try {
            bytes = Files.readAllBytes(file);
        } catch (NoSuchFileException e) {
            throw new InputException(file, 0, 0, "no such file");
        } catch (IOException e) {
            throw new InputException(file, 0, 0, "cannot read: " + e.getMessage(), e);
        }
        if (file.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".gpx")) {
            return new GpxTripReader(options).read(file, bytes);
        }
        return readCsv(file, decodeUtf8(file, bytes));
    }

    /**
     * The text of a UTF-8 file (a BOM is dropped); any other encoding is refused, naming the line of
     * the first byte that is not UTF-8.
     */
    static String decodeUtf8(Path file, byte[] bytes) {
        ByteBuffer in = ByteBuffer.wrap(bytes);
        CharBuffer out = CharBuffer.allocate(bytes.length);
        CoderResult result = StandardCharsets.UTF_8.newDecoder()
                .onMalformedInput(CodingErrorAction.REPORT)
                .onUnmappableCharacter(CodingErrorAction.REPORT)
                .decode(in, out, true);
        if (result.isError()) {
            int badByte = in.position();
            long line = 1;
            for (int i = 0; i < badByte; i++) {
                if (bytes[i] == '\n') {
                    line++;
                }
            }
            throw new InputException(file, line, 0, String.format(Locale.ROOT,
                    "not UTF-8 text (byte 0x%02X; Latin-1 or another encoding?): re-save the file as UTF-8",
                    bytes[badByte] & 0xff));
        }
        String text = out.flip().toString();
        return text.startsWith("\uFEFF") ? text.substring(1) : text;
    }

    private Trajectory readCsv(Path file, String text) {
        int eol = text.indexOf('\n');
        String header = (eol < 0 ? text : text.substring(0, eol)).strip();
        if (header.isEmpty()) {
            throw new InputException(file, 1, 0, "empty file: expected a header such as timestamp,latitude,longitude,speed");
        }
        char delimiter = detectDelimiter(header);
        CSVFormat format = CSVFormat.DEFAULT.builder()
                .setDelimiter(delimiter)
                .setHeader()
                .setSkipHeaderRecord(true)
                .setIgnoreEmptyLines(true)
                .setTrim(true)
                .setAllowMissingColumnNames(true)
                .get();
        List<GpsFix> fixes = new ArrayList<>();
        int skipped = 0;
        try (CSVParser parser = CSVParser.parse(new StringReader(text), format)) {
            Map<String, Integer> columns = parser.getHeaderMap();
            int latCol = column(columns, "latitude", "lat");
            int lonCol = column(columns, "longitude", "lon", "lng", "long");
            int timeCol = column(columns, "timestamp", "time", "datetime");
            int speedCol = column(columns, "speed", "speed_mps");
            if (latCol < 0 || lonCol < 0 || timeCol < 0) {
                String missing = latCol < 0 ? "latitude" : lonCol < 0 ? "longitude" : "timestamp";
                throw new InputException(file, 1, 0, "no " + missing + " column (columns found: "
                        + String.join(", ", parser.getHeaderNames()) + "; delimiter '"
                        + (delimiter == '\t' ? "\\t" : String.valueOf(delimiter)) + "')");
            }
            LineCounter lines = new LineCounter(text);
            for (CSVRecord r : parser) {
                long line = lines.lineAt(r.getCharacterPosition());
                try {
                    fixes.add(fixOf(r, fixes.size(), line, latCol, lonCol, timeCol, speedCol));
                } catch (IllegalArgumentException e) {
                    if (!options.skipBadRows()) {
                        throw new InputException(file, line, 0, e.getMessage(), InputException.Remedy.SKIP_BAD_ROWS);
                    }
                    skipped++;
                }
            }
        } catch (IOException | java.io.UncheckedIOException e) {
            throw new InputException(file, 0, 0, "malformed CSV: " + e.getMessage(), e);
        } catch (IllegalArgumentException | IllegalStateException e) {
            throw new InputException(file, 1, 0, "malformed CSV header: " + e.getMessage(), e);
        }
        return new Trajectory(file, fixes, skipped);
    }

    private GpsFix fixOf(CSVRecord r, int index, long line, int latCol, int lonCol, int timeCol, int speedCol) {
        int needed = Math.max(Math.max(latCol, lonCol), timeCol);
        if (r.size() <= needed) {
            throw new IllegalArgumentException("row has " + r.size() + " fields, expected at least " + (needed + 1));
        }
        double lat = number(r.get(latCol), "latitude");
        double lon = number(r.get(lonCol), "longitude");
        if (!(lat >= -90 && lat <= 90)) {
            throw new IllegalArgumentException("latitude " + lat + " is outside [-90, 90]");
        }
        if (!(lon >= -180 && lon <= 180)) {
            throw new IllegalArgumentException("longitude " + lon + " is outside [-180, 180]");
        }
        Instant time = Timestamps.parse(r.get(timeCol), options.zone());
        double speed = Double.NaN;
        if (speedCol >= 0 && speedCol < r.size()) {
            String s = r.get(speedCol);
            if (!s.isEmpty() && !s.equalsIgnoreCase("nan")) {
                speed = options.speedUnit().toMps(number(s, "speed"));
            }
        }
        return new GpsFix(index, time, lat, lon, speed, line);
    }

    private static double number(String text, String what) {
        try {
            double d = Double.parseDouble(text);
            if (Double.isNaN(d) || Double.isInfinite(d)) {
                throw new IllegalArgumentException(what + " is " + InputException.excerpt(text)
                        + ", not a finite number");
            }
            return d;
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(what + " " + InputException.excerpt(text) + " is not a number"
                    + (text.contains(",") ? " (use '.' as the decimal separator)" : ""));
        }
    }

    private static int column(Map<String, Integer> columns, String... names) {
        for (Map.Entry<String, Integer> c : columns.entrySet()) {
            String key = c.getKey() == null ? "" : c.getKey().trim().toLowerCase(Locale.ROOT);
            for (String n : names) {
                if (key.equals(n)) {
                    return c.getValue();
                }
            }
        }
        return -1;
    }

    /** The 1-based line of a character offset, for offsets asked in increasing order. */
    private static final class LineCounter {
        private final String text;
        private int offset;
        private long line = 1;

        LineCounter(String text) {
            this.text = text;
        }

        long lineAt(long charOffset) {
            int end = (int) Math.min(charOffset, text.length());
            for (; offset < end; offset++) {
                if (text.charAt(offset) == '\n') {
                    line++;
                }
            }
            return line;
        }
    }

    /** The delimiter that splits the header into the most fields: {@code ;}, tab or {@code ,}. */
    static char detectDelimiter(String header) {
        char best = ',';
        int bestCount = count(header, ',');
        for (char c : new char[] {';', '\t'}) {
            int n = count(header, c);
            if (n > bestCount) {
                best = c;
                bestCount = n;
            }
        }
        return best;
    }

    private static int count(String s, char c) {
        int n = 0;
        for (int i = 0; i < s.length(); i++) {
            if (s.charAt(i) == c) {
                n++;
            }
        }
        return n;
    }
}
