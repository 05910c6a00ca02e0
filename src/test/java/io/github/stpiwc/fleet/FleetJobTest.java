package io.github.stpiwc.fleet;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.tp.TpParameters;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.locks.LockSupport;
import org.apache.flink.api.common.JobExecutionResult;
import org.apache.flink.api.common.functions.OpenContext;
import org.apache.flink.api.common.functions.RichMapFunction;
import org.apache.flink.api.common.state.CheckpointListener;
import org.apache.flink.runtime.testutils.MiniClusterResourceConfiguration;
import org.apache.flink.streaming.api.functions.sink.legacy.SinkFunction;
import org.apache.flink.test.junit5.MiniClusterExtension;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.RegisterExtension;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/**
 * The fleet job on a real Flink mini cluster (one task manager, four slots, matching at parallelism 2)
 * over a small fleet, six vehicles on a tiled recorded map, compared with the single-process run of
 * each vehicle's fixes.
 */
class FleetJobTest {

    @RegisterExtension
    static final MiniClusterExtension CLUSTER = new MiniClusterExtension(new MiniClusterResourceConfiguration.Builder()
            .setNumberTaskManagers(1).setNumberSlotsPerTaskManager(4).build());

    @TempDir
    Path dir;

    @Test
    void eachVehicleGetsExactlyTheMatchesOfTheSingleProcessRun() throws Exception {
        List<String> lines = FleetRuns.fleetLines();
        Path out = dir.resolve("out");
        JobExecutionResult r = FleetRuns.run(FleetRuns.options(FleetRuns.FLEET, out), s -> s, s -> { });
        Map<String, List<String>> expected = FleetRuns.reference(lines, Files.createDirectories(dir.resolve("trips")));
        assertEquals(expected, FleetRuns.committedRows(out));
        assertEquals(6, expected.size());
        assertEquals(1800L, (Long) r.getAccumulatorResult(FleetJob.FIXES));
        assertEquals(0L, (Long) r.getAccumulatorResult(FleetJob.LATE_FIXES));
    }

    @Test
    void aTaskThatHoldsOneMatcherRestoresTheOthersFromTheirStateAndGivesTheSameMatches() throws Exception {
        // the six vehicles' fixes interleave: with one matcher held, every switch lets one go
        System.setProperty(VehicleMatcher.MATCHERS_HELD_PROPERTY, "1");
        try {
            Path out = dir.resolve("out");
            FleetRuns.run(FleetRuns.options(FleetRuns.FLEET, out), s -> s, s -> { });
            assertEquals(FleetRuns.reference(FleetRuns.fleetLines(), Files.createDirectories(dir.resolve("trips"))),
                    FleetRuns.committedRows(out));
        } finally {
            System.clearProperty(VehicleMatcher.MATCHERS_HELD_PROPERTY);
        }
    }

    @Test
    void theMatchingOptionsOfTheCommandLineReachEveryVehiclesMatcher() throws Exception {
        // a narrow TP radius and a tight sigma: fewer candidates per fix, so other matches than the defaults give
        CommandLine cl = new CommandLine(new FleetMain());
        cl.parseArgs("--osm", FleetRuns.MAP.toString(), "--fixes", FleetRuns.FLEET.toString(), "--out",
                dir.resolve("out").toString(), "--parallelism", "2", "--tp-radius", "6", "--tp-sigma", "2",
                "--tp-lag", "1");
        FleetOptions o = ((FleetMain) cl.getCommand()).options().withCheckpointMs(100);
        MatchOptions asked = MatchOptions.defaults();
        asked = asked.withTp(new TpParameters(1, 6, 2, asked.tp().headingWeight(), asked.tp().betaM(),
                asked.tp().uTurnPenaltyM(), asked.tp().maxSpeedMps(), asked.tp().detourFactor(), asked.tp().minMoveM(),
                asked.tp().nodeUTurnM(), asked.tp().backStepM(), asked.tp().sparseSigmaM(), asked.tp().sparseGapS(),
                asked.tp().turnCostM(), asked.tp().maxWaitS()));
        assertEquals(asked, o.matching());
        FleetRuns.run(o, s -> s, s -> { });
        Map<String, List<String>> expected = FleetRuns.reference(FleetRuns.fleetLines(),
                Files.createDirectories(dir.resolve("trips")), asked);
        assertEquals(expected, FleetRuns.committedRows(dir.resolve("out")));
        assertNotEquals(FleetRuns.reference(FleetRuns.fleetLines(), Files.createDirectories(dir.resolve("defaults"))),
                expected, "the options change the matches, so the test sees whether they arrive");
    }

    @Test
    void fixesShuffledWithinTheBoundGiveTheSameMatchesAndLaterOnesAreCountedAsLate() throws Exception {
        long boundMs = 5_000;
        List<String> lines = FleetRuns.fleetLines();
        Random random = new Random(15);
        List<double[]> keys = new ArrayList<>();
        List<String> lateLines = new ArrayList<>();
        int v3 = 0;
        for (int i = 0; i < lines.size(); i++) {
            String l = lines.get(i);
            long t = java.time.Instant.parse(l.split(",")[1]).toEpochMilli();
            // every fix moves by up to just under the bound; five of one vehicle by three bounds
            boolean tooLate = l.startsWith("v0003,") && v3++ % 50 == 20;
            if (tooLate) {
                lateLines.add(l);
            }
            keys.add(new double[] {t + (tooLate ? 3 * boundMs : random.nextDouble() * (boundMs - 1)), i});
        }
        keys.sort(Comparator.comparingDouble(k -> k[0]));
        List<String> shuffled = new ArrayList<>();
        for (double[] k : keys) {
            shuffled.add(lines.get((int) k[1]));
        }
        assertEquals(6, lateLines.size());
        assertTrue(!shuffled.equals(lines), "the order changed");
        Path out = dir.resolve("out");
        JobExecutionResult r = FleetRuns.run(FleetRuns.options(FleetRuns.write(dir.resolve("shuffled.csv"), shuffled), out)
                .withOrder(boundMs, 120_000), s -> s, s -> { });

        assertEquals(6L, (Long) r.getAccumulatorResult(FleetJob.LATE_FIXES), "late: "
                + FleetRuns.committedLines(out.resolve("late"), false) + " expected " + lateLines);
        List<String> kept = new ArrayList<>(lines);
        kept.removeAll(lateLines);
        Map<String, List<String>> expected = FleetRuns.reference(kept, Files.createDirectories(dir.resolve("trips")));
        assertEquals(expected, FleetRuns.committedRows(out), "the same matches as the single-process run in order"
                + " (v0003 without its six late fixes)");
        List<String> written = FleetRuns.committedLines(out.resolve("late"), false);
        assertEquals(lateLines.stream().map(FleetJobTest::instant).sorted().toList(),
                written.stream().map(FleetJobTest::instant).sorted().toList(), "the late fixes are written out");
    }

    @Test
    void aTaskFailingOnceAfterACheckpointRestartsAndCommitsExactlyTheFailureFreeOutput() throws Exception {
        FailOnce.reset();
        FleetProgress.FIXES.set(0);
        Path out = dir.resolve("out");
        FleetRuns.run(FleetRuns.options(FleetRuns.FLEET, out), in -> in.map(new Slowly()).name("slowly").setParallelism(1),
                s -> s.map(new FailOnce()).name("fails once"), s -> { });

        assertTrue(FailOnce.FAILED.get(), "the task threw");
        assertTrue(FailOnce.CHECKPOINTS_BEFORE.get() >= 1, "after a checkpoint");
        assertTrue(FailOnce.ATTEMPTS.contains(1), "and ran again: attempts " + FailOnce.ATTEMPTS);
        long read = FleetProgress.FIXES.get();
        assertTrue(read > 1800 && read < 2 * 1800, "the source resumed from the checkpoint, not from the start: "
                + read + " fixes read in all");
        Map<String, List<String>> expected = FleetRuns.reference(FleetRuns.fleetLines(),
                Files.createDirectories(dir.resolve("trips")));
        assertEquals(expected, FleetRuns.committedRows(out), "no match lost, none duplicated");
    }

    @Test
    void aVehicleSilentForTheIdleTimeoutIsFinishedMidStreamAndItsStateIsGone() throws Exception {
        List<String> lines = FleetRuns.fleetLines();
        List<String> cut = new ArrayList<>();
        int v0 = 0;
        for (String l : lines) {
            if (!l.startsWith("v0000,") || v0++ < 150) {
                cut.add(l);
            }
        }
        Collected.FINISHED.clear();
        Path out = dir.resolve("out");
        FleetRuns.run(FleetRuns.options(FleetRuns.write(dir.resolve("cut.csv"), cut), out).withOrder(5_000, 20_000), s -> s,
                s -> s.finished().addSink(new Collected()).setParallelism(1));

        VehicleFinished first = Collected.FINISHED.stream().filter(f -> f.vehicleId().equals("v0000")).findFirst()
                .orElseThrow();
        assertTrue(first.watermarkMs() < Long.MAX_VALUE, "finished while the others still drove: " + first);
        assertEquals(150, first.fixes());
        assertEquals(0, first.stateLeft(), "its keyed state is cleared");
        assertEquals(6, Collected.FINISHED.size(), "every vehicle finished once: " + Collected.FINISHED);
        Map<String, List<String>> expected = FleetRuns.reference(cut, Files.createDirectories(dir.resolve("trips")));
        assertEquals(expected, FleetRuns.committedRows(out), "its pending matches were flushed");
    }

    @Test
    void aVehicleComingBackAfterAnIdleFinishGetsTheNextTripNumberItsIndicesFromZero() throws Exception {
        List<String> lines = FleetRuns.fleetLines();
        List<String> both = new ArrayList<>(lines);
        for (String l : lines) {
            String[] f = l.split(",", 3);
            both.add(f[0] + "," + java.time.Instant.parse(f[1]).plusSeconds(3600) + "," + f[2]);
        }
        Path out = dir.resolve("out");
        FleetRuns.run(FleetRuns.options(FleetRuns.write(dir.resolve("twice.csv"), both), out), s -> s, s -> { });

        Map<String, List<String>> rows = FleetRuns.committedRows(out);
        Map<String, List<String>> first = FleetRuns.reference(lines, Files.createDirectories(dir.resolve("trips")));
        Map<String, List<String>> second = FleetRuns.reference(both.subList(lines.size(), both.size()),
                Files.createDirectories(dir.resolve("later")), MatchOptions.defaults(), 1);
        for (String vehicle : first.keySet()) {
            List<String> expected = new ArrayList<>(first.get(vehicle));
            expected.addAll(second.get(vehicle));
            assertEquals(expected, rows.get(vehicle), vehicle + ": trip 0, then trip 1 from index 0");
        }
        assertEquals(first.keySet(), rows.keySet());
        Set<String> keys = new java.util.HashSet<>();
        for (List<String> r : rows.values()) {
            for (String row : r) {
                String[] f = row.split(",", 3);
                assertTrue(keys.add(f[0] + "/" + FleetRuns.trip(row) + "/" + f[1]), "(vehicle, trip, index) twice: " + row);
            }
        }
        assertEquals(2 * 1800, keys.size());
    }

    private static java.time.Instant instant(String line) {
        return java.time.Instant.parse(line.split(",")[1]);
    }

    @Test
    void badLinesAreCountedAndWrittenWithTheirFileAndLineAndTheStreamGoesOn() throws Exception {
        List<String> lines = new ArrayList<>(FleetRuns.fleetLines().subList(0, 600));
        lines.add(100, "v0001,2015-01-01T00:00:30Z,41.7,twelve,3");
        lines.add(300, "v0002;2015-01-01T00:01:00Z;41.7;12.6");
        Path out = dir.resolve("out");
        JobExecutionResult r = FleetRuns.run(FleetRuns.options(FleetRuns.write(dir.resolve("bad.csv"), lines), out), s -> s,
                s -> { });
        assertEquals(2L, (Long) r.getAccumulatorResult(FleetJob.BAD_LINES));
        assertEquals(List.of("bad.csv:102: longitude 'twelve' is not a number",
                        "bad.csv:302: row has 1 fields, expected at least 4"),
                FleetRuns.committedLines(out.resolve("bad"), false).stream().sorted().toList());
        assertEquals(600, FleetRuns.committedRows(out).values().stream().mapToInt(List::size).sum());
    }

    /** Collects the finished trips of a run in this JVM. */
    static final class Collected implements SinkFunction<VehicleFinished> {
        static final ConcurrentLinkedQueue<VehicleFinished> FINISHED = new ConcurrentLinkedQueue<>();

        @Override
        public void invoke(VehicleFinished value, Context context) {
            FINISHED.add(value);
        }
    }

    /** Passes the input on at about a fix per millisecond, so that checkpoints complete mid-stream. */
    static final class Slowly implements org.apache.flink.api.common.functions.MapFunction<FixInput, FixInput> {
        @Override
        public FixInput map(FixInput in) {
            LockSupport.parkNanos(1_000_000);
            return in;
        }
    }

    /** Passes matched rows on, and throws once: at the first row after its 300th once a checkpoint has completed. */
    static final class FailOnce extends RichMapFunction<MatchRow, MatchRow> implements CheckpointListener {
        static final AtomicBoolean FAILED = new AtomicBoolean();
        static final AtomicInteger CHECKPOINTS_BEFORE = new AtomicInteger();
        static final Set<Integer> ATTEMPTS = ConcurrentHashMap.newKeySet();
        private transient boolean checkpointed;
        private transient long rows;

        static void reset() {
            FAILED.set(false);
            CHECKPOINTS_BEFORE.set(0);
            ATTEMPTS.clear();
        }

        @Override
        public void open(OpenContext context) {
            ATTEMPTS.add(getRuntimeContext().getTaskInfo().getAttemptNumber());
        }

        @Override
        public MatchRow map(MatchRow row) {
            if (++rows > 300 && checkpointed && FAILED.compareAndSet(false, true)) {
                throw new IllegalStateException("a failure injected by the test, after a checkpoint");
            }
            return row;
        }

        @Override
        public void notifyCheckpointComplete(long checkpointId) {
            checkpointed = true;
            if (!FAILED.get()) {
                CHECKPOINTS_BEFORE.incrementAndGet();
            }
        }
    }
}
