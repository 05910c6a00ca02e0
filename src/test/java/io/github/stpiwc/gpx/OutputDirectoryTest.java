package io.github.stpiwc.gpx;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.LocalDateTime;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.condition.EnabledOnOs;
import org.junit.jupiter.api.condition.OS;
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
        assertEquals(List.of(first, "latest"), names());
        try (Stream<Path> s = Files.list(dir.resolve(first))) {
            assertEquals(List.of(first + "_S0_candidates_number_0.gpx"),
                    s.map(p -> p.getFileName().toString()).toList());
        }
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
    void aFailedCommitLeavesNoneOfTheRunsFiles() throws IOException {
        OutputDirectory out = OutputDirectory.open(dir, SAME_SECOND);
        Files.writeString(out.stage(out.stamp() + "_S0_candidates_number_0.gpx"), "a");
        Files.writeString(out.stage("trip-1/matches.csv"), "index,");
        // something else takes the run's folder before the commit
        Files.createDirectories(out.runFolder().resolve("occupied"));
        OutputException e = assertThrows(OutputException.class, out::commit);
        assertTrue(e.getMessage().startsWith(dir + ": cannot move the output into place"), e.getMessage());
        out.close();
        assertEquals(List.of(out.stamp()), names(), "no staging folder, no latest link");
        try (Stream<Path> s = Files.list(out.runFolder())) {
            assertEquals(List.of("occupied"), s.map(p -> p.getFileName().toString()).toList());
        }
    }

    @Test
    void aStagedNameMayNameASubfolderButNotLeaveTheRun() throws IOException {
        try (OutputDirectory out = OutputDirectory.open(dir, SAME_SECOND)) {
            Files.writeString(out.stage("trip-1/matches.csv"), "index,");
            assertThrows(IllegalArgumentException.class, () -> out.stage("../escaped.csv"));
            out.commit();
            assertTrue(Files.isRegularFile(dir.resolve("latest").resolve("trip-1").resolve("matches.csv")));
        }
    }

    @Test
    void theStagingFolderOfAKilledRunIsRemovedByTheNextRun() throws Exception {
        // a run killed halfway: its staging folder names a process that has ended
        String java = ProcessHandle.current().info().command().orElse("java");
        Process gone = new ProcessBuilder(java, "-version").redirectErrorStream(true)
                .redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
        String owner = gone.pid() + " " + gone.info().startInstant().map(Object::toString).orElse("-");
        gone.waitFor();
        Path killed = dir.resolve(".staging-2015_01_01_00_00_00");
        Files.createDirectories(killed);
        Files.writeString(killed.resolve(".owner"), owner);
        Files.writeString(killed.resolve("2015_01_01_00_00_00_S0_candidates_number_0.gpx"), "<gpx>half");
        // a run still going on, in this very process
        String live;
        String nextStamp;
        try (OutputDirectory running = OutputDirectory.open(dir, SAME_SECOND)) {
            live = running.stamp();
            Files.writeString(running.stage("matches.csv"), "index,");
            try (OutputDirectory next = OutputDirectory.open(dir, SAME_SECOND.plusSeconds(5))) {
                nextStamp = next.stamp();
                next.commit();
            }
            assertTrue(Files.exists(dir.resolve(".staging-" + running.stamp())), "a live run keeps its folder");
            running.commit();
        }
        assertEquals(List.of(live, nextStamp, "latest").stream().sorted().toList(), names(),
                "the killed run's staging folder is gone");
    }

    @Test
    @EnabledOnOs(OS.LINUX)
    void aKilledRunNotYetReapedCountsAsGone() throws Exception {
        // the child ends at once; its parent (the outer sleep) never reaps it: a zombie, as under a
        // container's first process that reaps nothing
        Process parent = new ProcessBuilder("bash", "-c", "sleep 0.05 & echo $!; exec sleep 30").start();
        try {
            long zombie = Long.parseLong(new BufferedReader(new InputStreamReader(parent.getInputStream(),
                    StandardCharsets.US_ASCII)).readLine().trim());
            Path stat = Path.of("/proc", Long.toString(zombie), "stat");
            for (int i = 0; i < 100 && !Files.readString(stat).matches("(?s).*\\) Z .*"); i++) {
                Thread.sleep(20);
            }
            ProcessHandle h = ProcessHandle.of(zombie).orElseThrow();
            Path killed = dir.resolve(".staging-2015_01_01_00_00_00");
            Files.createDirectories(killed);
            Files.writeString(killed.resolve(".owner"),
                    zombie + " " + h.info().startInstant().map(Object::toString).orElse("-"));
            OutputDirectory.open(dir, SAME_SECOND).close();
            assertEquals(List.of(), names());
        } finally {
            parent.destroyForcibly();
        }
    }
}
