package io.github.stpiwc.gpx;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.LocalDateTime;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** All-or-nothing output and one stamp per run. */
class OutputDirectoryTest {

    private static final LocalDateTime SAME_SECOND = LocalDateTime.of(2015, 1, 1, 0, 0, 1, 250_000_000);

    @TempDir
    Path dir;

    private List<String> names() throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            return s.map(p -> p.getFileName().toString()).sorted().toList();
        }
    }

    @Test
    void runsStartingInTheSameSecondGetDistinctStamps() throws IOException {
        String first;
        try (OutputDirectory a = OutputDirectory.open(dir, SAME_SECOND)) {
            first = a.stamp();
            Files.writeString(a.stage(first + "_S0_candidates_number_0.gpx"), "a");
            a.commit();
        }
        try (OutputDirectory b = OutputDirectory.open(dir, SAME_SECOND);
             OutputDirectory c = OutputDirectory.open(dir, SAME_SECOND.plusNanos(500_000_000))) {
            assertNotEquals(first, b.stamp());
            assertNotEquals(first, c.stamp());
            assertNotEquals(b.stamp(), c.stamp());
        }
        assertEquals(List.of(first + "_S0_candidates_number_0.gpx"), names());
    }

    @Test
    void aRunThatFailsBeforeCommitLeavesNothing() throws IOException {
        try (OutputDirectory out = OutputDirectory.open(dir, SAME_SECOND)) {
            Files.writeString(out.stage(out.stamp() + "_S0_candidates_number_0.gpx"), "<gpx>half");
            Files.writeString(out.stage("matches.csv"), "index,");
            // the run fails here: no commit
        }
        assertEquals(List.of(), names());
    }

    @Test
    void aFailedCommitTakesBackTheFilesAlreadyMoved() throws IOException {
        Files.createDirectories(dir.resolve("matches.csv").resolve("occupied"));
        OutputDirectory out = OutputDirectory.open(dir, SAME_SECOND);
        Files.writeString(out.stage(out.stamp() + "_S0_candidates_number_0.gpx"), "a");
        Files.writeString(out.stage(out.stamp() + "_S0_candidates_number_1.gpx"), "b");
        Files.writeString(out.stage("matches.csv"), "index,");
        OutputException e = assertThrows(OutputException.class, out::commit);
        assertTrue(e.getMessage().startsWith(dir + ": cannot move the output into place"), e.getMessage());
        out.close();
        assertEquals(List.of("matches.csv"), names());
        assertTrue(Files.isDirectory(dir.resolve("matches.csv").resolve("occupied")));
    }
}
