package io.github.stpiwc;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The XXE tests rest on this probe telling a read from no read; so it is tested both ways. */
class FileReadProbeTest {

    @TempDir
    Path dir;

    @Test
    void reportsAReadAndServesItsPayload() throws Exception {
        assertTimeoutPreemptively(Duration.ofSeconds(10), () -> {
            FileReadProbe probe = FileReadProbe.create(dir, "probe", "secret payload");
            assertEquals("secret payload", Files.readString(Path.of(java.net.URI.create(probe.uri()))));
            assertTrue(probe.wasRead());
        });
    }

    @Test
    void reportsNoReadWhenNobodyOpenedIt() throws Exception {
        assertTimeoutPreemptively(Duration.ofSeconds(10), () -> {
            FileReadProbe probe = FileReadProbe.create(dir, "probe", "secret payload");
            assertFalse(probe.wasRead());
        });
    }
}
