package io.github.stpiwc.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * An output named as one of the run's inputs, by its name, a link, a hard link or {@code ./x/../x}:
 * refused before any work, exit 2, in one line naming both; the input is left as it was (it was
 * overwritten by the report without a word).
 */
class OutputOverInputCliTest {

    private static final Path TRACK = Path.of("data/kubicka/00000051");

    @TempDir
    Path tmp;

    private Path map;
    private Path trip;
    private Path truth;
    private Map<Path, byte[]> before;

    /** Copies of the sample's map, trip and true route, which a run could overwrite. */
    @BeforeEach
    void copies() throws Exception {
        map = Files.copy(TRACK.resolve("map.osm"), tmp.resolve("map.osm"));
        List<String> rows = Files.readAllLines(TRACK.resolve("track.csv"));
        trip = Files.write(tmp.resolve("trip.csv"), rows.subList(0, 60));
        truth = Files.copy(TRACK.resolve("ground_truth_route.csv"), tmp.resolve("truth.csv"));
        before = Map.of(map, Files.readAllBytes(map), trip, Files.readAllBytes(trip), truth, Files.readAllBytes(truth));
    }

    private void assertRefusedNaming(CliRun run, String output, String input) throws Exception {
        assertEquals(ExitCodes.USAGE, run.exitCode(), run.err());
        List<String> lines = run.err().lines().toList();
        assertEquals(1, lines.size(), "one line: " + run.err());
        assertTrue(lines.get(0).startsWith("stp-iwc: " + output + " "), lines.get(0));
        assertTrue(lines.get(0).contains(input), lines.get(0));
        assertEquals("", run.out(), "no work done");
        for (Map.Entry<Path, byte[]> f : before.entrySet()) {
            assertArrayEquals(f.getValue(), Files.readAllBytes(f.getKey()), f.getKey() + " left as it was");
        }
        CliRun.assertNothingIn(tmp.resolve("out"));
    }

    private CliRun match(String html) {
        return CliRun.of("match", "--osm", map.toString(), "--trip", trip.toString(), "--no-gpx", "--variant", "TP",
                "--out", tmp.resolve("out").toString(), "--html", html);
    }

    @Test
    void matchRefusesAReportOverItsTripOrMap() throws Exception {
        assertRefusedNaming(match(trip.toString()), "--html", "the --trip file");
        assertRefusedNaming(match(map.toString()), "--html", "the --osm file");
        Path odd = tmp.resolve("x").resolve("..").resolve("trip.csv");
        Files.createDirectories(tmp.resolve("x"));
        assertRefusedNaming(match(odd.toString()), "--html", "the --trip file " + trip);
    }

    @Test
    void matchRefusesAReportOverItsTripThroughALinkOrAHardLink() throws Exception {
        Path link = Files.createSymbolicLink(tmp.resolve("report.html"), trip);
        assertRefusedNaming(match(link.toString()), "--html " + link, "is the --trip file " + trip);
        Path hard = Files.createLink(tmp.resolve("hard.html"), map);
        assertRefusedNaming(match(hard.toString()), "--html " + hard, "is the --osm file " + map);
    }

    @Test
    void matchRefusesAReportOverATripFileOfItsFolder() throws Exception {
        Path folder = Files.createDirectories(tmp.resolve("trips"));
        Path only = Files.copy(trip, folder.resolve("only.csv"));
        byte[] was = Files.readAllBytes(only);
        CliRun run = CliRun.of("match", "--osm", map.toString(), "--trip", folder.toString(), "--no-gpx", "--variant",
                "TP", "--out", tmp.resolve("out").toString(), "--html", only.toString());
        assertRefusedNaming(run, "--html " + only, "the --trip folder " + folder);
        assertArrayEquals(was, Files.readAllBytes(only));
    }

    @Test
    void evaluateRefusesAnOutputOverItsTruthTripMapOrAnotherOutput() throws Exception {
        for (String flag : List.of("--html", "--json", "--per-point")) {
            for (Map.Entry<String, Path> in : Map.of("--truth", truth, "--trip", trip, "--osm", map).entrySet()) {
                List<String> args = new ArrayList<>(List.of("evaluate", "--osm", map.toString(), "--trip",
                        trip.toString(), "--truth", truth.toString(), "--variant", "AV", flag,
                        in.getValue().toString()));
                assertRefusedNaming(CliRun.of(args.toArray(new String[0])), flag, "the " + in.getKey() + " file");
            }
        }
        Path same = tmp.resolve("figures.json");
        Files.createDirectories(tmp.resolve("sub"));
        CliRun twice = CliRun.of("evaluate", "--osm", map.toString(), "--trip", trip.toString(), "--truth",
                truth.toString(), "--variant", "AV", "--json", same.toString(), "--per-point",
                tmp.resolve("sub").resolve("..").resolve("figures.json").toString());
        assertEquals(ExitCodes.USAGE, twice.exitCode(), twice.err());
        assertTrue(twice.err().contains("are one file"), twice.err());
    }

    @Test
    void benchRefusesItsJsonOverItsTrip() throws Exception {
        assertRefusedNaming(CliRun.of("bench", "--osm", map.toString(), "--trip", trip.toString(), "--variant", "TP",
                "--load-runs", "1", "--warmup", "0", "--passes", "1", "--json", trip.toString()), "--json",
                "the --trip file");
    }
}
