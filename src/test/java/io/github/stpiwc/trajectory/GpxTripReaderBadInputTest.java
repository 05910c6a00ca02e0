package io.github.stpiwc.trajectory;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.FileReadProbe;
import io.github.stpiwc.Fixtures;
import io.github.stpiwc.InputException;
import java.nio.file.Path;
import java.time.Duration;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** What the GPX trip reader says about each way a track file can be broken. */
class GpxTripReaderBadInputTest {

    private static final TripReader STRICT = new TripReader(TripOptions.defaults());
    private static final TripReader SKIPPING = new TripReader(
            new TripOptions(SpeedUnit.MPS, true, TripOptions.defaults().zone()));

    @TempDir
    Path dir;

    private static InputException refused(Path file) {
        InputException e = assertThrows(InputException.class, () -> STRICT.read(file));
        assertEquals(file, e.file());
        assertTrue(e.getMessage().startsWith(file.toString()), e.getMessage());
        return e;
    }

    @ParameterizedTest(name = "{0}: line {1}, {2}")
    @CsvSource(delimiter = '|', textBlock = """
            empty.gpx              | 1 | empty file
            trkpt_without_lat.gpx  | 5 | <trkpt> without lat
            trkpt_without_lon.gpx  | 5 | <trkpt> without lon
            text_in_lat.gpx        | 6 | <trkpt> lat 'north' is not a number
            lat_out_of_range.gpx   | 5 | <trkpt> lat -90.5 is outside [-90, 90]
            lon_out_of_range.gpx   | 5 | <trkpt> lon 181.0 is outside [-180, 180]
            nan_lat.gpx            | 5 | <trkpt> lat is 'NaN', not a finite number
            infinite_lon.gpx       | 5 | <trkpt> lon is '-Infinity', not a finite number
            unparseable_time.gpx   | 5 | unreadable timestamp 'yesterday noon'
            latin1_undeclared.gpx  | 3 | not UTF-8 text
            """)
    void namesTheLineColumnAndProblem(String fixture, long line, String problem) {
        InputException e = refused(Fixtures.trip(fixture));
        assertEquals(line, e.line(), e.getMessage());
        if (!fixture.startsWith("empty")) {
            assertTrue(e.column() > 0, "an XML error names the column: " + e.getMessage());
        }
        assertTrue(e.problem().contains(problem), e.getMessage());
    }

    @Test
    void noTrackPointIsAnEmptyTripNotAnError() {
        assertEquals(0, STRICT.read(Fixtures.trip("no_trkpt.gpx")).size());
    }

    @Test
    void skipBadRowsSkipsThePointAndCountsIt() {
        Trajectory t = SKIPPING.read(Fixtures.trip("text_in_lat.gpx"));
        assertEquals(5, t.size());
        assertEquals(1, t.skippedRows());
    }

    @Test
    void externalEntityIsRefusedAndNeverRead() throws Exception {
        FileReadProbe probe = FileReadProbe.create(dir, "secret", "INJECTED");
        Path gpx = Fixtures.withProbe(Fixtures.trip("xxe.gpx"), dir, probe.uri());
        InputException e = assertTimeoutPreemptively(Duration.ofSeconds(5), () -> refused(gpx));
        assertTrue(e.problem().contains("DOCTYPE declarations are refused"), e.getMessage());
        assertFalse(probe.wasRead(), "the parser opened the file the external entity names");
    }

    @Test
    void entityExpansionBombIsRefusedWithinASecond() {
        Path gpx = Fixtures.trip("billion_laughs.gpx");
        InputException e = assertTimeoutPreemptively(Duration.ofSeconds(1), () -> refused(gpx));
        assertTrue(e.problem().contains("DOCTYPE declarations are refused"), e.getMessage());
    }
}
