package io.github.stpiwc.trajectory;

import io.github.stpiwc.InputException;
import io.github.stpiwc.geo.LocalFrame;
import java.io.IOException;
import java.io.StringReader;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.apache.commons.csv.CSVFormat;
import org.apache.commons.csv.CSVParser;
import org.apache.commons.csv.CSVRecord;

/**
 * Reads the rows of a trip CSV into fixes, with the columns {@link CsvLayout} found: the thesis's
 * MATLAB Mobile export ({@code Timestamp;latitude;longitude;speed}, Italian-locale timestamps,
 * {@code NaN} speed) or a plain CSV; a trip column splits the file into trips. A bad row is refused
 * with its line, or skipped and counted ({@link TripOptions#skipBadRows()}).
 */
final class CsvTripReader {

    private final TripOptions options;

    CsvTripReader(TripOptions options) {
        this.options = options;
    }

    /**
     * Reads the trips of a CSV text, one per value of the trip column (in the order they first
     * appear), or one.
     *
     * @throws InputException naming the file, the line and the problem
     */
    List<Trajectory> read(Path file, String text) {
        int eol = text.indexOf('\n');
        String header = (eol < 0 ? text : text.substring(0, eol)).strip();
        if (header.isEmpty()) {
            throw new InputException(file, 1, 0, "empty file: expected a header such as timestamp,latitude,longitude,speed");
        }
        char delimiter = CsvLayout.detectDelimiter(header);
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
        Map<String, Speeds.Dropped> speedsByTrip = new LinkedHashMap<>();
        int skippedNoTrip = 0;
        CsvRows rows;
        try (CSVParser parser = CSVParser.parse(new StringReader(text), format)) {
            rows = CsvRows.of(file, parser.getHeaderMap(), parser.getHeaderNames(), delimiter, options);
            LineCounter lines = new LineCounter(text);
            for (CSVRecord r : parser) {
                long line = lines.lineAt(r.getCharacterPosition());
                String[] fields = r.values();
                String trip = rows.trip(fields);
                List<GpsFix> fixes = byTrip.computeIfAbsent(trip, k -> new ArrayList<>());
                try {
                    fixes.add(rows.fix(fields, fixes.size(), line));
                    if (rows.speedDropped() != null) {
                        speedsByTrip.computeIfAbsent(trip, k -> new Speeds.Dropped()).add(line, rows.speedDropped());
                    }
                } catch (IllegalArgumentException e) {
                    if (!options.skipBadRows()) {
                        throw new InputException(file, line, 0, e.getMessage(), InputException.Remedy.SKIP_BAD_ROWS);
                    }
                    skippedByTrip.merge(trip, 1, Integer::sum);
                }
            }
        } catch (IOException | java.io.UncheckedIOException e) {
            CsvProblem p = CsvProblem.of(e);
            throw new InputException(file, p.line(), 0, "malformed CSV: " + p.problem(), e);
        } catch (IllegalStateException e) {
            throw new InputException(file, 1, 0, "malformed CSV header: " + CsvProblem.of(e).problem(), e);
        }
        byTrip.values().removeIf(List::isEmpty);
        if (byTrip.isEmpty()) {
            byTrip.put("", List.of());
        }
        CsvLayout layout = rows.layout();
        EpochUnit epochSeen = rows.epochSeen();
        String readAs = layout.readAs() + (layout.time() < 0 ? "; no times" + (options.columns().noTime()
                ? " (time column " + TripOptions.Columns.NO_TIME + ")" : "")
                : "; times " + (epochSeen == null ? "as dates in " + options.zone() : "epoch " + epochSeen.label()
                + (options.epochUnit() == EpochUnit.AUTO ? " (by magnitude)" : "")));
        List<Trajectory> out = new ArrayList<>();
        String base = file.getFileName() == null ? file.toString() : file.getFileName().toString();
        for (Map.Entry<String, List<GpsFix>> t : byTrip.entrySet()) {
            List<String> warnings = new ArrayList<>();
            List<GpsFix> fixes = t.getValue();
            int skipped = skippedByTrip.getOrDefault(t.getKey(), 0);
            String tripReadAs = readAs;
            if (layout.time() < 0 && !options.columns().noTime()) {
                warnings.add("no time column (named " + String.join(", ", CsvLayout.TIME) + "; columns found: "
                        + layout.header() + "): only TP and nearest-road match a trip without times; if one of "
                        + "those columns holds the time, name it (TripOptions.columns, --time-column)");
            } else if (layout.time() >= 0) {
                List<GpsFix> timed = untimed(file, fixes, layout);
                if (timed == null) {
                    warnings.add("the time column '" + layout.timeName() + "' is empty: read as a trip without times "
                            + "(only TP and nearest-road match it; say so with the time column "
                            + TripOptions.Columns.NO_TIME + ", --time-column " + TripOptions.Columns.NO_TIME + ")");
                    tripReadAs = layout.readAs() + "; no times (the time column is empty)";
                } else {
                    skipped += fixes.size() - timed.size();
                    fixes = timed;
                    TimeChecks.order(fixes, warnings);
                    if (epochSeen != null) {
                        String unit = TimeChecks.unit(fixes, epochSeen, options.epochUnit() != EpochUnit.AUTO);
                        if (unit != null) {
                            warnings.add(unit);
                        }
                    }
                }
            }
            Speeds.Dropped dropped = speedsByTrip.get(t.getKey());
            if (dropped != null) {
                warnings.add(dropped.warning());
            }
            String speedWarning = speedCheck(fixes, layout.speedUnit());
            if (speedWarning != null) {
                warnings.add(speedWarning);
            }
            out.add(new Trajectory(file, t.getKey().isEmpty() ? base : t.getKey(), fixes, skipped, tripReadAs,
                    warnings));
        }
        return out;
    }

    /**
     * The fixes of a trip with a time column: null when no row has a time (the column is empty: a
     * trip without times); else those with one, when rows without one may be skipped.
     *
     * @throws InputException at the first row without a time, where others have one (unless bad rows
     *                        are skipped)
     */
    private List<GpsFix> untimed(Path file, List<GpsFix> fixes, CsvLayout layout) {
        int without = 0;
        GpsFix first = null;
        for (GpsFix f : fixes) {
            if (!f.hasTime()) {
                first = first == null ? f : first;
                without++;
            }
        }
        if (without == 0) {
            return fixes;
        }
        if (without == fixes.size()) {
            return null;
        }
        if (!options.skipBadRows()) {
            throw new InputException(file, first.line(), 0, "no time in the column '" + layout.timeName() + "', where "
                    + (fixes.size() - without) + " other rows have one", InputException.Remedy.SKIP_BAD_ROWS);
        }
        List<GpsFix> timed = new ArrayList<>();
        for (GpsFix f : fixes) {
            if (f.hasTime()) {
                timed.add(new GpsFix(timed.size(), f.time(), f.latDeg(), f.lonDeg(), f.speedMps(), f.line()));
            }
        }
        return timed;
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
        return String.format(Locale.ROOT, "the recorded speeds are %.3g times distance over time (median of %d "
                + "moving fixes; %d%% off by more than 2x): is the speed in %s?", median, factors.size(),
                Math.round(100.0 * off / factors.size()), unit == SpeedUnit.KMH ? "m/s, not km/h" : "km/h, not m/s");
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
}
