package io.github.stpiwc.trajectory;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.InputException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The trip readers on fields no receiver writes: numbers of a million digits (refused at once, naming
 * the line and the column, before anything parses them), negative and absurd speeds (read as unknown
 * and counted in one line), a quote inside a quoted field, and a web page saved as a trip.
 */
class HostileTripFieldsTest {

    /** Far more than the readers need for a field of any length: BigDecimal took 14-29 s for a million digits. */
    private static final Duration AT_ONCE = Duration.ofSeconds(3);

    @TempDir
    Path tmp;

    private final TripReader reader = new TripReader(TripOptions.defaults());

    private Path write(String name, String text) throws Exception {
        return Files.writeString(tmp.resolve(name), text, StandardCharsets.UTF_8);
    }

    @Test
    void anEpochTimeOfAMillionDigitsIsRefusedAtOnceNamingTheLineAndTheColumn() throws Exception {
        Path trip = write("epoch.csv", "latitude,longitude,timestamp\n41.7266,12.6158,1420070401\n41.7267,12.6159,"
                + "1".repeat(1_000_000) + "\n");
        InputException e = assertTimeoutPreemptively(AT_ONCE, () -> assertThrows(InputException.class,
                () -> reader.read(trip)));
        assertEquals(3, e.line(), e.getMessage());
        assertTrue(e.getMessage().startsWith(trip + ":3: the time (column 3, 'timestamp') has 1000000 characters, "
                + "more than any timestamp (at most 64)"), e.getMessage());
        assertTrue(e.getMessage().length() < 300, "the field is not quoted whole: " + e.getMessage().length());
    }

    @Test
    void aGpxTimeOrCoordinateOfAMillionDigitsIsRefusedAtOnce() throws Exception {
        String point = "<trkpt lat=\"41.7266\" lon=\"12.6158\"><time>%s</time></trkpt>";
        Path time = write("time.gpx", "<gpx version=\"1.1\"><trk><trkseg>" + point.formatted("2015-01-01T00:00:01Z")
                + "\n" + point.formatted("9".repeat(1_000_000)) + "</trkseg></trk></gpx>");
        InputException t = assertTimeoutPreemptively(AT_ONCE, () -> assertThrows(InputException.class,
                () -> reader.read(time)));
        assertEquals(2, t.line(), t.getMessage());
        assertTrue(t.problem().contains("has 1000000 characters, more than any timestamp"), t.getMessage());

        Path lat = write("lat.gpx", "<gpx version=\"1.1\"><trk><trkseg>\n<trkpt lat=\"41." + "7".repeat(1_000_000)
                + "\" lon=\"12.6158\"/></trkseg></trk></gpx>");
        InputException l = assertTimeoutPreemptively(AT_ONCE, () -> assertThrows(InputException.class,
                () -> reader.read(lat)));
        assertTrue(l.problem().startsWith("<trkpt> lat '41.7777"), l.getMessage());
        assertTrue(l.problem().contains("has 1000003 characters, more than any number (at most 100)"), l.getMessage());
    }

    @Test
    void aCsvCoordinateOrSpeedOfAMillionDigitsIsRefusedAtOnce() throws Exception {
        Path trip = write("speed.csv", "latitude,longitude,speed\n41.7266,12.6158,-" + "5".repeat(1_000_000) + "\n");
        InputException e = assertTimeoutPreemptively(AT_ONCE, () -> assertThrows(InputException.class,
                () -> reader.read(trip)));
        assertEquals(2, e.line());
        assertTrue(e.problem().startsWith("speed '-5555"), e.getMessage());
        assertTrue(e.problem().contains("has 1000001 characters, more than any number"), e.getMessage());
    }

    @Test
    void negativeAndAbsurdSpeedsAreReadAsUnknownAndCountedInOneLine() throws Exception {
        StringBuilder csv = new StringBuilder("timestamp,latitude,longitude,speed\n");
        String[] speeds = {"1.2", "-5", "1e308", "3.5", "343", "343.5"};
        for (int i = 0; i < speeds.length; i++) {
            csv.append(1420070401 + i).append(',').append(41.7266 + i * 1e-4).append(",12.6158,").append(speeds[i])
                    .append('\n');
        }
        Trajectory t = reader.read(write("speeds.csv", csv.toString()));
        List<Double> read = t.fixes().stream().map(GpsFix::speedMps).toList();
        assertEquals(List.of(1.2, Double.NaN, Double.NaN, 3.5, 343.0, Double.NaN), read);
        List<String> said = t.warnings().stream().filter(w -> w.contains("speed")).toList();
        assertEquals(List.of("3 speeds negative or faster than sound (over 343 m/s), read as unknown (the first '-5' "
                + "at line 3): no vehicle on a road records them"), said);
        for (String w : t.warnings()) {
            assertFalse(w.matches(".*\\d{20}.*"), "no number of 20 digits printed: " + w);
        }
    }

    @Test
    void negativeAndAbsurdGpxSpeedsAreReadAsUnknownAndCounted() throws Exception {
        String point = "<trkpt lat=\"41.72%d\" lon=\"12.6158\"><time>2015-01-01T00:00:0%dZ</time><speed>%s</speed></trkpt>\n";
        StringBuilder gpx = new StringBuilder("<gpx version=\"1.0\"><trk><trkseg>\n");
        String[] speeds = {"4", "-1", "1e308", "Infinity", "NaN"};
        for (int i = 0; i < speeds.length; i++) {
            gpx.append(point.formatted(60 + i, i + 1, speeds[i]));
        }
        Trajectory t = reader.read(write("speeds.gpx", gpx.append("</trkseg></trk></gpx>").toString()));
        assertEquals(List.of(4.0, Double.NaN, Double.NaN, Double.NaN, Double.NaN),
                t.fixes().stream().map(GpsFix::speedMps).toList());
        assertTrue(t.warnings().contains("3 speeds negative or faster than sound (over 343 m/s), read as unknown (the "
                + "first '-1' at line 3): no vehicle on a road records them"), t.warnings().toString());
    }

    @Test
    void aQuoteInsideAQuotedFieldIsToldInPlainWordsWithItsLine() throws Exception {
        Path trip = write("quote.csv", "latitude,longitude,trip\n41.7266,12.6158,a\n41.7267,12.6159,\"b\"c\n");
        InputException e = assertThrows(InputException.class, () -> reader.readAll(trip));
        assertEquals(3, e.line(), e.getMessage());
        assertEquals("malformed CSV: a quoted field goes on after its closing quote (a quote inside a quoted field is "
                + "written twice, \"\")", e.problem());
        Path open = write("open.csv", "latitude,longitude,trip\n41.7266,12.6158,\"a\n");
        InputException o = assertThrows(InputException.class, () -> reader.readAll(open));
        assertEquals("malformed CSV: a quoted field is never closed: the file ends before its closing quote (\")",
                o.problem());
        for (InputException x : List.of(e, o)) {
            assertFalse(x.getMessage().contains("Exception") || x.getMessage().contains("org.apache"), x.getMessage());
        }
    }

    @Test
    void aWebPageSavedAsATripIsSaidToBeOneWithNoColumnToName() throws Exception {
        for (String name : List.of("page.csv", "page.gpx")) {
            Path page = write(name, "\n<!DOCTYPE html>\n<html><head><title>502 Bad Gateway</title></head>"
                    + "<body>latitude,longitude</body></html>\n");
            InputException e = assertThrows(InputException.class, () -> reader.readAll(page));
            assertTrue(e.problem().startsWith("an HTML page, not a trip (CSV or GPX)"), e.getMessage());
            assertEquals(InputException.Remedy.NONE, e.remedy(), "no column to name, no row to skip");
        }
    }
}
