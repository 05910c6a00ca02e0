package io.github.stpiwc.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.gpx.Gpx11Schema;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code match} run in-process on a recorded trip: its files, their names and their schema. */
class MatchCommandTest {

    private static final Pattern THESIS_NAME =
            Pattern.compile("\\d{4}_\\d{2}_\\d{2}_\\d{2}_\\d{2}_\\d{2}_((S0|GV|AV|iwc)_candidates_number|TP_point)_\\d+\\.gpx");

    @TempDir
    static Path out;
    static String stdout;
    static int exit;

    @BeforeAll
    static void runOnTrack26() {
        StringWriter o = new StringWriter();
        StringWriter e = new StringWriter();
        exit = Main.run(new String[] {"match", "--osm", "data/kubicka/00000026/map.osm",
            "--trip", "data/kubicka/00000026/track.csv", "--out", out.toString()},
                new PrintWriter(o), new PrintWriter(e));
        stdout = o.toString();
        assertEquals("", e.toString());
    }

    /** The per-candidate GPX files of the run (not the route and snapped-fix tracks). */
    private static List<Path> gpxFiles() throws Exception {
        try (Stream<Path> s = Files.list(CliRun.latest(out))) {
            return s.filter(p -> p.toString().endsWith(".gpx") && !p.getFileName().toString().contains("_route.")
                    && !p.getFileName().toString().contains("_snapped.")).sorted().toList();
        }
    }

    @Test
    void printsOneSummaryLinePerVariant() {
        assertEquals(ExitCodes.OK, exit);
        for (String v : new String[] {"S0:", "GV:", "AV:", "iwc:"}) {
            assertTrue(stdout.lines().anyMatch(l -> l.startsWith(v) && l.contains("359 points")), stdout);
        }
        assertTrue(stdout.lines().anyMatch(l -> l.startsWith("TP:") && l.contains("361 points")
                && l.matches(".*, \\d+ restarts?, .*")), stdout);
    }

    @Test
    void writesOneThesisNamedGpxPerMatchedPointAndVariant() throws Exception {
        List<Path> files = gpxFiles();
        List<String> rows = Files.readAllLines(CliRun.latest(out).resolve("matches.csv"));
        long matchedRows = rows.stream().skip(1).filter(r -> r.split(",", -1)[6].length() > 0).count();
        assertEquals(1 + 4 * 359 + 361, rows.size()); // the thesis variants match points 2 .. n-1, TP all
        assertEquals(matchedRows, files.size());
        for (Path f : files) {
            assertTrue(THESIS_NAME.matcher(f.getFileName().toString()).matches(), f.toString());
        }
    }

    @Test
    void everyGpxValidatesAgainstTheGpx11Schema() {
        assertTrue(Gpx11Schema.assertAllValid(out).size() > 1000);
    }

    @Test
    void gpxHoldsSourceTargetAndTrajectoryPoint() throws Exception {
        String text = Files.readString(gpxFiles().get(0));
        assertTrue(text.contains("<name>1</name>"));
        assertTrue(text.contains("<name>2</name>"));
        assertTrue(text.contains("<name>3</name>"));
        assertTrue(text.contains("<wpt "));
        assertEquals(2, text.split("<trkpt ", -1).length - 1);
    }

    @Test
    void leavesNoStagingFolderBehind() throws Exception {
        try (Stream<Path> s = Files.list(out)) {
            assertTrue(s.noneMatch(p -> p.getFileName().toString().startsWith(".")));
        }
        try (Stream<Path> s = Files.list(CliRun.latest(out))) {
            assertTrue(s.noneMatch(p -> p.getFileName().toString().startsWith(".")), "no owner file in the run");
        }
    }
}
