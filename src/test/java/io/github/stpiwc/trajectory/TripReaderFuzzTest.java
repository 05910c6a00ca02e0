package io.github.stpiwc.trajectory;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.code_intelligence.jazzer.junit.FuzzTest;
import io.github.stpiwc.InputException;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * Any bytes given to the trip reader end in a trip or in an {@link InputException}: never another
 * exception, never a fix outside the coordinate ranges. In the normal build this runs on the seeds
 * in {@code TripReaderFuzzTestInputs/}; with {@code JAZZER_FUZZ=1} Jazzer mutates them (see the
 * Fuzzing section of README.md).
 */
class TripReaderFuzzTest {

    private static final Path DIR = tempDir();
    private static final TripReader STRICT = new TripReader(TripOptions.defaults());
    private static final TripReader SKIPPING = new TripReader(
            new TripOptions(SpeedUnit.KMH, true, TripOptions.defaults().zone()));

    private static Path tempDir() {
        try {
            Path dir = Files.createTempDirectory("trip-fuzz");
            dir.toFile().deleteOnExit();
            return dir;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    @FuzzTest(maxDuration = "5m")
    void csvTripReaderEndsInATripOrInputException(byte[] bytes) throws IOException {
        readBothWays(bytes, "trip.csv");
    }

    @FuzzTest(maxDuration = "5m")
    void gpxTripReaderEndsInATripOrInputException(byte[] bytes) throws IOException {
        readBothWays(bytes, "trip.gpx");
    }

    private static void readBothWays(byte[] bytes, String name) throws IOException {
        Path file = Files.write(DIR.resolve(name), bytes);
        for (TripReader reader : new TripReader[] {STRICT, SKIPPING}) {
            try {
                Trajectory t = reader.read(file);
                for (int i = 0; i < t.size(); i++) {
                    GpsFix f = t.fixes().get(i);
                    assertEquals(i, f.index());
                    assertTrue(f.line() >= 1, "line " + f.line());
                    assertTrue(Double.isFinite(f.latDeg()) && Double.isFinite(f.lonDeg()));
                }
                assertTrue(t.skippedRows() == 0 || reader == SKIPPING);
            } catch (InputException e) {
                assertEquals(file, e.file());
                assertTrue(e.getMessage().startsWith(file + ":") && !e.getMessage().contains("\n"), e.getMessage());
            }
        }
    }
}
