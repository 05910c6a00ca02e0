package io.github.stpiwc.cli;

import io.github.stpiwc.gpx.Gpx11Schema;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.Fixtures;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The output folder: created when missing, refused early when it cannot be written, never clobbered. */
class OutputFolderCliTest {

    private static final Pattern WROTE =
            Pattern.compile("wrote (\\d+) GPX files, \\S+_matches.csv and matches.csv to .* \\(run (\\S+)\\)");

    @TempDir
    Path tmp;

    private Path trip;

    /** The first 12 fixes of the real sample trip: short, so that a run writes few files. */
    @BeforeEach
    void shortTrip() throws IOException {
        trip = tmp.resolve("short_trip.csv");
        Files.write(trip, Files.readAllLines(Fixtures.SAMPLE_TRIP).subList(0, 13));
    }

    private CliRun match(Path out) {
        CliRun run = CliRun.of("match", "--osm", Fixtures.SAMPLE_OSM.toString(), "--trip", trip.toString(),
                "--out", out.toString());
        if (run.exitCode() == ExitCodes.OK) {
            Gpx11Schema.assertAllValid(out);
        }
        return run;
    }

    private record Wrote(int gpxFiles, String stamp) {
    }

    private static Wrote wrote(CliRun run) {
        assertEquals(ExitCodes.OK, run.exitCode(), run.err());
        Matcher m = WROTE.matcher(run.out());
        assertTrue(m.find(), run.out());
        return new Wrote(Integer.parseInt(m.group(1)), m.group(2));
    }

    @Test
    void missingOutputFolderIsCreated() {
        Path out = tmp.resolve("not").resolve("there").resolve("yet");
        Wrote w = wrote(match(out));
        assertTrue(w.gpxFiles() > 0);
        assertEquals(w.gpxFiles(), CliRun.filesIn(out, ".gpx").size());
        assertEquals(List.of(w.stamp() + "_matches.csv", "matches.csv"), CliRun.filesIn(out, ".csv"));
        assertEquals(List.of(), CliRun.filesIn(out, ".tmp"));
    }

    @Test
    void outputThatIsARegularFileIsRefusedBeforeAnyInputIsRead() throws IOException {
        Path file = Files.writeString(tmp.resolve("a_file"), "keep me");
        // the trip does not exist: were the inputs read first, this would be a bad-input error
        CliRun.of("match", "--trip", tmp.resolve("missing.csv").toString(), "--out", file.toString())
                .assertFailed(ExitCodes.OUTPUT, file, "", "exists and is not a folder");
        assertEquals("keep me", Files.readString(file));
    }

    @Test
    void outputBelowARegularFileIsRefusedBeforeAnyInputIsRead() throws IOException {
        Path file = Files.writeString(tmp.resolve("a_file"), "keep me");
        Path out = file.resolve("sub");
        CliRun.of("match", "--trip", tmp.resolve("missing.csv").toString(), "--out", out.toString())
                .assertFailed(ExitCodes.OUTPUT, out, "", "cannot create the output folder");
        assertEquals("keep me", Files.readString(file));
    }

    @Test
    void failureWhileMovingFilesIntoPlaceLeavesNoneOfTheRunsFiles() throws IOException {
        Path out = tmp.resolve("out");
        // a non-empty folder where matches.csv, the last file moved, should go
        Files.createDirectories(out.resolve("matches.csv"));
        Files.writeString(out.resolve("matches.csv").resolve("keep.txt"), "keep me");
        Files.writeString(out.resolve("notes.txt"), "mine");
        CliRun.of("match", "--osm", Fixtures.SAMPLE_OSM.toString(), "--trip", trip.toString(), "--out", out.toString())
                .assertFailed(ExitCodes.OUTPUT, out, "", "cannot move the output into place");
        try (var s = Files.list(out)) {
            assertEquals(Set.of("matches.csv", "notes.txt"), new HashSet<>(s.map(p -> p.getFileName().toString())
                    .toList()));
        }
        assertEquals("keep me", Files.readString(out.resolve("matches.csv").resolve("keep.txt")));
    }

    @Test
    void twoRunsBackToBackIntoOneFolderBothKeepTheirTablesAndMatchesCsvIsTheLatest() throws IOException {
        Path out = tmp.resolve("out");
        Wrote first = wrote(match(out));
        String firstTable = Files.readString(out.resolve(first.stamp() + "_matches.csv"));
        Wrote second = wrote(match(out));
        assertEquals(firstTable, Files.readString(out.resolve(first.stamp() + "_matches.csv")), "first table kept");
        assertEquals(Files.readString(out.resolve(second.stamp() + "_matches.csv")),
                Files.readString(out.resolve("matches.csv")));
    }

    @Test
    void twoRunsBackToBackIntoOneFolderBothKeepAllTheirGpxFiles() {
        Path out = tmp.resolve("out");
        Wrote first = wrote(match(out));
        List<String> afterFirst = CliRun.filesIn(out, ".gpx");
        Wrote second = wrote(match(out));
        List<String> afterSecond = CliRun.filesIn(out, ".gpx");

        assertNotEquals(first.stamp(), second.stamp());
        assertEquals(first.gpxFiles(), afterFirst.size());
        assertTrue(afterSecond.containsAll(afterFirst), "the second run overwrote or removed files of the first");
        assertEquals(first.gpxFiles() + second.gpxFiles(), afterSecond.size());
        assertTrue(afterFirst.stream().allMatch(n -> n.startsWith(first.stamp() + "_")));
        assertEquals(second.gpxFiles(), afterSecond.stream().filter(n -> n.startsWith(second.stamp() + "_")).count());
    }
}
