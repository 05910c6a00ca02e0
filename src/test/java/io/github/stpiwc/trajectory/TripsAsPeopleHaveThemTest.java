package io.github.stpiwc.trajectory;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.Fixtures;
import io.github.stpiwc.InputException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.time.ZoneOffset;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * Trips as people have them: an empty time column, a time column under another name, a stated
 * epoch unit that is wrong, a file sorted newest first, GPX of waypoints, of a route or of several
 * tracks, Java number syntax in coordinates, a map given as a trip, and a leap second.
 */
class TripsAsPeopleHaveThemTest {

    private static final Path DIR = Path.of("src/test/resources/io/github/stpiwc/trajectory");
    private final TripReader reader = new TripReader(TripOptions.defaults());

    @Test
    void anEmptyTimeColumnReadsAsATripWithoutTimes() {
        // GraphHopper's Andorra test track: a timestamp column with nothing in it
        Trajectory t = reader.read(DIR.resolve("andorra_empty_time_column.csv"));
        assertEquals(21, t.size());
        assertFalse(t.timed());
        assertEquals(List.of("the time column 'timestamp' is empty: read as a trip without times (only TP and "
                + "nearest-road match it; say so with the time column none, --time-column none)"), t.warnings());
        assertTrue(t.readAs().endsWith("; no times (the time column is empty)"), t.readAs());
    }

    @Test
    void aRowWithoutTimeWhereOthersHaveOneIsRefusedOrSkipped(@TempDir Path tmp) throws Exception {
        Path f = Files.writeString(tmp.resolve("gap.csv"), "timestamp,lat,lon\n1420070401,45,9\n,45,9.001\n"
                + "1420070403,45,9.002\n");
        InputException e = assertThrows(InputException.class, () -> reader.read(f));
        assertEquals(f + ":3: no time in the column 'timestamp', where 2 other rows have one (or skip bad rows: "
                + "TripOptions.skipBadRows)", e.getMessage());
        Trajectory skipped = new TripReader(new TripOptions(SpeedUnit.MPS, true, TripOptions.defaults().zone())).read(f);
        assertEquals(2, skipped.size());
        assertEquals(1, skipped.skippedRows());
    }

    @Test
    void timeColumnNoneReadsNoTimesFromAFileThatHasThem() {
        TripReader none = new TripReader(TripOptions.defaults().withColumns(
                TripOptions.Columns.detect().withTime(TripOptions.Columns.NO_TIME)));
        Trajectory t = none.read(Fixtures.trip("backwards_timestamps.csv"));
        assertEquals(10, t.size());
        assertFalse(t.timed());
        assertTrue(t.warnings().isEmpty(), t.warnings().toString());
        assertTrue(t.readAs().endsWith("; no times (time column none)"), t.readAs());
    }

    @Test
    void aTimeColumnUnderAnotherNameIsWarnedOfWithTheColumnsFound() {
        Trajectory t = reader.read(DIR.resolve("gps_time_column.csv"));
        assertFalse(t.timed());
        assertEquals(List.of("no time column (named timestamp, time, datetime; columns found: gps_time, latitude, "
                + "longitude, speed): only TP and nearest-road match a trip without times; if one of those columns "
                + "holds the time, name it (TripOptions.columns, --time-column)"), t.warnings());
        TripReader named = new TripReader(TripOptions.defaults().withColumns(
                TripOptions.Columns.detect().withTime("gps_time")));
        assertTrue(named.read(DIR.resolve("gps_time_column.csv")).timed());
    }

    @ParameterizedTest(name = "{0} read as {1}")
    @CsvSource(delimiter = '|', textBlock = """
            epoch_seconds.csv      | MS
            epoch_milliseconds.csv | US
            """)
    void aStatedEpochUnitThatGivesSpeedsNoVehicleDrivesIsWarnedOf(String file, EpochUnit unit) {
        // 12 m/s read with times 1000 times too short: 12 km/s
        Trajectory t = new TripReader(TripOptions.defaults().withEpochUnit(unit)).read(DIR.resolve(file));
        assertEquals(1, t.warnings().size(), t.warnings().toString());
        String other = unit == EpochUnit.MS ? "s" : "ms";
        assertTrue(t.warnings().get(0).matches("epoch times read as " + unit.label() + " \\(as stated\\) give a median "
                + "speed of 1\\d{4} m/s between fixes, faster than any vehicle: are they in " + other + "\\? "
                + "\\(--time-unit " + other + "\\)"), t.warnings().get(0));
        Trajectory right = new TripReader(TripOptions.defaults()).read(DIR.resolve(file));
        assertTrue(right.warnings().isEmpty(), right.warnings().toString());
    }

    @Test
    void aFileSortedNewestFirstIsNamedInOneLine() {
        Trajectory t = reader.read(DIR.resolve("newest_first.csv"));
        assertEquals(List.of("the times go back on 9 of 9 steps: the file looks sorted newest first (the thesis "
                + "variants match only where time increases: sort it oldest first)"), t.warnings());
    }

    @Test
    void repeatedAndBackwardTimesAreNamedInOneLineEach() {
        assertEquals(List.of("1 fix goes back in time (the first at line 7): the thesis variants skip those steps"),
                reader.read(Fixtures.trip("backwards_timestamps.csv")).warnings());
        assertEquals(List.of("1 fix repeats the time of the one before (the first at line 7): the thesis variants skip "
                + "those steps"), reader.read(Fixtures.trip("repeated_timestamps.csv")).warnings());
    }

    @Test
    void waypointsReadAsATripWhenTheFileHasNoTrack() {
        Trajectory t = reader.read(DIR.resolve("waypoints_only.gpx"));
        assertEquals(10, t.size());
        assertTrue(t.timed());
        assertEquals(List.of("no track (<trk>) nor route (<rte>) in the file: its 10 waypoints (<wpt>) are read as the "
                + "trip, in file order"), t.warnings());
        assertEquals("GPX <wpt>; times as given", t.readAs());
    }

    @Test
    void aRouteReadsAsATripWhenTheFileHasNoTrack() {
        Trajectory t = reader.read(DIR.resolve("route_only.gpx"));
        assertEquals(10, t.size());
        assertFalse(t.timed());
        assertEquals(List.of("no <time> in the route: only TP and nearest-road match a trip without times",
                "no track (<trk>) in the file: its route (<rte>) is read as the trip, its <rtept> points as fixes"),
                t.warnings());
    }

    @Test
    void severalTracksReadAsSeveralTripsAndReadingOneRefusesThem() {
        List<Trajectory> trips = reader.readAll(DIR.resolve("two_tracks.gpx"));
        assertEquals(2, trips.size());
        assertEquals("morning", trips.get(0).name());
        assertEquals("evening", trips.get(1).name());
        assertEquals(5, trips.get(0).size());
        assertEquals(5, trips.get(1).size());
        assertEquals(0, trips.get(1).fixes().get(0).index());
        InputException e = assertThrows(InputException.class, () -> reader.read(DIR.resolve("two_tracks.gpx")));
        assertTrue(e.getMessage().endsWith("two_tracks.gpx: holds 2 trips (a GPX track, <trk>, or route, <rte>, each): "
                + "read them all at once"), e.getMessage());
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', textBlock = """
            hex_latitude.csv            | latitude '0x1.4dp5' is not a number
            float_suffix_latitude.csv   | latitude '41.723746f' is not a number
            double_suffix_longitude.csv | longitude '12.608147d' is not a number
            """)
    void onlyPlainDecimalNumbersAreCoordinates(String fixture, String problem) {
        Path f = Fixtures.trip(fixture);
        InputException e = assertThrows(InputException.class, () -> reader.read(f));
        assertEquals(f + ":5: " + problem + " (plain decimal numbers only: no hexadecimal, no f or d suffix) (or skip "
                + "bad rows: TripOptions.skipBadRows)", e.getMessage());
    }

    @Test
    void plainDecimalsInEveryFormStillRead(@TempDir Path tmp) throws Exception {
        Path f = Files.writeString(tmp.resolve("forms.csv"), "lat,lon\n+45.5,9.\n.5,-9\n4.55e1,9E0\n");
        List<GpsFix> fixes = reader.read(f).fixes();
        assertEquals(45.5, fixes.get(0).latDeg());
        assertEquals(9, fixes.get(0).lonDeg());
        assertEquals(0.5, fixes.get(1).latDeg());
        assertEquals(45.5, fixes.get(2).latDeg());
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', textBlock = """
            src/test/resources/io/github/stpiwc/osm/andorra.osm.pbf | this is an OSM map (PBF), not a trip: give it as the map (--osm)
            src/test/resources/io/github/stpiwc/osm/andorra.osm.gz  | gzip-compressed data, not a trip (CSV or GPX): if it is an OSM map (.osm.gz), give it as the map (--osm); else decompress it
            src/test/resources/bad-input/osm/one_road.osm           | this is an OSM map (XML), not a trip: give it as the map (--osm)
            """)
    void aMapGivenAsATripIsSaidToBeAMap(String file, String problem) {
        Path p = Path.of(file);
        InputException e = assertThrows(InputException.class, () -> reader.read(p));
        assertEquals(p + ": " + problem, e.getMessage());
    }

    @Test
    void aLeapSecondIsReadAsTheLastInstantOfItsMinute() {
        // the end of 2016 as a receiver counting UTC wrote it: 23:59:59, 23:59:60, then 00:00:00
        Trajectory t = reader.read(DIR.resolve("leap_second.gpx"));
        assertEquals(12, t.size());
        assertEquals(Instant.parse("2016-12-31T23:59:59Z"), t.fixes().get(5).time());
        assertEquals(Instant.parse("2016-12-31T23:59:59.999999999Z"), t.fixes().get(6).time());
        assertEquals(Instant.parse("2017-01-01T00:00:00Z"), t.fixes().get(7).time());
        assertEquals(List.of(), t.warnings(), "the times increase: nothing to say");
        assertEquals(Instant.parse("2016-12-31T23:59:59.999999999Z"),
                Timestamps.parse("2016-12-31 23:59:60.5", ZoneOffset.UTC), "its fraction too");
        assertEquals(Instant.parse("2016-12-31T23:59:59.999999999Z"),
                Timestamps.parse("2017-01-01T00:59:60+01:00", ZoneOffset.UTC), "in its own offset");
        assertEquals(Instant.parse("2016-12-31T23:59:59.999999999Z"),
                Timestamps.parse("31-dic-2016 23:59:60.000", ZoneOffset.UTC), "in MATLAB's form");
    }
}
