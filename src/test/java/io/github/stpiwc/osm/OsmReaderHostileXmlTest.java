package io.github.stpiwc.osm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.FileReadProbe;
import io.github.stpiwc.Fixtures;
import io.github.stpiwc.InputException;
import java.lang.management.ManagementFactory;
import java.nio.file.Path;
import java.time.Duration;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/** Hostile XML: external entities are never resolved and entity expansion never starts. */
class OsmReaderHostileXmlTest {

    /** A road that would make the map readable, were the external entity ever resolved. */
    private static final String INJECTED_ROAD = "<node id=\"7\" lat=\"41.70\" lon=\"12.57\"/>"
            + "<node id=\"8\" lat=\"41.71\" lon=\"12.58\"/>"
            + "<way id=\"70\"><nd ref=\"7\"/><nd ref=\"8\"/><tag k=\"highway\" v=\"primary\"/></way>";

    /** What parsing the bomb may allocate, parser set-up included [bytes]. */
    private static final long ALLOCATION_BOUND_BYTES = 16L << 20;

    @TempDir
    Path dir;

    @ParameterizedTest
    @ValueSource(strings = {"xxe.osm", "xxe_parameter_entity.osm", "xxe_external_dtd.osm"})
    void externalEntityIsRefusedAndTheFileItNamesIsNeverOpened(String fixture) throws Exception {
        FileReadProbe probe = FileReadProbe.create(dir, "secret.xml", INJECTED_ROAD);
        Path map = Fixtures.withProbe(Fixtures.osm(fixture), dir, probe.uri());
        InputException e = assertTimeoutPreemptively(Duration.ofSeconds(5),
                () -> assertThrows(InputException.class, () -> new OsmReader(RoadProfile.CAR).read(map)));
        assertFalse(probe.wasRead(), "the parser opened the file the entity names");
        assertEquals(map, e.file());
        assertEquals(2, e.line(), e.getMessage());
        assertTrue(e.column() > 0, e.getMessage());
        assertTrue(e.problem().startsWith("DOCTYPE declarations are refused"), e.getMessage());
    }

    @Test
    void entityExpansionBombIsRefusedWithinASecondInBoundedMemory() {
        Path map = Fixtures.osm("billion_laughs.osm");
        com.sun.management.ThreadMXBean threads = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        long[] allocated = new long[1];
        InputException e = assertTimeoutPreemptively(Duration.ofSeconds(1), () -> {
            long before = threads.getCurrentThreadAllocatedBytes();
            try {
                return assertThrows(InputException.class, () -> new OsmReader(RoadProfile.CAR).read(map));
            } finally {
                allocated[0] = threads.getCurrentThreadAllocatedBytes() - before;
            }
        });
        assertTrue(e.problem().startsWith("DOCTYPE declarations are refused"), e.getMessage());
        assertTrue(allocated[0] < ALLOCATION_BOUND_BYTES, "allocated " + allocated[0] + " bytes");
    }
}
