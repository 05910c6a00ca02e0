package io.github.stpiwc.gpx;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.condition.EnabledOnOs;
import org.junit.jupiter.api.condition.OS;
import org.junit.jupiter.api.io.TempDir;

/** A file written through a temporary name is never seen half-written. */
class AtomicFileTest {

    @TempDir
    Path dir;

    private static void failHalfway(Path temporary) throws IOException {
        Files.writeString(temporary, "{\"tracks\": [");
        throw new IOException("disk full");
    }

    @Test
    void writeThatFailsHalfwayLeavesNoFileAndNoTemporary() throws IOException {
        Path target = dir.resolve("report.json");
        OutputException e = assertThrows(OutputException.class,
                () -> AtomicFile.write(target, AtomicFileTest::failHalfway));
        assertTrue(e.getMessage().contains("report.json") && e.getMessage().contains("disk full"), e.getMessage());
        try (Stream<Path> s = Files.list(dir)) {
            assertEquals(List.of(), s.toList());
        }
    }

    @Test
    void writeThatFailsHalfwayKeepsTheOldFileWhole() throws IOException {
        Path target = Files.writeString(dir.resolve("report.json"), "{\"old\": true}");
        assertThrows(OutputException.class, () -> AtomicFile.write(target, AtomicFileTest::failHalfway));
        assertEquals("{\"old\": true}", Files.readString(target));
        try (Stream<Path> s = Files.list(dir)) {
            assertEquals(1, s.count());
        }
    }

    @Test
    @EnabledOnOs({OS.LINUX, OS.MAC})
    void theFileGetsThePermissionsOfAnyNewFileNotOwnerOnly() throws IOException {
        Path target = dir.resolve("report.html");
        AtomicFile.write(target, t -> Files.writeString(t, "<html>"));
        Path plain = Files.createFile(dir.resolve("plain.txt"));
        assertEquals(Files.getPosixFilePermissions(plain), Files.getPosixFilePermissions(target));
    }
}
