package io.github.stpiwc.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.Fixtures;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * Every numeric option of match, evaluate, bench and network is bounded: a value out of its range is
 * a bad command line (exit 2) naming the flag and the range, before anything is read (--threads
 * 2147483647 was an internal error, a radius of 10^308 m a run).
 */
class NumericOptionRangesCliTest {

    private static final String TRACK = "data/kubicka/00000051/";

    @TempDir
    Path tmp;

    /** The options each command needs besides the one tried. */
    private static List<String> command(String name) {
        return switch (name) {
            case "match" -> List.of("match", "--osm", TRACK + "map.osm", "--trip", TRACK + "track.csv", "--no-gpx");
            case "evaluate" -> List.of("evaluate", "--osm", TRACK + "map.osm", "--trip", TRACK + "track.csv",
                    "--truth", TRACK + "ground_truth_route.csv");
            case "bench" -> List.of("bench", "--osm", TRACK + "map.osm", "--trip", TRACK + "track.csv");
            case "network" -> List.of("network", "--osm", TRACK + "map.osm");
            default -> throw new IllegalArgumentException(name);
        };
    }

    /**
     * Per numeric flag of the matching parameters, a value past the most of its range (the parameters'
     * own test, MatchParametersTest, checks that every numeric one has a range; --tp-max-wait has no most
     * short of Infinity, which means "until the vehicle moves").
     */
    private static final String[][] PARAMETERS = {
        {"--min-distance", "1e308", "--max-axis", "1e308"}, {"--min-axis", "1e308", "--max-axis", "1e308"},
        {"--max-axis", "1e308"}, {"--grow-if-empty", "31"},
        {"--wd", "1e308"}, {"--eps-distance", "1e308"}, {"--eps-angle", "1e308"}, {"--tp-radius", "1e308"},
        {"--tp-sigma", "1e308"}, {"--tp-heading", "1e308"}, {"--tp-beta", "1e308"}, {"--tp-uturn", "1e308"},
        {"--tp-max-speed", "1e308"}, {"--tp-detour", "1e308"}, {"--tp-min-move", "1e308"},
        {"--tp-node-uturn", "1e308"}, {"--tp-back-step", "1e308"}, {"--tp-sparse-sigma", "1e308"},
        {"--tp-sparse-gap", "1e308"}, {"--tp-turn-cost", "1e308"},
        {"--max-map-bytes", "9223372036854775807"}, {"--max-map-nodes", "9223372036854775807"},
        {"--max-map-ways", "9223372036854775807"}, {"--max-map-relations", "9223372036854775807"},
        {"--max-map-strings", "9223372036854775807"}, {"--max-map-inflation", "2147483647"}};

    static Stream<Arguments> everyNumericParameterOfEveryCommand() {
        List<Arguments> out = new ArrayList<>();
        for (String c : List.of("match", "evaluate", "bench", "network")) {
            for (String[] p : PARAMETERS) {
                if (!c.equals("network") || p[0].startsWith("--max-map-")) {
                    out.add(Arguments.of(c, p[0], p[1], p.length > 2 ? p[2] + " " + p[3] : ""));
                }
            }
        }
        for (String[] own : new String[][] {{"match", "--threads", "2147483647"}, {"match", "--threads", "0"},
                {"bench", "--load-runs", "1001"}, {"bench", "--warmup", "100001"}, {"bench", "--passes", "0"},
                {"bench", "--full-scan-points", "2"}, {"bench", "--matcher-heap", "100001"}}) {
            out.add(Arguments.of(own[0], own[1], own[2], ""));
        }
        return out.stream();
    }

    @ParameterizedTest(name = "{0} {1} {2} {3}")
    @MethodSource("everyNumericParameterOfEveryCommand")
    void aValueOutOfRangeIsABadCommandLineNamingTheFlagAndItsRange(String name, String flag, String value,
                                                                 String more) {
        List<String> args = new ArrayList<>(command(name));
        if (!more.isEmpty()) {
            args.addAll(List.of(more.split(" ")));
        }
        args.addAll(List.of(flag, value, "--out", tmp.resolve("out").toString()).subList(0, name.equals("match") ? 4
                : 2));
        CliRun run = CliRun.of(args.toArray(new String[0]));
        assertEquals(ExitCodes.USAGE, run.exitCode(), run.err());
        String first = run.err().lines().findFirst().orElse("");
        assertTrue(first.matches("stp-iwc: " + flag + " must be in [\\[(]?[0-9.]+(\\.\\.|, )[0-9.A-Za-z]+\\]?.*, got "
                + ".*"), first);
        assertEquals("", run.out());
        CliRun.assertNothingIn(tmp.resolve("out"));
    }

    @Test
    void asManyThreadsAsAnIntHoldsWithTwoTripsIsABadCommandLineNotAnInternalError() throws Exception {
        Path trips = Files.createDirectories(tmp.resolve("trips"));
        List<String> all = Files.readAllLines(Fixtures.SAMPLE_TRIP);
        for (int k = 0; k < 2; k++) {
            List<String> rows = new ArrayList<>(List.of(all.get(0)));
            rows.addAll(all.subList(1 + 50 * k, 51 + 50 * k));
            Files.write(trips.resolve("t" + k + ".csv"), rows);
        }
        CliRun run = CliRun.of("match", "--osm", Fixtures.SAMPLE_OSM.toString(), "--trip", trips.toString(),
                "--threads", "2147483647", "--no-gpx", "--out", tmp.resolve("out").toString());
        assertEquals(ExitCodes.USAGE, run.exitCode(), run.err());
        assertTrue(run.err().startsWith("stp-iwc: --threads must be in 1..1024, got 2147483647"), run.err());
        CliRun ok = CliRun.of("match", "--osm", Fixtures.SAMPLE_OSM.toString(), "--trip", trips.toString(),
                "--threads", "1024", "--variant", "TP", "--no-gpx", "--out", tmp.resolve("out").toString());
        assertEquals(ExitCodes.OK, ok.exitCode(), ok.err());
    }
}
