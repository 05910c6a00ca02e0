package io.github.stpiwc.trajectory;

import io.github.stpiwc.InputException;
import io.github.stpiwc.geo.LocalFrame;
import java.io.IOException;
import java.io.InputStream;
import java.io.StringReader;
import java.math.BigDecimal;
import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.CoderResult;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashMap;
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
     *                        trip, or when it holds several trips (read those with {@link #readAll})
     */
    public Trajectory read(Path file) {
        List<Trajectory> trips = readFile(file);
        if (trips.size() > 1) {
            throw new InputException(file, 0, 0, "holds " + trips.size() + " trips (a trip column splits it): "
                    + "read them all at once");
        }
        return trips.get(0);
    }

    /**
     * Reads every trip of a file (a CSV whose trip column splits it gives one per trip, in the order
     * the trips first appear) or of a folder (every {@code .csv} and {@code .gpx} in it, by name).
     *
     * @throws InputException naming the file, line and problem
     */
    public List<Trajectory> readAll(Path fileOrFolder) {
        if (!Files.isDirectory(fileOrFolder)) {
            return readFile(fileOrFolder);
        }
        List<Path> files = new ArrayList<>();
        try (DirectoryStream<Path> d = Files.newDirectoryStream(fileOrFolder)) {
            for (Path p : d) {
                String n = p.getFileName().toString().toLowerCase(Locale.ROOT);
                if (Files.isRegularFile(p) && (n.endsWith(".csv") || n.endsWith(".gpx"))) {
                    files.add(p);
                }
            }
        } catch (IOException e) {
            throw new InputException(fileOrFolder, 0, 0, "cannot list: " + e.getMessage(), e);
        }
        if (files.isEmpty()) {
            throw new InputException(fileOrFolder, 0, 0, "no .csv or .gpx file in the folder");
        }
        files.sort(Comparator.comparing(p -> p.getFileName().toString()));
        List<Trajectory> out = new ArrayList<>();
        for (Path f : files) {
            out.addAll(readFile(f));
        }
        return out;
    }

    /**
     * Reads every trip of a stream: CSV, or GPX when it starts as XML.
     *
     * @param name what messages call the stream (such as {@code -} for standard input)
     */
    public List<Trajectory> readAll(InputStream in, String name) {
        Path source = Path.of(name);
        byte[] bytes;
        try {
            bytes = in.readAllBytes();
        } catch (IOException e) {
            throw new InputException(source, 0, 0, "cannot read: " + e.getMessage(), e);
        }
        String head = new String(bytes, 0, Math.min(bytes.length, 200), StandardCharsets.UTF_8).stripLeading();
        if (head.startsWith("\uFEFF")) {
            head = head.substring(1).stripLeading();
        }
        if (head.startsWith("<")) {
            return List.of(new GpxTripReader(options).read(source, bytes));
        }
        return readCsv(source, decodeUtf8(source, bytes));
    }

    private List<Trajectory> readFile(Path file) {
        byte[] bytes;
        try {
            bytes = Files.readAllBytes(file);
        } catch (NoSuchFileException e) {
            throw new InputException(file, 0, 0, "no such file");
        } catch (IOException e) {
            throw new InputException(file, 0, 0, "cannot read: " + e.getMessage(), e);
        }
        if (file.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".gpx")) {
            return List.of(new GpxTripReader(options).read(file, bytes));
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

    /** The names a column is found by, when {@link TripOptions#columns()} does not name it. */
    static final String[] LATITUDE = {"latitude", "lat"};
    static final String[] LONGITUDE = {"longitude", "lon", "lng", "long"};
    static final String[] TIME = {"timestamp", "time", "datetime"};
    static final String[] SPEED = {"speed", "speed_mps", "speed_ms", "speed_m_s", "speed_kmh", "speed_km_h", "speed_kph"};
    static final String[] TRIP = {"track_id", "trip_id", "trip", "vehicle_id", "id"};

    /** The columns of a CSV as read: indices (-1 when absent) and what they hold. */
    private record Layout(int lat, int lon, int time, int speed, int trip, SpeedUnit speedUnit, String readAs) {
    }

    private List<Trajectory> readCsv(Path file, String text) {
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
        Map<String, List<GpsFix>> byTrip = new LinkedHashMap<>();
        Map<String, Integer> skippedByTrip = new LinkedHashMap<>();
        int skippedNoTrip = 0;
        Layout layout;
        EpochUnit[] epochSeen = {null};
        try (CSVParser parser = CSVParser.parse(new StringReader(text), format)) {
            layout = layoutOf(file, parser, delimiter);
            LineCounter lines = new LineCounter(text);
            for (CSVRecord r : parser) {
                long line = lines.lineAt(r.getCharacterPosition());
                String trip = layout.trip < 0 ? "" : (layout.trip < r.size() ? r.get(layout.trip) : "");
                List<GpsFix> fixes = byTrip.computeIfAbsent(trip, k -> new ArrayList<>());
                try {
                    if (layout.trip >= 0 && trip.isEmpty()) {
                        throw new IllegalArgumentException("no trip in the trip column");
                    }
                    fixes.add(fixOf(r, fixes.size(), line, layout, epochSeen));
                } catch (IllegalArgumentException e) {
                    if (!options.skipBadRows()) {
                        throw new InputException(file, line, 0, e.getMessage(), InputException.Remedy.SKIP_BAD_ROWS);
                    }
                    skippedByTrip.merge(trip, 1, Integer::sum);
                }
            }
        } catch (IOException | java.io.UncheckedIOException e) {
            throw new InputException(file, 0, 0, "malformed CSV: " + e.getMessage(), e);
        } catch (IllegalStateException e) {
            throw new InputException(file, 1, 0, "malformed CSV header: " + e.getMessage(), e);
        }
        byTrip.values().removeIf(List::isEmpty);
        if (byTrip.isEmpty()) {
            byTrip.put("", List.of());
        }
        String readAs = layout.readAs + (layout.time < 0 ? "; no times"
                : "; times " + (epochSeen[0] == null ? "as dates in " + options.zone() : "epoch " + epochSeen[0].label()
                + (options.epochUnit() == EpochUnit.AUTO ? " (by magnitude)" : "")));
        List<Trajectory> out = new ArrayList<>();
        String base = file.getFileName() == null ? file.toString() : file.getFileName().toString();
        for (Map.Entry<String, List<GpsFix>> t : byTrip.entrySet()) {
            List<String> warnings = new ArrayList<>();
            if (layout.time < 0) {
                warnings.add("no time column: only TP and nearest-road match a trip without times");
            }
            String speedWarning = speedCheck(t.getValue(), layout.speedUnit);
            if (speedWarning != null) {
                warnings.add(speedWarning);
            }
            int skipped = skippedByTrip.getOrDefault(t.getKey(), 0);
            out.add(new Trajectory(file, t.getKey().isEmpty() ? base : t.getKey(), t.getValue(), skipped, readAs,
                    warnings));
        }
        return out;
    }

    /** The columns of a header, by the names given in the options or else by their usual names. */
    private Layout layoutOf(Path file, CSVParser parser, char delimiter) {
        Map<String, Integer> columns = parser.getHeaderMap();
        TripOptions.Columns named = options.columns();
        int lat = column(file, columns, named.latitude(), "latitude", LATITUDE);
        int lon = column(file, columns, named.longitude(), "longitude", LONGITUDE);
        int time = column(file, columns, named.time(), "time", TIME);
        int speed = column(file, columns, named.speed(), "speed", SPEED);
        int trip = column(file, columns, named.trip(), "trip", TRIP);
        if (lat < 0 || lon < 0) {
            String missing = lat < 0 ? "latitude" : "longitude";
            throw new InputException(file, 1, 0, "no " + missing + " column (named "
                    + String.join(" or ", lat < 0 ? LATITUDE : LONGITUDE) + "; columns found: "
                    + String.join(", ", parser.getHeaderNames()) + "; delimiter '"
                    + (delimiter == '\t' ? "\\t" : String.valueOf(delimiter)) + "')",
                    InputException.Remedy.NAME_COLUMNS);
        }
        String speedName = speed < 0 ? null : nameOf(columns, speed);
        SpeedUnit unit = options.speedUnit();
        String unitSource = "as asked";
        if (speedName != null) {
            String n = speedName.trim().toLowerCase(Locale.ROOT);
            if (n.endsWith("kmh") || n.endsWith("km_h") || n.endsWith("kph")) {
                unit = SpeedUnit.KMH;
                unitSource = "from its name";
            } else if (n.endsWith("mps") || n.endsWith("_ms") || n.endsWith("m_s")) {
                unit = SpeedUnit.MPS;
                unitSource = "from its name";
            }
        }
        StringBuilder readAs = new StringBuilder("columns ");
        readAs.append("lat=").append(nameOf(columns, lat)).append(", lon=").append(nameOf(columns, lon));
        if (time >= 0) {
            readAs.append(", time=").append(nameOf(columns, time));
        }
        if (speed >= 0) {
            readAs.append(", speed=").append(speedName).append(" (").append(unit == SpeedUnit.KMH ? "km/h" : "m/s")
                    .append(", ").append(unitSource).append(')');
        }
        if (trip >= 0) {
            readAs.append(", trip=").append(nameOf(columns, trip));
        }
        return new Layout(lat, lon, time, speed, trip, unit, readAs.toString());
    }

    private static String nameOf(Map<String, Integer> columns, int index) {
        for (Map.Entry<String, Integer> c : columns.entrySet()) {
            if (c.getValue() == index) {
                return c.getKey();
            }
        }
        return "#" + (index + 1);
    }

    /**
     * A warning when the recorded speeds disagree with distance over time by more than 2× on most
     * fixes (as km/h read as m/s do, a factor of 3.6); null when they agree or cannot be compared.
     */
    static String speedCheck(List<GpsFix> fixes, SpeedUnit unit) {
        List<Double> factors = new ArrayList<>();
        for (int i = 1; i < fixes.size(); i++) {
            GpsFix a = fixes.get(i - 1);
            GpsFix b = fixes.get(i);
            double dt = a.secondsTo(b);
            double d = LocalFrame.distanceM(a.latDeg(), a.lonDeg(), b.latDeg(), b.lonDeg());
            // only moving fixes say anything: below 2 m/s GPS noise dominates
            if (Double.isNaN(b.speedMps()) || !(dt > 0) || d / dt < 2 || b.speedMps() <= 0) {
                continue;
            }
            factors.add(b.speedMps() / (d / dt));
        }
        if (factors.size() < 10) {
            return null;
        }
        long off = factors.stream().filter(f -> f > 2 || f < 0.5).count();
        if (off * 2 <= factors.size()) {
            return null;
        }
        factors.sort(null);
        double median = factors.get(factors.size() / 2);
        return String.format(Locale.ROOT, "the recorded speeds are %.2f times distance over time (median of %d "
                + "moving fixes; %d%% off by more than 2x): is the speed in %s?", median, factors.size(),
                Math.round(100.0 * off / factors.size()), unit == SpeedUnit.KMH ? "m/s, not km/h" : "km/h, not m/s");
    }

    private GpsFix fixOf(CSVRecord r, int index, long line, Layout l, EpochUnit[] epochSeen) {
        int needed = Math.max(Math.max(l.lat, l.lon), l.time);
        if (r.size() <= needed) {
            throw new IllegalArgumentException("row has " + r.size() + " fields, expected at least " + (needed + 1));
        }
        double lat = number(r.get(l.lat), "latitude");
        double lon = number(r.get(l.lon), "longitude");
        if (!(lat >= -90 && lat <= 90)) {
            throw new IllegalArgumentException("latitude " + lat + " is outside [-90, 90]");
        }
        if (!(lon >= -180 && lon <= 180)) {
            throw new IllegalArgumentException("longitude " + lon + " is outside [-180, 180]");
        }
        Instant time = null;
        if (l.time >= 0) {
            String t = r.get(l.time);
            time = Timestamps.parse(t, options.zone(), options.epochUnit());
            if (epochSeen[0] == null && Timestamps.isEpoch(t)) {
                epochSeen[0] = options.epochUnit().of(new BigDecimal(t.trim()));
            }
        }
        double speed = Double.NaN;
        if (l.speed >= 0 && l.speed < r.size()) {
            String s = r.get(l.speed);
            if (!s.isEmpty() && !s.equalsIgnoreCase("nan")) {
                speed = l.speedUnit.toMps(number(s, "speed"));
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

    /**
     * The index of a column: the one named in the options (which must exist), or else the first
     * header among the usual names; -1 when absent.
     */
    private static int column(Path file, Map<String, Integer> columns, String named, String what, String... names) {
        if (named != null) {
            for (Map.Entry<String, Integer> c : columns.entrySet()) {
                if (c.getKey() != null && c.getKey().trim().equalsIgnoreCase(named.trim())) {
                    return c.getValue();
                }
            }
            throw new InputException(file, 1, 0, "no column '" + named + "' for the " + what + " (columns found: "
                    + String.join(", ", columns.keySet()) + ")");
        }
        for (String n : names) {
            for (Map.Entry<String, Integer> c : columns.entrySet()) {
                String key = c.getKey() == null ? "" : c.getKey().trim().toLowerCase(Locale.ROOT);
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
