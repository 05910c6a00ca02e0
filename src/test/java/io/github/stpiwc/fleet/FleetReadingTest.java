package io.github.stpiwc.fleet;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.function.Function;
import org.apache.flink.api.common.JobStatus;
import org.apache.flink.core.execution.JobClient;
import org.apache.flink.runtime.testutils.MiniClusterResourceConfiguration;
import org.apache.flink.streaming.api.environment.StreamExecutionEnvironment;
import org.apache.flink.test.junit5.MiniClusterExtension;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.RegisterExtension;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * The fleet's input on a real mini cluster: the same fleet however its file writes times and orders
 * columns, and a followed folder into which files are moved while the job runs.
 */
class FleetReadingTest {

    @RegisterExtension
    static final MiniClusterExtension CLUSTER = new MiniClusterExtension(new MiniClusterResourceConfiguration.Builder()
            .setNumberTaskManagers(1).setNumberSlotsPerTaskManager(4).build());

    @TempDir
    Path dir;

    /** The fleet's lines, {@code vehicle_id,timestamp,latitude,longitude,speed}, each rewritten. */
    private static List<String> rewritten(List<String> lines, Function<String[], String> row) {
        List<String> out = new ArrayList<>();
        for (String l : lines) {
            out.add(row.apply(l.split(",", -1)));
        }
        return out;
    }

    private static long ms(String iso) {
        return Instant.parse(iso).toEpochMilli();
    }

    @ParameterizedTest
    @ValueSource(strings = {"epoch ms", "epoch s", "columns in another order"})
    void theSameFleetWrittenAnotherWayGivesTheSameMatches(String how) throws Exception {
        List<String> lines = FleetRuns.fleetLines();
        List<String> file = new ArrayList<>();
        switch (how) {
            case "epoch ms" -> {
                file.add(FixReading.TOPIC_HEADER);
                file.addAll(rewritten(lines, f -> String.join(",", f[0], String.valueOf(ms(f[1])), f[2], f[3], f[4])));
            }
            case "epoch s" -> {
                file.add(FixReading.TOPIC_HEADER);
                file.addAll(rewritten(lines, f -> String.join(",", f[0], java.math.BigDecimal.valueOf(ms(f[1])).movePointLeft(3).toPlainString(), f[2], f[3],
                        f[4])));
            }
            default -> {
                file.add("speed;lon;lat;time;vehicle_id");
                file.addAll(rewritten(lines, f -> String.join(";", f[4], f[3], f[2], f[1], f[0])));
            }
        }
        Path fixes = Files.write(dir.resolve("fleet.csv"), file);
        Path out = dir.resolve("out");
        FleetRuns.run(FleetRuns.options(fixes, out), s -> s, s -> { });
        assertEquals(FleetRuns.reference(lines, Files.createDirectories(dir.resolve("trips"))),
                FleetRuns.committedRows(out), how);
    }

    @Test
    void aFollowedFolderIsReadAsFilesAreMovedInUntilTheJobIsStopped() throws Exception {
        List<String> lines = FleetRuns.fleetLines();
        // the same fleet an hour later: the watermark it brings finishes every vehicle's first trip
        List<String> later = rewritten(lines, f -> String.join(",", f[0],
                Instant.parse(f[1]).plusSeconds(3600).toString(), f[2], f[3], f[4]));
        Path in = Files.createDirectories(dir.resolve("in"));
        Path out = dir.resolve("out");
        StreamExecutionEnvironment env = StreamExecutionEnvironment.getExecutionEnvironment();
        FleetJob.build(env, FleetRuns.options(in, out).following(in.toString()), s -> s);
        JobClient job = env.executeAsync("follow test");
        try {
            moveIn(FleetRuns.write(dir.resolve("a.csv"), lines), in);
            Thread.sleep(2 * FleetJob.FOLLOW_POLL.toMillis());
            moveIn(FleetRuns.write(dir.resolve("b.csv"), later), in);
            Map<String, List<String>> first = Map.of();
            Map<String, List<String>> expected = FleetRuns.reference(lines, Files.createDirectories(dir.resolve("trips")));
            long deadline = System.nanoTime() + 60_000_000_000L;
            int second = 0;
            while (System.nanoTime() < deadline && (!first.equals(expected) || second < 1000)) {
                Thread.sleep(200);
                first = new TreeMap<>();
                second = 0;
                for (var e : FleetRuns.committedRows(out).entrySet()) {
                    for (String row : e.getValue()) {
                        if (row.split(",")[2].startsWith("2015-01-01T00")) {
                            ((TreeMap<String, List<String>>) first).computeIfAbsent(e.getKey(), k -> new ArrayList<>())
                                    .add(row);
                        } else {
                            assertEquals(1, FleetRuns.trip(row), "the vehicle's second trip: " + row);
                            second++;
                        }
                    }
                }
            }
            assertEquals(expected, first, "the first file's trips, finished by the second file's watermark");
            assertTrue(second >= 1000, "the second file, moved in later, is read too: " + second + " rows");
            assertEquals(JobStatus.RUNNING, job.getJobStatus().get(), "a followed folder is read until stopped");
        } finally {
            job.cancel().get();
        }
    }

    /** Moves a file written elsewhere into the followed folder, as the README says to. */
    private static void moveIn(Path file, Path folder) throws java.io.IOException {
        Files.move(file, folder.resolve(file.getFileName()), StandardCopyOption.ATOMIC_MOVE);
    }
}
