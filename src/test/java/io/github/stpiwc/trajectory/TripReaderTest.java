package io.github.stpiwc.trajectory;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.time.ZoneId;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The trip formats: the thesis's MATLAB Mobile export, plain CSV and GPX. */
class TripReaderTest {

    private static final Path MATLAB = Path.of("data/thesis-format/00000051_matlab_it.csv");
    private static final Path PLAIN = Path.of("data/kubicka/00000051/track.csv");

    private final TripReader reader = new TripReader(TripOptions.defaults());

    @Test
    void matlabExportAndPlainCsvOfOneTripGiveTheSamePoints() {
        Trajectory m = reader.read(MATLAB);
        Trajectory p = reader.read(PLAIN);
        assertEquals(984, m.size());
        assertEquals(p.size(), m.size());
        for (int i = 0; i < m.size(); i++) {
            GpsFix a = m.fixes().get(i);
            GpsFix b = p.fixes().get(i);
            assertEquals(b.time(), a.time(), "instant of point " + i);
            assertEquals(b.latDeg(), a.latDeg(), 0.0, "latitude of point " + i);
            assertEquals(b.lonDeg(), a.lonDeg(), 0.0, "longitude of point " + i);
        }
    }

    @Test
    void matlabNaNSpeedIsUnknown(@TempDir Path tmp) throws Exception {
        Path f = tmp.resolve("matlab.csv");
        Files.writeString(f, "Timestamp;latitude;longitude;speed\n"
                + "01-gen-2015 00:00:01.000;41.726648;12.615796;NaN\n"
                + "01-gen-2015 00:00:02.000;41.726636;12.615799;1.36\n", StandardCharsets.UTF_8);
        Trajectory t = reader.read(f);
        assertTrue(Double.isNaN(t.fixes().get(0).speedMps()));
        assertEquals(1.36, t.fixes().get(1).speedMps(), 0);
        assertEquals(Instant.parse("2015-01-01T00:00:02Z"), t.fixes().get(1).time());
    }

    @Test
    void italianMonthsAndAZoneAreHonoured() {
        ZoneId rome = ZoneId.of("Europe/Rome");
        assertEquals(Instant.parse("2023-08-14T07:30:05.250Z"), Timestamps.parse("14-ago-2023 09:30:05.250", rome));
        assertEquals(Instant.parse("2024-12-01T00:00:00Z"), Timestamps.parse("01-dic-2024 00:00:00.000",
                ZoneId.of("UTC")));
    }

    @Test
    void isoAndEpochTimestamps() {
        ZoneId utc = ZoneId.of("UTC");
        Instant t = Instant.parse("2015-01-01T00:00:01.500Z");
        assertEquals(t, Timestamps.parse("2015-01-01T00:00:01.500Z", utc));
        assertEquals(t, Timestamps.parse("2015-01-01T01:00:01.500+01:00", utc));
        assertEquals(t, Timestamps.parse("2015-01-01 00:00:01.5", utc));
        assertEquals(t, Timestamps.parse(String.valueOf(t.getEpochSecond()) + ".5", utc));
    }

    @Test
    void tabSeparatedWithShortNamesAndKmh(@TempDir Path tmp) throws Exception {
        Path f = tmp.resolve("trip.tsv");
        Files.writeString(f, "time\tlat\tlng\tspeed\n1700000000\t45.1\t9.2\t36\n1700000001\t45.1001\t9.2\t72\n",
                StandardCharsets.UTF_8);
        Trajectory t = new TripReader(new TripOptions(SpeedUnit.KMH, false, ZoneId.of("UTC"))).read(f);
        assertEquals(2, t.size());
        assertEquals(10.0, t.fixes().get(0).speedMps(), 1e-9);
        assertEquals(20.0, t.fixes().get(1).speedMps(), 1e-9);
        assertEquals(3, t.fixes().get(1).line());
    }

    @Test
    void gpxTrackIsATrip(@TempDir Path tmp) throws Exception {
        Path f = tmp.resolve("trip.gpx");
        Files.writeString(f, """
                <?xml version="1.0"?>
                <gpx version="1.0" xmlns="http://www.topografix.com/GPX/1/0"><trk><trkseg>
                <trkpt lat="45.1" lon="9.2"><time>2015-01-01T00:00:00Z</time><speed>4.5</speed></trkpt>
                <trkpt lat="45.1001" lon="9.2"><time>2015-01-01T00:00:01Z</time></trkpt>
                </trkseg></trk></gpx>
                """, StandardCharsets.UTF_8);
        Trajectory t = reader.read(f);
        assertEquals(2, t.size());
        assertEquals(4.5, t.fixes().get(0).speedMps(), 0);
        assertTrue(Double.isNaN(t.fixes().get(1).speedMps()));
        assertEquals(Instant.parse("2015-01-01T00:00:01Z"), t.fixes().get(1).time());
    }
}
