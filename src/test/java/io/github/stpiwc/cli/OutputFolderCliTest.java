package io.github.stpiwc.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.Fixtures;
import io.github.stpiwc.gpx.Gpx11Schema;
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

/**
 * The output folder: created when missing, refused early when it cannot be written, one folder per
 * run, never clobbered, {@code latest} pointing at the latest run.
 */
class OutputFolderCliTest {

    private static final Pattern WROTE = Pattern.compile("wrote (\\d+) GPX files, matches.csv, .* to (\\S+) "
            + "\\(the latest run is also (\\S+)\\)");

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

    private record Wrote(int gpxFiles, Path run) {
        String stamp() {
            return run.getFileName().toString();
        }
    }

    private static Wrote wrote(CliRun run) {
        assertEquals(ExitCodes.OK, run.exitCode(), run.err());
        Matcher m = WROTE.matcher(run.out());
        assertTrue(m.find(), run.out());
        return new Wrote(Integer.parseInt(m.group(1)), Path.of(m.group(2)));
    }

    private static Set<String> namesIn(Path dir) throws IOException {
        try (var s = Files.list(dir)) {
            return new HashSet<>(s.map(p -> p.getFileName().toString()).toList());
        }
    }

    @Test
    void missingOutputFolderIsCreatedAndHoldsOneFolderForTheRun() throws IOException {
        Path out = tmp.resolve("not").resolve("there").resolve("yet");
        Wrote w = wrote(match(out));
        assertEquals(out.resolve(w.stamp()), w.run());
        assertTrue(w.stamp().matches("\\d{4}_\\d{2}_\\d{2}_\\d{2}_\\d{2}_\\d{2}"), w.stamp());
        assertEquals(Set.of(w.stamp(), "latest"), namesIn(out), "the output folder lists runs, not files");
        assertEquals(w.gpxFiles() + 4 + 1, CliRun.filesIn(w.run(), ".gpx").size(),
                "per-candidate files, a snapped-fix track per thesis variant, TP's route");
        assertEquals(List.of("matches.csv", "route.csv"), CliRun.filesIn(w.run(), ".csv"));
        assertEquals(List.of("route.geojson"), CliRun.filesIn(w.run(), ".geojson"));
        assertTrue(CliRun.filesIn(w.run(), ".gpx").stream().filter(n -> n.contains("_candidates_number_")
                || n.contains("_point_")).allMatch(n -> n.startsWith(w.stamp() + "_")), "thesis file names kept");
        assertEquals(Files.readString(w.run().resolve("matches.csv")),
                Files.readString(out.resolve("latest").resolve("matches.csv")));
    }

    @Test
    void outputThatIsARegularFileIsRefusedBeforeAnyInputIsRead() throws IOException {
        Path file = Files.writeString(tmp.resolve("a_file"), "keep me");
        // the trip does not exist: were the inputs read first, this would be a bad-input error
        CliRun.of("match", "--osm", Fixtures.SAMPLE_OSM.toString(), "--trip", tmp.resolve("missing.csv").toString(),
                        "--out", file.toString())
                .assertFailed(ExitCodes.OUTPUT, file, "", "exists and is not a folder");
        assertEquals("keep me", Files.readString(file));
    }

    @Test
    void outputBelowARegularFileIsRefusedBeforeAnyInputIsRead() throws IOException {
        Path file = Files.writeString(tmp.resolve("a_file"), "keep me");
        Path out = file.resolve("sub");
        CliRun.of("match", "--osm", Fixtures.SAMPLE_OSM.toString(), "--trip", tmp.resolve("missing.csv").toString(),
                        "--out", out.toString())
                .assertFailed(ExitCodes.OUTPUT, out, "", "cannot create the output folder");
        assertEquals("keep me", Files.readString(file));
    }

    @Test
    void onlyOneOfOsmAndTripIsABadCommandLineNotAMatchOfTheSample() {
        CliRun osmOnly = CliRun.of("match", "--osm", Fixtures.SAMPLE_OSM.toString(), "--out", tmp.toString());
        assertEquals(ExitCodes.USAGE, osmOnly.exitCode());
        assertTrue(osmOnly.err().startsWith("stp-iwc: give both --osm and --trip"), osmOnly.err());
        CliRun tripOnly = CliRun.of("match", "--trip", trip.toString(), "--out", tmp.resolve("o").toString());
        assertEquals(ExitCodes.USAGE, tripOnly.exitCode());
        CliRun.assertNothingIn(tmp.resolve("o"));
    }

    @Test
    void twoRunsBackToBackIntoOneFolderKeepTheirOwnFoldersAndLatestIsTheSecond() throws IOException {
        Path out = tmp.resolve("out");
        Wrote first = wrote(match(out));
        String firstTable = Files.readString(first.run().resolve("matches.csv"));
        List<String> firstGpx = CliRun.filesIn(first.run(), ".gpx");
        Wrote second = wrote(match(out));
        assertNotEquals(first.stamp(), second.stamp());
        assertEquals(Set.of(first.stamp(), second.stamp(), "latest"), namesIn(out));
        assertEquals(firstTable, Files.readString(first.run().resolve("matches.csv")), "first table kept");
        assertEquals(firstGpx, CliRun.filesIn(first.run(), ".gpx"), "first run's GPX files kept");
        assertEquals(out.resolve(second.stamp()).toRealPath(), out.resolve("latest").toRealPath());
        assertEquals(first.gpxFiles(), second.gpxFiles());
    }

    @Test
    void anOutputLinkToNothingIsSaidToBeOneBeforeAnyInputIsRead() throws IOException {
        Path gone = tmp.resolve("unmounted").resolve("runs");
        Path link = Files.createSymbolicLink(tmp.resolve("runs"), gone);
        for (Path out : List.of(link, link.resolve("today"))) {
            CliRun.of("match", "--osm", Fixtures.SAMPLE_OSM.toString(), "--trip", tmp.resolve("missing.csv").toString(),
                            "--out", out.toString())
                    .assertFailed(ExitCodes.OUTPUT, link, "", "is a link to " + gone + ", which does not exist");
        }
        assertTrue(Files.isSymbolicLink(link) && !Files.exists(gone), "the link is left as it is");
    }

    @Test
    void aLatestThatIsTheUsersOwnFolderOrFileIsLeftAndNotSaidToBeTheRun() throws IOException {
        Path out = tmp.resolve("out");
        Path mine = Files.createDirectories(out.resolve("latest"));
        Files.writeString(mine.resolve("notes.txt"), "mine");
        CliRun run = match(out);
        assertEquals(ExitCodes.OK, run.exitCode(), run.err());
        assertEquals("mine", Files.readString(mine.resolve("notes.txt")));
        assertTrue(Files.isDirectory(mine, java.nio.file.LinkOption.NOFOLLOW_LINKS), "not replaced by a link");
        String wrote = run.out().lines().filter(l -> l.startsWith("wrote ")).findFirst().orElseThrow();
        assertFalse(wrote.contains("the latest run is also"), wrote);
        assertTrue(wrote.endsWith(" (" + out.resolve("latest.txt") + " names it as the latest run)"), wrote);
        String stamp = Files.readString(out.resolve("latest.txt")).strip();
        assertTrue(Files.isRegularFile(out.resolve(stamp).resolve("matches.csv")), stamp);

        Path other = tmp.resolve("other");
        Files.createDirectories(other);
        Files.writeString(other.resolve("latest"), "my own file");
        Files.writeString(other.resolve("latest.txt"), "my own notes");
        CliRun again = match(other);
        assertEquals(ExitCodes.OK, again.exitCode(), again.err());
        assertEquals("my own file", Files.readString(other.resolve("latest")));
        assertEquals("my own notes", Files.readString(other.resolve("latest.txt")));
        String said = again.out().lines().filter(l -> l.startsWith("wrote ")).findFirst().orElseThrow();
        String run2 = namesIn(other).stream().filter(n -> n.matches("\\d{4}(_\\d{2}){5}")).findFirst().orElseThrow();
        assertTrue(said.endsWith(" to " + other.resolve(run2)), "no pointer named: " + said);
    }
}
