package io.github.stpiwc.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import io.github.stpiwc.Fixtures;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A folder of trips of which one is broken (an HTML error page saved as {@code .csv}) or is no file
 * (a named pipe): the broken one stops the run, in one line that names it and says neither to name a
 * column nor to skip rows but how to go on; with {@code --skip-bad-trips} the others are matched and
 * written, the file skipped is listed and the exit code is 3; a named pipe is said to be skipped,
 * never opened.
 */
class BadTripFilesInAFolderCliTest {

    @TempDir
    Path tmp;

    private Path trips;

    /** Two good trips (the sample's first 60 fixes and the next 60) and a web page saved as a trip. */
    @BeforeEach
    void folder() throws Exception {
        List<String> all = Files.readAllLines(Fixtures.SAMPLE_TRIP);
        trips = Files.createDirectories(tmp.resolve("trips"));
        for (int k = 0; k < 2; k++) {
            List<String> rows = new ArrayList<>(List.of(all.get(0)));
            rows.addAll(all.subList(1 + 60 * k, 61 + 60 * k));
            Files.write(trips.resolve("drive" + k + ".csv"), rows);
        }
        Files.writeString(trips.resolve("export.csv"), "<!DOCTYPE html>\n<html><head><title>503 Service Unavailable"
                + "</title></head><body><h1>Try again later</h1></body></html>\n");
    }

    private CliRun match(String... more) {
        List<String> args = new ArrayList<>(List.of("match", "--osm", Fixtures.SAMPLE_OSM.toString(), "--trip",
                trips.toString(), "--variant", "TP", "--no-gpx", "--out", tmp.resolve("out").toString()));
        args.addAll(List.of(more));
        return CliRun.of(args.toArray(new String[0]));
    }

    @Test
    void aWebPageInTheFolderStopsTheRunInOneLineThatSaysHowToGoOn() {
        CliRun run = match();
        run.assertFailed(ExitCodes.BAD_INPUT, trips.resolve("export.csv"), "1", "an HTML page, not a trip (CSV or "
                + "GPX)");
        assertFalse(run.err().contains("--lat-column") || run.err().contains("--skip-bad-rows"), run.err());
        assertTrue(run.err().contains("(or use --skip-bad-trips to match the other trips of " + trips + ")"),
                run.err());
        CliRun.assertNothingIn(tmp.resolve("out"));
    }

    @Test
    void skipBadTripsMatchesTheOthersListsTheFileSkippedAndExits3() throws Exception {
        CliRun run = match("--skip-bad-trips");
        assertEquals(ExitCodes.BAD_INPUT, run.exitCode(), run.err());
        for (String t : List.of("drive0.csv", "drive1.csv")) {
            assertTrue(run.out().contains("trip " + t + " of " + trips.resolve(t) + ": 60 points"), run.out());
        }
        List<String> err = run.err().lines().toList();
        assertTrue(err.get(0).startsWith("stp-iwc: warning: skipped " + trips.resolve("export.csv")
                + ":1: an HTML page"), run.err());
        assertEquals("stp-iwc: 1 trip file of " + trips + " skipped as unreadable, the others matched (exit code 3): "
                + trips.resolve("export.csv"), err.get(err.size() - 1));
        Path latest = CliRun.latest(tmp.resolve("out"));
        List<String> table = Files.readAllLines(latest.resolve("matches.csv"));
        assertEquals(1 + 120, table.size(), "both good trips' rows");
        assertTrue(Files.isDirectory(latest.resolve("drive0.csv")) && Files.isDirectory(latest.resolve("drive1.csv")));
    }

    @Test
    void skipBadTripsOfAFolderWhoseEveryFileIsBrokenIsBadInput() throws Exception {
        for (String t : List.of("drive0.csv", "drive1.csv")) {
            Files.writeString(trips.resolve(t), "latitude,longitude\nnorth,east\n");
        }
        CliRun run = match("--skip-bad-trips");
        assertEquals(ExitCodes.BAD_INPUT, run.exitCode(), run.err());
        assertTrue(run.err().lines().anyMatch(l -> l.startsWith("stp-iwc: " + trips + ": no trip file could be read: "
                + "3 skipped")), run.err());
        CliRun.assertNothingIn(tmp.resolve("out"));
    }

    @Test
    void aNamedPipeInTheFolderIsSaidToBeSkippedAndNeverOpened() throws Exception {
        Files.delete(trips.resolve("export.csv"));
        Path pipe = trips.resolve("live.csv");
        Process mkfifo = new ProcessBuilder("mkfifo", pipe.toString()).redirectErrorStream(true).start();
        assumeTrue(mkfifo.waitFor() == 0 && Files.exists(pipe), "mkfifo makes a named pipe here");
        CliRun run = assertTimeoutPreemptively(Duration.ofMinutes(2), () -> match());
        assertEquals(ExitCodes.OK, run.exitCode(), run.err());
        assertTrue(run.err().lines().anyMatch(l -> l.equals("stp-iwc: warning: " + pipe + " skipped: a named pipe "
                + "(FIFO), not a regular file")), run.err());
        assertTrue(run.out().contains("trip drive0.csv of "), run.out());
    }
}
