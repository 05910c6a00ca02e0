package io.github.stpiwc.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.Fixtures;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Trip names as folder names: a name of 300 characters, or one of the run's own files
 * ({@code matches.csv}, {@code route.csv}, {@code latest}), gives a folder of its own that any file
 * system takes, and the run is kept (it was matched whole, then lost to "File name too long").
 */
class TripFolderNamesCliTest {

    @TempDir
    Path tmp;

    /** The sample's first 40 fixes under each trip name given, in one file with a trip_id column. */
    private Path tripsNamed(List<String> names) throws Exception {
        List<String> sample = Files.readAllLines(Fixtures.SAMPLE_TRIP);
        List<String> rows = new ArrayList<>(List.of("trip_id," + sample.get(0)));
        for (String name : names) {
            for (String r : sample.subList(1, 41)) {
                rows.add("\"" + name.replace("\"", "\"\"") + "\"," + r);
            }
        }
        return Files.write(tmp.resolve("trips.csv"), rows, StandardCharsets.UTF_8);
    }

    private static Set<String> foldersIn(Path run) throws Exception {
        try (Stream<Path> s = Files.list(run)) {
            return new LinkedHashSet<>(s.filter(Files::isDirectory).map(p -> p.getFileName().toString()).toList());
        }
    }

    @Test
    void tripNamesOfThreeHundredCharactersOrOfTheRunsOwnFilesGetBoundedFoldersOfTheirOwn() throws Exception {
        String longName = "a".repeat(300);
        List<String> names = List.of(longName, longName + "b", "matches.csv", "route.csv", "latest", "MATCHES.CSV",
                "é".repeat(200));
        Path out = tmp.resolve("out");
        CliRun run = CliRun.of("match", "--osm", Fixtures.SAMPLE_OSM.toString(), "--trip", tripsNamed(names).toString(),
                "--variant", "TP", "--no-gpx", "--out", out.toString());
        assertEquals(ExitCodes.OK, run.exitCode(), run.err());
        Path latest = CliRun.latest(out);
        assertTrue(Files.isRegularFile(latest.resolve("matches.csv")), "the run's table is the run's own file");
        Set<String> folders = foldersIn(latest);
        assertEquals(names.size(), folders.size(), "one folder per trip: " + folders);
        Set<String> lower = new HashSet<>();
        for (String f : folders) {
            assertTrue(f.getBytes(StandardCharsets.UTF_8).length <= 80, "within any file system's 255 bytes: " + f);
            assertTrue(lower.add(f.toLowerCase(Locale.ROOT)), "unique, letter case aside: " + folders);
            assertTrue(Files.isRegularFile(latest.resolve(f).resolve("route.csv")), f);
        }
        for (String own : List.of("matches.csv", "route.csv", "latest")) {
            assertTrue(lower.stream().noneMatch(f -> f.equals(own)), own + " is no trip's folder: " + folders);
        }
        List<String> table = Files.readAllLines(latest.resolve("matches.csv"), StandardCharsets.UTF_8);
        for (String name : names) {
            assertTrue(table.stream().anyMatch(l -> l.endsWith("," + name)), "the table keeps the name whole: " + name);
        }
        assertTrue(run.out().contains("trip " + longName + " of "), run.out());
        assertTrue(run.out().lines().anyMatch(l -> l.startsWith("trip " + longName + " of ")
                && l.contains(", in folder " + "a".repeat(69) + "-")), "the trip line names its folder: " + run.out());
    }

    @Test
    void theSameNamesGiveTheSameFoldersRunAfterRun() throws Exception {
        List<String> names = List.of("x".repeat(256) + "1", "x".repeat(256) + "2");
        Path trips = tripsNamed(names);
        List<Set<String>> runs = new ArrayList<>();
        for (String o : List.of("one", "two")) {
            CliRun run = CliRun.of("match", "--osm", Fixtures.SAMPLE_OSM.toString(), "--trip", trips.toString(),
                    "--variant", "TP", "--no-gpx", "--out", tmp.resolve(o).toString());
            assertEquals(ExitCodes.OK, run.exitCode(), run.err());
            runs.add(foldersIn(CliRun.latest(tmp.resolve(o))));
        }
        assertEquals(runs.get(0), runs.get(1));
        assertEquals(2, runs.get(0).size(), "names that differ past the cut keep folders of their own");
    }
}
