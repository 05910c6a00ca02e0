package io.github.stpiwc.trajectory;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.InputException;
import java.io.ByteArrayInputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Trips as fleets export them: several per file, epoch milliseconds, speed units, odd headers, no times. */
class TripsAsTheyComeTest {

    private static final Path PLAIN = Path.of("data/kubicka/00000051/track.csv");
    private final TripReader reader = new TripReader(TripOptions.defaults());

    /** The first n rows of the sample trip as (timestamp, latitude, longitude, speed) strings. */
    private static List<String[]> sampleRows(int n) throws Exception {
        List<String[]> rows = new ArrayList<>();
        for (String line : Files.readAllLines(PLAIN).subList(1, n + 1)) {
            rows.add(line.split(",", -1));
        }
        return rows;
    }

    @Test
    void aTripColumnSplitsAFileIntoTripsInTheOrderTheyFirstAppear(@TempDir Path tmp) throws Exception {
        StringBuilder csv = new StringBuilder("vehicle_id,timestamp,latitude,longitude\n");
        List<String[]> rows = sampleRows(6);
        // two vehicles, interleaved as an export sorted by time would give them
        for (int i = 0; i < 6; i++) {
            String[] r = rows.get(i);
            csv.append(i % 2 == 0 ? "van-7" : "car-2").append(',').append(r[0]).append(',').append(r[1]).append(',')
                    .append(r[2]).append('\n');
        }
        Path f = Files.writeString(tmp.resolve("fleet.csv"), csv);
        List<Trajectory> trips = reader.readAll(f);
        assertEquals(List.of("van-7", "car-2"), trips.stream().map(Trajectory::name).toList());
        assertEquals(3, trips.get(0).size());
        for (Trajectory t : trips) {
            for (int i = 0; i < t.size(); i++) {
                assertEquals(i, t.fixes().get(i).index(), "fixes numbered within their trip");
            }
        }
        assertEquals(Double.parseDouble(rows.get(1)[1]), trips.get(1).fixes().get(0).latDeg());
        assertTrue(trips.get(0).readAs().contains("trip=vehicle_id"), trips.get(0).readAs());
        InputException e = assertThrows(InputException.class, () -> reader.read(f));
        assertTrue(e.getMessage().contains("holds 2 trips"), e.getMessage());
    }

    @Test
    void aNamedTripColumnOverridesTheUsualNames(@TempDir Path tmp) throws Exception {
        Path f = Files.writeString(tmp.resolve("t.csv"), "id,journey,time,lat,lon\n1,a,0,45.0,9.0\n2,a,1,45.0,9.0001\n"
                + "3,b,2,45.0,9.0002\n");
        TripReader byJourney = new TripReader(TripOptions.defaults().withColumns(
                new TripOptions.Columns(null, null, null, null, "journey")));
        assertEquals(List.of("a", "b"), byJourney.readAll(f).stream().map(Trajectory::name).toList());
        assertEquals(3, reader.readAll(f).size(), "without it, the column id splits every row off");
    }

    @Test
    void aFolderGivesEveryCsvAndGpxInItByName(@TempDir Path tmp) throws Exception {
        Files.copy(PLAIN, tmp.resolve("b_trip.csv"));
        Files.copy(Path.of("data/graphhopper/issue-70/issue-70.gpx"), tmp.resolve("a_trip.gpx"));
        Files.writeString(tmp.resolve("notes.txt"), "not a trip");
        List<Trajectory> trips = reader.readAll(tmp);
        assertEquals(List.of("a_trip.gpx", "b_trip.csv"), trips.stream().map(Trajectory::name).toList());
        assertEquals(984, trips.get(1).size());
    }

    @Test
    void standardInputIsReadAsCsvOrGpx() throws Exception {
        List<Trajectory> csv = reader.readAll(new ByteArrayInputStream(Files.readAllBytes(PLAIN)), "-");
        assertEquals(984, csv.get(0).size());
        List<Trajectory> gpx = reader.readAll(
                new ByteArrayInputStream(Files.readAllBytes(Path.of("data/graphhopper/issue-70/issue-70.gpx"))), "-");
        assertEquals(17, gpx.get(0).size());
    }

    @Test
    void epochMillisecondsAndMicrosecondsAreToldByMagnitude(@TempDir Path tmp) throws Exception {
        Instant t0 = Instant.parse("2015-01-01T00:00:01Z");
        Path seconds = Files.writeString(tmp.resolve("s.csv"), "time,lat,lon\n1420070401,45,9\n1420070402.5,45,9.001\n");
        Path millis = Files.writeString(tmp.resolve("ms.csv"), "time,lat,lon\n1420070401000,45,9\n1420070402500,45,9.001\n");
        Path micros = Files.writeString(tmp.resolve("us.csv"),
                "time,lat,lon\n1420070401000000,45,9\n1420070402500000,45,9.001\n");
        for (Path f : List.of(seconds, millis, micros)) {
            Trajectory t = reader.read(f);
            assertEquals(t0, t.fixes().get(0).time(), f.toString());
            assertEquals(t0.plusMillis(1500), t.fixes().get(1).time(), f.toString());
        }
        assertTrue(reader.read(millis).readAs().contains("epoch ms (by magnitude)"), reader.read(millis).readAs());
        TripReader statedSeconds = new TripReader(TripOptions.defaults().withEpochUnit(EpochUnit.S));
        assertThrows(InputException.class, () -> statedSeconds.read(millis), "year 46970 is refused as seconds");
    }

    @Test
    void aSpeedHeaderSaysItsUnitAndASpeedThatDisagreesWithTheFixesIsWarnedOf(@TempDir Path tmp) throws Exception {
        List<String[]> rows = sampleRows(60);
        StringBuilder kmh = new StringBuilder("timestamp,latitude,longitude,speed_kmh\n");
        StringBuilder plain = new StringBuilder("timestamp,latitude,longitude,speed\n");
        for (String[] r : rows.subList(1, rows.size())) {
            double mps = Double.parseDouble(r[3]);
            String line = r[0] + "," + r[1] + "," + r[2] + "," + (mps * 3.6) + "\n";
            kmh.append(line);
            plain.append(line);
        }
        Trajectory named = reader.read(Files.writeString(tmp.resolve("kmh.csv"), kmh));
        assertEquals(Double.parseDouble(rows.get(1)[3]), named.fixes().get(0).speedMps(), 1e-9);
        assertTrue(named.readAs().contains("speed=speed_kmh (km/h, from its name)"), named.readAs());
        assertTrue(named.warnings().isEmpty(), named.warnings().toString());
        Trajectory misread = reader.read(Files.writeString(tmp.resolve("plain.csv"), plain));
        assertEquals(1, misread.warnings().size(), misread.warnings().toString());
        assertTrue(misread.warnings().get(0).matches("the recorded speeds are 3\\.\\d\\d times distance over time.*"
                + "km/h, not m/s\\?"), misread.warnings().get(0));
    }

    @Test
    void columnsTheReaderDoesNotKnowAreNamedByOption(@TempDir Path tmp) throws Exception {
        Path f = Files.writeString(tmp.resolve("odd.csv"), "when,y_deg,x_deg,v\n1420070401,45,9,3\n1420070402,45,9.0001,4\n");
        InputException e = assertThrows(InputException.class, () -> reader.read(f));
        assertTrue(e.getMessage().contains("no latitude column (named latitude or lat; columns found: when, y_deg"),
                e.getMessage());
        assertEquals(InputException.Remedy.NAME_COLUMNS, e.remedy());
        TripReader named = new TripReader(TripOptions.defaults().withColumns(
                new TripOptions.Columns("y_deg", "x_deg", "when", "v", null)));
        Trajectory t = named.read(f);
        assertEquals(2, t.size());
        assertEquals(9.0001, t.fixes().get(1).lonDeg());
        assertEquals(4, t.fixes().get(1).speedMps());
        TripReader wrong = new TripReader(TripOptions.defaults().withColumns(
                new TripOptions.Columns("lat", null, null, null, null)));
        assertTrue(assertThrows(InputException.class, () -> wrong.read(f)).getMessage()
                .contains("no column 'lat' for the latitude"));
    }

    @Test
    void aTraceWithoutTimesIsReadWithAWarning(@TempDir Path tmp) throws Exception {
        Trajectory csv = reader.read(Files.writeString(tmp.resolve("untimed.csv"), "lat,lon\n45,9\n45,9.001\n45,9.002\n"));
        assertEquals(3, csv.size());
        assertFalse(csv.timed());
        assertNull(csv.fixes().get(0).time());
        assertTrue(Double.isNaN(csv.fixes().get(0).secondsTo(csv.fixes().get(1))));
        assertTrue(csv.warnings().get(0).contains("only TP and nearest-road"), csv.warnings().toString());
        Trajectory gpx = reader.read(Path.of("src/test/resources/io/github/stpiwc/trajectory/andorra_no_times.gpx"));
        assertFalse(gpx.timed());
        assertEquals(21, gpx.size());
    }
}
