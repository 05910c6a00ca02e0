package io.github.stpiwc.cli;

import com.fasterxml.jackson.core.JsonEncoding;
import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.api.MatchPlan;
import io.github.stpiwc.bench.MatchBenchmark;
import io.github.stpiwc.flags.OptionRanges;
import io.github.stpiwc.gpx.AtomicFile;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.trajectory.Trajectory;
import java.io.IOException;
import java.io.PrintWriter;
import java.lang.management.GarbageCollectorMXBean;
import java.lang.management.ManagementFactory;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code bench}: load and matching speed on a map and a trip. */
@Command(name = "bench", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Measure loading (of OSM XML against a bare SAX pass over the same file) and, per variant, "
                + "matching throughput and per-point latency after warm-up, with the spatial index and with the thesis's "
                + "full scan, and the size of a trip's online state as a streaming engine checkpoints it (Java "
                + "serialization). Single-threaded: figures are for one core."})
final class BenchCommand implements Callable<Integer> {

    /** The most loads of the map, passes over the trip, full-scan points and matchers held that bench makes. */
    static final int MAX_LOAD_RUNS = 1_000;
    static final int MAX_PASSES = 100_000;
    static final int MAX_FULL_SCAN_POINTS = 10_000_000;
    static final int MAX_MATCHERS_HELD = 100_000;

    @Spec
    CommandSpec spec;

    @Option(names = "--osm", required = true, paramLabel = "FILE",
            description = "Road map: OSM XML (.osm, .osm.gz) or OSM PBF (.osm.pbf).")
    Path osm;

    @Option(names = "--trip", required = true, paramLabel = "FILE", description = "The trip (CSV or GPX).")
    Path trip;

    @Option(names = "--json", paramLabel = "FILE", description = "Also write the figures as JSON.")
    Path json;

    @Option(names = "--load-runs", paramLabel = "N", defaultValue = "5",
            description = "Times the map is loaded, each right after a bare SAX pass (none for PBF); the best of each is reported, "
                    + "and the median ratio of the pairs (default: ${DEFAULT-VALUE}).")
    int loadRuns;

    @Option(names = "--warmup", paramLabel = "N", defaultValue = "5",
            description = "Unmeasured passes over the trip per variant, all made before any variant is measured "
                    + "(default: ${DEFAULT-VALUE}).")
    int warmup;

    @Option(names = "--passes", paramLabel = "N", defaultValue = "10",
            description = "Measured passes over the trip per variant (default: ${DEFAULT-VALUE}).")
    int passes;

    @Option(names = "--full-scan-points", paramLabel = "N", defaultValue = "300",
            description = "Points matched with the full scan per variant (default: ${DEFAULT-VALUE}).")
    int fullScanPoints;

    @Option(names = "--matcher-heap", paramLabel = "N", defaultValue = "0",
            description = "Also measure the heap a matcher holds of its own, beside the network it shares: N "
                    + "matchers per variant, each fed the trip's first " + MatchBenchmark.HEAP_FIXES + " fixes, held "
                    + "together; the heap after a full GC, less the heap before them, over N [bytes] (default: "
                    + "${DEFAULT-VALUE}, not measured).")
    int matcherHeap;

    @Mixin
    MatchingOptions matching;

    @Override
    public Integer call() throws IOException {
        OptionRanges.require(spec.commandLine(), "--load-runs", loadRuns, 1, MAX_LOAD_RUNS);
        OptionRanges.require(spec.commandLine(), "--warmup", warmup, 0, MAX_PASSES);
        OptionRanges.require(spec.commandLine(), "--passes", passes, 1, MAX_PASSES);
        OptionRanges.require(spec.commandLine(), "--full-scan-points", fullScanPoints, 3, MAX_FULL_SCAN_POINTS);
        OptionRanges.require(spec.commandLine(), "--matcher-heap", matcherHeap, 0, MAX_MATCHERS_HELD);
        var options = matching.matchOptions(); // refused before anything is read, as the options above
        var budgets = matching.loadOptions();
        var tripOptions = matching.tripOptions();
        if (json != null) {
            OutputPaths.refuseInputs(spec.commandLine(), Map.of("--json", json), inputs());
        }
        Trajectory t = MapMatching.readTrip(trip, tripOptions);
        MatchPlan plan = MatchPlan.ofTrips(osm, List.of(t), matching.variantSet(), MatchPlan.Coverage.EVERY_STRATEGY,
                p -> { });
        if (plan.firstRefusal() != null) {
            throw plan.firstRefusal();
        }
        if (!Files.isRegularFile(osm)) {
            throw new io.github.stpiwc.InputException(osm, 0, 0, "no such file");
        }
        MatchBenchmark.Figures f = MatchBenchmark.run(osm, matching.roadProfile(), budgets, t, options,
                new ArrayList<>(plan.trips().get(0).strategies()),
                new MatchBenchmark.Settings(loadRuns, warmup, passes, fullScanPoints, matcherHeap));
        PrintWriter out = spec.commandLine().getOut();
        out.printf(Locale.ROOT, "map %s: %.1f MB, %d segments; trip %s: %d points; Java %s, GC %s%n", osm,
                f.mapBytes() / 1e6, f.segments(), trip, f.points(), Runtime.version(), collectors());
        if (f.pbf()) {
            out.printf(Locale.ROOT, "load: %.3f s, %.1f MB/s, best of %d (PBF: no bare SAX pass to compare with); "
                    + "heap after load %.1f MB%n", f.loadS(), f.loadMbPerS(), loadRuns, f.heapAfterLoadMb());
        } else {
            out.printf(Locale.ROOT, "load: %.3f s, %.1f MB/s; bare SAX pass %.3f s (load / SAX = %.2f, median of %d "
                    + "paired runs %.2f); heap after load %.1f MB%n", f.loadS(), f.loadMbPerS(), f.saxOnlyS(),
                    f.loadS() / f.saxOnlyS(), loadRuns, f.pairedRatio(), f.heapAfterLoadMb());
        }
        out.println("| variant | points/s | p50 us | p99 us | full-scan points/s | index / full scan "
                + "| state bytes, mean | max |");
        out.println("|---|---|---|---|---|---|---|---|");
        for (Map.Entry<Strategy, MatchBenchmark.VariantFigures> e : f.variants().entrySet()) {
            MatchBenchmark.VariantFigures v = e.getValue();
            out.printf(Locale.ROOT, "| %s | %.0f | %.2f | %.2f | %.0f | %.0fx | %.0f | %d |%n", e.getKey().code(),
                    v.pointsPerS(), v.p50Us(), v.p99Us(), v.fullScanPointsPerS(), v.pointsPerS() / v.fullScanPointsPerS(),
                    v.stateMeanBytes(), v.stateMaxBytes());
        }
        if (matcherHeap > 0) {
            for (Map.Entry<Strategy, MatchBenchmark.VariantFigures> e : f.variants().entrySet()) {
                out.printf(Locale.ROOT, "%s: a matcher's own heap %.0f bytes (mean of %d matchers fed %d fixes each, "
                                + "beside the network's %d segments)%n", e.getKey().code(), e.getValue().ownHeapBytes(),
                        matcherHeap, Math.min(MatchBenchmark.HEAP_FIXES, f.points()), f.segments());
            }
        }
        if (json != null) {
            AtomicFile.write(json, p -> writeJson(p, f));
        }
        return ExitCodes.OK;
    }

    /** The files bench reads, by flag. */
    private Map<String, Path> inputs() {
        Map<String, Path> in = new java.util.LinkedHashMap<>();
        in.put("--osm", osm);
        in.put("--trip", trip);
        return in;
    }

    /** The garbage collectors of this JVM, as it names them (G1 by default; Parallel with -XX:+UseParallelGC). */
    static String collectors() {
        StringBuilder sb = new StringBuilder();
        for (GarbageCollectorMXBean b : ManagementFactory.getGarbageCollectorMXBeans()) {
            sb.append(sb.length() == 0 ? "" : " + ").append(b.getName());
        }
        return sb.toString();
    }

    private static void writeJson(Path file, MatchBenchmark.Figures f) throws IOException {
        try (JsonGenerator g = new JsonFactory().createGenerator(Files.newOutputStream(file), JsonEncoding.UTF8)) {
            g.useDefaultPrettyPrinter();
            g.writeStartObject();
            g.writeStringField("gc", collectors());
            g.writeNumberField("map_bytes", f.mapBytes());
            g.writeNumberField("segments", f.segments());
            g.writeNumberField("points", f.points());
            g.writeNumberField("load_s", f.loadS());
            g.writeNumberField("load_mb_per_s", f.loadMbPerS());
            g.writeStringField("map_format", f.pbf() ? "pbf" : "xml");
            // null for PBF: there is no SAX pass to compare with
            if (f.pbf()) {
                g.writeNullField("sax_only_s");
                g.writeNullField("load_to_sax_paired_median");
            } else {
                g.writeNumberField("sax_only_s", f.saxOnlyS());
                g.writeNumberField("load_to_sax_paired_median", f.pairedRatio());
            }
            g.writeNumberField("heap_after_load_mb", f.heapAfterLoadMb());
            g.writeObjectFieldStart("variants");
            for (Map.Entry<Strategy, MatchBenchmark.VariantFigures> e : f.variants().entrySet()) {
                g.writeObjectFieldStart(e.getKey().code());
                g.writeNumberField("points_per_s", e.getValue().pointsPerS());
                g.writeNumberField("p50_us", e.getValue().p50Us());
                g.writeNumberField("p99_us", e.getValue().p99Us());
                g.writeNumberField("fullscan_points_per_s", e.getValue().fullScanPointsPerS());
                g.writeNumberField("state_mean_bytes", e.getValue().stateMeanBytes());
                g.writeNumberField("state_max_bytes", e.getValue().stateMaxBytes());
                if (!Double.isNaN(e.getValue().ownHeapBytes())) {
                    g.writeNumberField("own_heap_bytes", e.getValue().ownHeapBytes());
                }
                g.writeEndObject();
            }
            g.writeEndObject();
            g.writeEndObject();
        }
    }
}
