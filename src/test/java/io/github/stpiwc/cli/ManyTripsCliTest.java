package io.github.stpiwc.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.Fixtures;
import io.github.stpiwc.gpx.MatchesCsv;
import java.io.ByteArrayInputStream;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Many trips in one run on one map load; standard input; a trace without times. */
class ManyTripsCliTest {

    @TempDir
    Path tmp;

    private Path trips;

    /** Three trips on the sample map: the sample's first 200 fixes, fixes 300-499, and 600-799 at one in 5. */
    @BeforeEach
    void threeTrips() throws Exception {
        List<String> all = Files.readAllLines(Path.of("data/kubicka/00000051/track.csv"));
        String header = all.get(0);
        trips = Files.createDirectories(tmp.resolve("trips"));
        Files.write(trips.resolve("a.csv"), withHeader(header, all.subList(1, 201)));
        Files.write(trips.resolve("b.csv"), withHeader(header, all.subList(301, 501)));
        List<String> sparse = new ArrayList<>();
        for (int i = 601; i < 801; i += 5) {
            sparse.add(all.get(i));
        }
        Files.write(trips.resolve("c.csv"), withHeader(header, sparse));
    }

    private static List<String> withHeader(String header, List<String> rows) {
        List<String> out = new ArrayList<>(List.of(header));
        out.addAll(rows);
        return out;
    }

    private CliRun match(String trip, Path out, String... more) {
        List<String> args = new ArrayList<>(List.of("match", "--osm", Fixtures.SAMPLE_OSM.toString(), "--trip", trip,
                "--out", out.toString(), "--no-gpx"));
        args.addAll(List.of(more));
        return CliRun.of(args.toArray(new String[0]));
    }

    /** The rows of a run's matches.csv without the trip column. */
    private static List<String> rowsWithoutTrip(Path out) throws Exception {
        List<String> lines = Files.readAllLines(CliRun.latest(out).resolve("matches.csv"));
        List<String> rows = new ArrayList<>();
        for (String line : lines.subList(1, lines.size())) {
            rows.add(line.substring(0, line.lastIndexOf(',')));
        }
        return rows;
    }

    @Test
    void aFolderOfTripsIsMatchedOnOneMapLoadAsEachTripAlone() throws Exception {
        CliRun run = match(trips.toString(), tmp.resolve("all"));
        assertEquals(ExitCodes.OK, run.exitCode(), run.err());
        assertEquals(1, run.out().lines().filter(l -> l.startsWith("map ")).count(), "one map load: " + run.out());
        for (String t : List.of("a.csv", "b.csv", "c.csv")) {
            assertTrue(run.out().contains("trip " + t + " of " + trips), run.out());
        }
        List<String> alone = new ArrayList<>();
        for (String t : List.of("a.csv", "b.csv", "c.csv")) {
            CliRun one = match(trips.resolve(t).toString(), tmp.resolve(t));
            assertEquals(ExitCodes.OK, one.exitCode(), one.err());
            alone.addAll(rowsWithoutTrip(tmp.resolve(t)));
        }
        assertEquals(alone, rowsWithoutTrip(tmp.resolve("all")));
        List<String> header = List.of(Files.readAllLines(CliRun.latest(tmp.resolve("all")).resolve("matches.csv"))
                .get(0).split(","));
        assertEquals("trip", header.get(MatchesCsv.Column.TRIP.ordinal()));
        for (String t : List.of("a.csv", "b.csv", "c.csv")) {
            assertTrue(Files.isRegularFile(CliRun.latest(tmp.resolve("all")).resolve(t).resolve("route.geojson")), t);
        }
    }

    @Test
    void oneThreadAndTwoGiveTheSameTable() throws Exception {
        assertEquals(ExitCodes.OK, match(trips.toString(), tmp.resolve("one"), "--threads", "1").exitCode());
        assertEquals(ExitCodes.OK, match(trips.toString(), tmp.resolve("two"), "--threads", "2").exitCode());
        assertEquals(Files.readAllLines(CliRun.latest(tmp.resolve("one")).resolve("matches.csv")),
                Files.readAllLines(CliRun.latest(tmp.resolve("two")).resolve("matches.csv")));
    }

    @Test
    void aTripColumnSplitsOneFileIntoTrips() throws Exception {
        List<String> rows = new ArrayList<>(List.of("trip_id," + Files.readAllLines(trips.resolve("a.csv")).get(0)));
        for (String t : List.of("a.csv", "b.csv")) {
            for (String r : Files.readAllLines(trips.resolve(t)).subList(1, 201)) {
                rows.add(t.charAt(0) + "," + r);
            }
        }
        Path fleet = Files.write(tmp.resolve("fleet.csv"), rows);
        CliRun run = match(fleet.toString(), tmp.resolve("fleet"), "--variant", "TP");
        assertEquals(ExitCodes.OK, run.exitCode(), run.err());
        assertTrue(run.out().contains("trip a of " + fleet + ": 200 points"), run.out());
        assertTrue(run.out().contains("trip b of " + fleet + ": 200 points"), run.out());
    }

    @Test
    void aTripsNameOfANewlineOrNulCannotForgeALineOfTheReport() throws Exception {
        String forged = "TP:  200 points, 200 matched, 0 restarts, route 9.99 km in 1 part, 1.0 ms";
        List<String> rows = new ArrayList<>(List.of("trip_id," + Files.readAllLines(trips.resolve("a.csv")).get(0)));
        for (String r : Files.readAllLines(trips.resolve("a.csv")).subList(1, 101)) {
            rows.add("\"x\n" + forged + "\"," + r);
        }
        for (String r : Files.readAllLines(trips.resolve("b.csv")).subList(1, 101)) {
            rows.add("\"y\u0000z\"," + r);
        }
        Path file = Files.write(tmp.resolve("names.csv"), rows);
        CliRun run = match(file.toString(), tmp.resolve("names"), "--variant", "TP");
        assertEquals(ExitCodes.OK, run.exitCode(), run.err());
        for (String printed : List.of(run.out(), run.err())) {
            assertTrue(printed.lines().noneMatch(l -> l.startsWith("TP:  200 points")), printed);
            assertTrue(printed.indexOf('\u0000') < 0, "no NUL printed");
        }
        assertTrue(run.out().contains("trip x\\n" + forged + " of " + file + ": 100 points"), run.out());
        assertTrue(run.out().contains("trip y\\u0000z of " + file + ": 100 points"), run.out());
    }

    @Test
    void tripColumnNoneReadsAFileAsOneTrip() throws Exception {
        List<String> rows = new ArrayList<>(List.of("trip_id," + Files.readAllLines(trips.resolve("a.csv")).get(0)));
        for (String r : Files.readAllLines(trips.resolve("a.csv")).subList(1, 201)) {
            rows.add((rows.size() % 2) + "," + r); // a column named like a trip column that is not one
        }
        Path file = Files.write(tmp.resolve("ids.csv"), rows);
        CliRun run = match(file.toString(), tmp.resolve("one"), "--variant", "TP", "--trip-column", "none");
        assertEquals(ExitCodes.OK, run.exitCode(), run.err());
        assertTrue(run.out().contains("trip " + file + ": 200 points"), run.out());
    }

    @Test
    void standardInputIsATrip() throws Exception {
        InputStream stdin = System.in;
        try {
            System.setIn(new ByteArrayInputStream(Files.readAllBytes(trips.resolve("a.csv"))));
            CliRun run = match("-", tmp.resolve("stdin"));
            assertEquals(ExitCodes.OK, run.exitCode(), run.err());
            assertTrue(run.out().contains("trip -: 200 points"), run.out());
        } finally {
            System.setIn(stdin);
        }
        assertEquals(ExitCodes.OK, match(trips.resolve("a.csv").toString(), tmp.resolve("file")).exitCode());
        assertEquals(rowsWithoutTrip(tmp.resolve("file")), rowsWithoutTrip(tmp.resolve("stdin")));
    }

    @Test
    void aTraceWithoutTimesIsMatchedByTpAndNearestAndTheVariantsSaySoInOneLineEach() {
        CliRun run = CliRun.of("match", "--osm", "src/test/resources/io/github/stpiwc/osm/andorra.osm.gz", "--trip",
                "src/test/resources/io/github/stpiwc/trajectory/andorra_no_times.gpx", "--variant", "all,nearest",
                "--no-gpx", "--out", tmp.resolve("untimed").toString());
        assertEquals(ExitCodes.OK, run.exitCode(), run.err());
        assertTrue(run.out().lines().anyMatch(l -> l.startsWith("TP:") && l.contains("21 points, 21 matched")),
                run.out());
        assertTrue(run.out().lines().anyMatch(l -> l.startsWith("nearest:") && l.contains("21 matched")), run.out());
        for (String v : List.of("S0", "GV", "AV", "iwc")) {
            assertTrue(run.err().lines().anyMatch(l -> l.startsWith("stp-iwc: " + v + " skipped for trip")
                    && l.contains("no times") && l.contains("TP and nearest match it")), run.err());
            assertTrue(run.out().lines().noneMatch(l -> l.startsWith(v + ":")), run.out());
        }
        CliRun thesisOnly = CliRun.of("match", "--osm", "src/test/resources/io/github/stpiwc/osm/andorra.osm.gz",
                "--trip", "src/test/resources/io/github/stpiwc/trajectory/andorra_no_times.gpx", "--variant", "AV",
                "--no-gpx", "--out", tmp.resolve("av").toString());
        assertEquals(ExitCodes.NOTHING_TO_MATCH, thesisOnly.exitCode(), thesisOnly.err());
    }

    @Test
    void aDatasetLoadsEachDistinctMapOnceAndMatchesAsOneRunPerTrack() throws Exception {
        Path data = Files.createDirectories(tmp.resolve("dataset"));
        Path map = Path.of("data/kubicka/00000051/map.osm").toAbsolutePath();
        Path truth = Path.of("data/kubicka/00000051/ground_truth_route.csv").toAbsolutePath();
        for (String t : List.of("a", "b")) {
            Path track = Files.createDirectories(data.resolve("track_" + t));
            Files.createSymbolicLink(track.resolve("map.osm"), map);
            if (t.equals("a")) {
                // a true route is not needed to match
                Files.createSymbolicLink(track.resolve("ground_truth_route.csv"), truth);
            }
            Files.copy(trips.resolve(t + ".csv"), track.resolve("track.csv"));
        }
        CliRun run = CliRun.of("match", "--dataset", data.toString(), "--variant", "AV,TP", "--no-gpx", "--out",
                tmp.resolve("ds").toString());
        assertEquals(ExitCodes.OK, run.exitCode(), run.err());
        assertEquals(1, run.out().lines().filter(l -> l.startsWith("map ")).count(), "one shared map: " + run.out());
        List<String> alone = new ArrayList<>();
        for (String t : List.of("a", "b")) {
            CliRun one = match(trips.resolve(t + ".csv").toString(), tmp.resolve("one_" + t), "--variant", "AV,TP");
            assertEquals(ExitCodes.OK, one.exitCode(), one.err());
            alone.addAll(rowsWithoutTrip(tmp.resolve("one_" + t)));
        }
        assertEquals(alone, rowsWithoutTrip(tmp.resolve("ds")));
        assertTrue(Files.isDirectory(CliRun.latest(tmp.resolve("ds")).resolve("track_a")));
        assertEquals(ExitCodes.USAGE, CliRun.of("match", "--dataset", data.toString(), "--osm", map.toString(),
                "--out", tmp.resolve("x").toString()).exitCode());
    }
}
