package io.github.stpiwc.osm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.code_intelligence.jazzer.junit.FuzzTest;
import io.github.stpiwc.InputException;
import io.github.stpiwc.network.RoadNetwork;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * Any bytes given to the OSM reader, plain or gzip-compressed, end in a road network or in an
 * {@link InputException}: never another exception. In the normal build this runs on the seeds in
 * {@code OsmReaderFuzzTestInputs/}; with {@code JAZZER_FUZZ=1} Jazzer mutates them (see the
 * Fuzzing section of README.md).
 */
class OsmReaderFuzzTest {

    private static final Path DIR = tempDir();

    private static Path tempDir() {
        try {
            Path dir = Files.createTempDirectory("osm-fuzz");
            dir.toFile().deleteOnExit();
            return dir;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    @FuzzTest(maxDuration = "5m")
    void osmReaderEndsInANetworkOrInputException(byte[] bytes) throws IOException {
        Path file = Files.write(DIR.resolve("map.osm"), bytes);
        for (RoadProfile profile : RoadProfile.values()) {
            OsmReader reader = new OsmReader(profile);
            try {
                LoadedNetwork loaded = reader.load(file);
                RoadNetwork network = loaded.network();
                assertFalse(network.edges().isEmpty());
                assertEquals(network.edges().size(), loaded.report().segments());
                assertTrue(loaded.report().waysKept() <= loaded.report().waysSeen());
            } catch (InputException e) {
                assertEquals(file, e.file());
                assertTrue(e.getMessage().startsWith(file + ":") && !e.getMessage().contains("\n"), e.getMessage());
            }
        }
    }
}
