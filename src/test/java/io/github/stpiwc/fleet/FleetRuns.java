package io.github.stpiwc.fleet;

import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.gpx.MatchesCsv;
import io.github.stpiwc.matching.MatchedPoint;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.osm.RoadProfile;
import io.github.stpiwc.trajectory.Trajectory;
import io.github.stpiwc.trajectory.TripOptions;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.function.UnaryOperator;
import java.util.stream.Stream;
import org.apache.flink.configuration.Configuration;
import org.apache.flink.configuration.RestartStrategyOptions;
import org.apache.flink.streaming.api.datastream.DataStream;
import org.apache.flink.streaming.api.environment.StreamExecutionEnvironment;

/** The test fleet, the single-process runs it is compared with, and runs of the job on the test's cluster. */
final class FleetRuns {

    static final Path MAP = resource("map2x1.osm.gz");
    static final Path FLEET = resource("fleet.csv");

    /** The job over a fixes file into an output folder: the map above, parallelism 2, a checkpoint every 0.1 s. */
    static FleetOptions options(Path fixes, Path out) {
        return FleetOptions.files(MAP.toString(), fixes.toString(), out.toString(), 2).withCheckpointMs(100);
    }

    private FleetRuns() {
    }

    private static Path resource(String name) {
        try {
            return Path.of(FleetRuns.class.getResource(name).toURI());
        } catch (java.net.URISyntaxException e) {
            throw new IllegalStateException(e);
        }
    }

    /** The lines of the fleet file, header left out. */
    static List<String> fleetLines() {
        try {
            List<String> all = Files.readAllLines(FLEET, StandardCharsets.UTF_8);
            return new ArrayList<>(all.subList(1, all.size()));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** Writes fleet lines, with the header, to a file. */
    static Path write(Path file, List<String> lines) throws IOException {
        List<String> all = new ArrayList<>();
        all.add(FixReading.TOPIC_HEADER);
        all.addAll(lines);
        return Files.write(file, all, StandardCharsets.UTF_8);
    }

    /**
     * Each vehicle's rows from the single-process online run ({@link MapMatching#match} with TP at its
     * defaults) on that vehicle's fixes, read back as a trip by the library's own reader.
     */
    static Map<String, List<String>> reference(List<String> lines, Path dir) throws IOException {
        return reference(lines, dir, MatchOptions.defaults());
    }

    /** As {@link #reference(List, Path)}, TP with other options. */
    static Map<String, List<String>> reference(List<String> lines, Path dir, MatchOptions options) throws IOException {
        return reference(lines, dir, options, 0);
    }

    /** As {@link #reference(List, Path, MatchOptions)}, each vehicle's rows those of its trip {@code tripNumber}. */
    static Map<String, List<String>> reference(List<String> lines, Path dir, MatchOptions options, int tripNumber)
            throws IOException {
        Map<String, List<String>> trips = new TreeMap<>();
        for (String l : lines) {
            int c = l.indexOf(',');
            trips.computeIfAbsent(l.substring(0, c), k -> new ArrayList<>(List.of("timestamp,latitude,longitude,speed")))
                    .add(l.substring(c + 1));
        }
        Map<String, List<String>> out = new TreeMap<>();
        for (var e : trips.entrySet()) {
            Path trip = Files.write(dir.resolve(e.getKey() + ".csv"), e.getValue(), StandardCharsets.UTF_8);
            Trajectory t = MapMatching.readTrip(trip, TripOptions.defaults());
            List<String> rows = new ArrayList<>();
            for (MatchedPoint p : MapMatching.match(NetworkHolder.get(MAP.toString(), RoadProfile.CAR), t,
                    Strategy.TP, options).points()) {
                rows.add(e.getKey() + "," + MatchesCsv.line(p, String.valueOf(tripNumber)));
            }
            out.put(e.getKey(), rows);
        }
        return out;
    }

    /** Runs the job to its end on the test's cluster, restarting up to twice after a failure. */
    static org.apache.flink.api.common.JobExecutionResult run(FleetOptions o, UnaryOperator<DataStream<MatchRow>> tap,
                                                              java.util.function.Consumer<FleetJob.Streams> more)
            throws Exception {
        return run(o, in -> in, tap, more);
    }

    /** Runs the job with a step after its source. */
    static org.apache.flink.api.common.JobExecutionResult run(FleetOptions o, UnaryOperator<DataStream<FixInput>> inputTap,
                                                              UnaryOperator<DataStream<MatchRow>> tap,
                                                              java.util.function.Consumer<FleetJob.Streams> more)
            throws Exception {
        Configuration conf = new Configuration();
        conf.set(RestartStrategyOptions.RESTART_STRATEGY, "fixed-delay");
        conf.set(RestartStrategyOptions.RESTART_STRATEGY_FIXED_DELAY_ATTEMPTS, 2);
        conf.set(RestartStrategyOptions.RESTART_STRATEGY_FIXED_DELAY_DELAY, java.time.Duration.ofMillis(50));
        StreamExecutionEnvironment env = StreamExecutionEnvironment.getExecutionEnvironment(conf);
        FleetJob.Streams s = FleetJob.build(env, o, inputTap, tap);
        more.accept(s);
        return env.execute("fleet test");
    }

    /** The committed rows of a run's matches, per vehicle in trip and index order (part files in progress left out). */
    static Map<String, List<String>> committedRows(Path out) throws IOException {
        Map<String, List<String>> rows = new TreeMap<>();
        for (String l : committedLines(out.resolve("matches"), true)) {
            rows.computeIfAbsent(l.substring(0, l.indexOf(',')), k -> new ArrayList<>()).add(l);
        }
        for (List<String> r : rows.values()) {
            r.sort(Comparator.comparingInt(FleetRuns::trip).thenComparingInt(FleetRuns::index));
        }
        return rows;
    }

    /** The lines of the committed (visible) part files of a folder, headers left out when asked. */
    static List<String> committedLines(Path folder, boolean header) throws IOException {
        List<String> out = new ArrayList<>();
        if (!Files.isDirectory(folder)) {
            return out;
        }
        try (Stream<Path> files = Files.walk(folder)) {
            for (Path f : files.filter(Files::isRegularFile)
                    .filter(f -> !f.getFileName().toString().startsWith(".")).sorted().toList()) {
                List<String> lines = Files.readAllLines(f, StandardCharsets.UTF_8);
                out.addAll(header ? lines.subList(Math.min(1, lines.size()), lines.size()) : lines);
            }
        }
        return out;
    }

    /** The trip number of a row, its last column. */
    static int trip(String row) {
        return Integer.parseInt(row.substring(row.lastIndexOf(',') + 1));
    }

    private static int index(String row) {
        String[] f = row.split(",", 3);
        return Integer.parseInt(f[1]);
    }
}
