package io.github.stpiwc.cli;

import io.github.stpiwc.InputException;
import io.github.stpiwc.api.MapCoverage;
import io.github.stpiwc.api.MatchPlan;
import io.github.stpiwc.api.TripBatch;
import io.github.stpiwc.api.TripTooShortException;
import io.github.stpiwc.api.Dataset;
import io.github.stpiwc.flags.OptionRanges;
import io.github.stpiwc.gpx.AtomicFile;
import io.github.stpiwc.gpx.MatchesCsv;
import io.github.stpiwc.gpx.OutputDirectory;
import io.github.stpiwc.gpx.OutputException;
import io.github.stpiwc.matching.MatchResult;
import io.github.stpiwc.matching.Route;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.network.TurnRestrictions;
import io.github.stpiwc.report.HtmlReport;
import io.github.stpiwc.report.ReportInput;
import io.github.stpiwc.trajectory.Trajectory;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.LocalDateTime;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.Callable;
import me.tongfei.progressbar.ProgressBar;
import me.tongfei.progressbar.ProgressBarBuilder;
import me.tongfei.progressbar.ProgressBarStyle;
import org.locationtech.jts.geom.Envelope;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.ParseResult;
import picocli.CommandLine.Spec;

/** {@code match}: matches one trip on one map and writes the GPX files and matches.csv. */
@Command(name = "match", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Match a GPS trip onto the roads of an OSM extract with the STP-IWC variants.",
            "Writes, all or nothing, one folder per run, OUT/yyyy_MM_dd_HH_mm_ss/ (OUT/latest links to the latest): "
                + "one GPX file per matched point and variant (yyyy_MM_dd_HH_mm_ss_XX_candidates_number_N.gpx), "
                + "matches.csv (every point, with its snapped position), and the route: route.csv, route.geojson "
                + "and XX_route.gpx for TP, XX_snapped.gpx for the variants without a path. One summary line per "
                + "variant. Exit code 6 when no point matched.",
            "With neither --osm nor --trip it runs on the sample bundled in data/; give both or neither."})
final class MatchCommand implements Callable<Integer> {

    static final Path SAMPLE_OSM = Path.of("data", "kubicka", "00000051", "map.osm");
    static final Path SAMPLE_TRIP = Path.of("data", "thesis-format", "00000051_matlab_it.csv");

    @Spec
    CommandSpec spec;

    @Option(names = "--osm", paramLabel = "FILE",
            description = "Road map: OSM XML (.osm, .osm.gz) or OSM PBF (.osm.pbf) (default: ${DEFAULT-VALUE}).")
    Path osm = SAMPLE_OSM;

    @Option(names = "--trip", paramLabel = "FILE|DIR|-",
            description = "The trips: a MATLAB Mobile CSV export, a plain CSV (latitude, longitude[, timestamp]"
                    + "[, speed][, trip column]) or a GPX track; a folder (every .csv and .gpx in it); or - for "
                    + "standard input. A column named track_id, trip_id, trip, vehicle_id or id (or --trip-column) "
                    + "splits a file into trips (default: ${DEFAULT-VALUE}).")
    Path trip = SAMPLE_TRIP;

    @Option(names = "--dataset", paramLabel = "DIR",
            description = "Instead of --osm and --trip: a folder of track folders, each with map.osm and track.csv "
                    + "(the Kubicka layout, as evaluate --dataset reads it); tracks that share a map file load it "
                    + "once, and each track gets its own folder in the run.")
    Path dataset;

    /** The most trips matched at once. */
    static final int MAX_THREADS = 1024;

    @Option(names = "--threads", paramLabel = "N",
            description = "Trips matched at once, 1 to " + MAX_THREADS + " (default: the machine's cores, "
                    + "${DEFAULT-VALUE}).")
    int threads = Math.min(Runtime.getRuntime().availableProcessors(), MAX_THREADS);

    @Option(names = "--skip-bad-trips",
            description = "With --trip DIR or --dataset: skip a trip file that cannot be read (named on stderr, "
                    + "with why), match the others and write their outputs, then exit 3, listing the files skipped; "
                    + "without it such a file stops the run before any matching.")
    boolean skipBadTrips;

    @Option(names = "--out", paramLabel = "DIR", defaultValue = "gpx-out",
            description = "Output folder, created if missing (default: ${DEFAULT-VALUE}).")
    Path out;

    @Option(names = "--no-gpx", description = "Write only matches.csv, no per-candidate GPX files.")
    boolean noGpx;

    @Option(names = "--html", paramLabel = "FILE",
            description = "Also write a self-contained HTML report: the roads around the trip, the GPS points and "
                    + "one layer per variant, viewable offline in a browser.")
    Path html;

    @Mixin
    MatchingOptions matching;

    @Override
    public Integer call() throws IOException {
        PrintWriter stdout = spec.commandLine().getOut();
        PrintWriter stderr = spec.commandLine().getErr();
        ParseResult given = spec.commandLine().getParseResult();
        if (dataset != null && (given.hasMatchedOption("--osm") || given.hasMatchedOption("--trip"))) {
            throw new ParameterException(spec.commandLine(), "--dataset brings its maps and trips: give it without "
                    + "--osm and --trip");
        }
        if (given.hasMatchedOption("--osm") != given.hasMatchedOption("--trip")) {
            throw new ParameterException(spec.commandLine(), "give both --osm and --trip, or neither to match the "
                    + "bundled sample (" + SAMPLE_OSM + ", " + SAMPLE_TRIP + ")");
        }
        OptionRanges.require(spec.commandLine(), "--threads", threads, 1, MAX_THREADS);
        var options = matching.matchOptions();
        var variants = matching.variantSet();
        var tripOptions = matching.tripOptions();
        var profile = matching.roadProfile();
        var budgets = matching.loadOptions(); // refused before anything is read, as the other options
        if (html != null) {
            OutputPaths.refuseInputs(spec.commandLine(), Map.of("--html", html), inputs());
            AtomicFile.checkWritable(html); // before the run, like --out: not after minutes of matching
        }
        try (OutputDirectory dir = OutputDirectory.open(out, LocalDateTime.now())) {
            TripFiles read = new TripFiles(trip, dataset, skipBadTrips, tripOptions, stderr);
            MatchPlan plan = plan(variants, read, stderr);
            int tripCount = plan.matchedTrips();
            boolean many = tripCount > 1 || dataset != null;
            if (html != null && many) {
                throw new ParameterException(spec.commandLine(), "--html draws one trip; this run has " + tripCount);
            }
            MatchRun run = new MatchRun(dir, plan, many, noGpx, profile, stderr); // the trips' folders, made now
            try (MatchesCsv.TableWriter table = MatchesCsv.open(dir.stage("matches.csv"));
                 ProgressBar bar = progressBar(tripCount)) {
                TripBatch.run(plan, profile, budgets, options, threads, done -> {
                    run.write(done, table);
                    step(bar);
                });
            }
            List<String> written = run.written;
            written.add(0, "matches.csv");
            if (many) {
                written.add("one folder per trip with its route files");
            }
            dir.commit();
            run.print(stdout);
            Path latest = dir.latest();
            say(stdout, String.format(Locale.ROOT, "wrote %s%s to %s%s", run.files > 0 ? run.files + " GPX files, "
                    : "", String.join(", ", written), dir.runFolder(), latest == null ? ""
                    : latest.getFileName().toString().equals(OutputDirectory.LATEST)
                    ? " (the latest run is also " + latest + ")" : " (" + latest + " names it as the latest run)"));
            if (!run.anyMatched) {
                warnNoMatch(stderr, many ? null : run.single.trip().trajectory(), many ? null : run.single.network());
            }
            if (html != null) {
                writeHtml(stdout, html, new ReportInput(trip.getFileName().toString(), run.single.network(),
                        run.single.trip().trajectory(), run.single.results(), null));
            }
            if (read.tellSkipped(stderr)) {
                return ExitCodes.BAD_INPUT;
            }
            return run.anyMatched ? ExitCodes.OK : ExitCodes.NO_MATCH;
        } catch (IOException e) {
            throw new OutputException(out + ": cannot write (" + e.getMessage() + ")");
        }
    }

    /** What the map's turn restrictions came to, for the map line; empty when it has none. */
    static String turns(TurnRestrictions t) {
        if (t.applied() + t.unresolved() + t.notApplied() == 0) {
            return "";
        }
        return String.format(Locale.ROOT, "; %d turn restrictions for cars applied (%d turns forbidden), %d whose "
                + "roads are not in the map, %d via a way or incomplete, not applied", t.applied(), t.forbiddenTurns(),
                t.unresolved(), t.notApplied());
    }

    /** The files the run reads, by flag: an output must be none of them. */
    private Map<String, Path> inputs() {
        Map<String, Path> in = new LinkedHashMap<>();
        in.put("--osm", osm);
        in.put("--trip", trip);
        in.put("--dataset", dataset);
        return in;
    }

    /**
     * The plan of the run: the trips of {@code --trip} on {@code --osm}, or the tracks of a
     * Kubička-layout folder (tracks whose map is the same file, as subsampled copies link it, share
     * one load; a track's trips are named after the track). Each trip is matched with the strategies
     * that can match it; the others are skipped for it, said in one line each, and a trip too short
     * for the strategies asked is skipped whole.
     *
     * @throws TripTooShortException when no trip is left to match
     */
    private MatchPlan plan(Set<Strategy> asked, TripFiles read, PrintWriter stderr) {
        MatchPlan plan;
        if (dataset != null) {
            plan = MatchPlan.ofDataset(Dataset.tracks(dataset, null, null, false), read::ofTrack, asked,
                    MatchPlan.Coverage.THOSE_THAT_CAN, t -> tell(t, stderr, true));
        } else {
            plan = MatchPlan.ofTrips(osm, read.trips(), asked, MatchPlan.Coverage.THOSE_THAT_CAN,
                    t -> tell(t, stderr, false));
        }
        read.refuseWhenNoneRead();
        stderr.flush();
        if (plan.maps().isEmpty()) {
            TripTooShortException refusal = plan.firstRefusal();
            throw dataset != null ? new TripTooShortException(dataset + ": no trip to match")
                    : refusal != null ? refusal : new TripTooShortException(trip + ": no trip to match");
        }
        return plan;
    }

    /** Says on stderr a trip's reading warnings and why it, or a strategy for it, is skipped. */
    private static void tell(MatchPlan.Trip t, PrintWriter stderr, boolean inDataset) {
        Trajectory read = t.trajectory();
        for (String w : read.warnings()) {
            say(stderr, String.format(Locale.ROOT, "stp-iwc: warning: %s%s: %s", read.source(),
                    t.sourceTrips() > 1 ? " (trip " + read.name() + ")" : "", w));
        }
        if (t.tooShort() != null) {
            if (t.sourceTrips() > 1 || inDataset) {
                say(stderr, String.format(Locale.ROOT, "stp-iwc: warning: trip %s skipped: %s", read.name(),
                        t.tooShort().getMessage()));
            }
            return;
        }
        for (Map.Entry<Strategy, String> skip : t.skipped().entrySet()) {
            say(stderr, String.format(Locale.ROOT, "stp-iwc: %s skipped for trip %s: %s", skip.getKey(), read.name(),
                    skip.getValue()));
        }
    }

    /** Prints a line of output, a file's or trip's name in it printable: a newline or NUL in one is escaped. */
    static void say(PrintWriter w, String line) {
        w.println(InputException.printable(line));
    }

    private static void step(ProgressBar bar) {
        if (bar != null) {
            synchronized (bar) {
                bar.step();
            }
        }
    }

    private static ProgressBar progressBar(int total) {
        if (System.console() == null || total < 2) {
            return null;
        }
        return new ProgressBarBuilder().setTaskName("trips").setInitialMax(total)
                .setStyle(ProgressBarStyle.ASCII).setUpdateIntervalMillis(250).build();
    }

    /**
     * Says on stderr that no strategy matched a single point, and when the trip lies wholly outside
     * the map's roads, both extents: the map is then most likely not the trip's.
     */
    private void warnNoMatch(PrintWriter err, Trajectory t, RoadNetwork network) {
        if (t == null) {
            say(err, String.format(Locale.ROOT, "stp-iwc: warning: no point of any trip matched a road (exit code %d)",
                    ExitCodes.NO_MATCH));
            err.flush();
            return;
        }
        Envelope tripBox = t.extent();
        Envelope roadBox = network.extent();
        if (!tripBox.intersects(roadBox)) {
            say(err, String.format(Locale.ROOT, "stp-iwc: warning: no point matched: trip %s (lat %.4f..%.4f, lon "
                            + "%.4f..%.4f) lies outside the roads of map %s (lat %.4f..%.4f, lon %.4f..%.4f): %s",
                    trip, tripBox.getMinY(), tripBox.getMaxY(), tripBox.getMinX(), tripBox.getMaxX(), osm,
                    roadBox.getMinY(), roadBox.getMaxY(), roadBox.getMinX(), roadBox.getMaxX(),
                    MapCoverage.of(t, network).fitsSwapped() ? "the trip fits the map with latitude and longitude "
                            + "swapped (--lat-column/--lon-column)" : "is it this trip's map?"));
        } else {
            say(err, String.format(Locale.ROOT, "stp-iwc: warning: no point of trip %s matched a road of map %s (exit "
                    + "code %d)", trip, osm, ExitCodes.NO_MATCH));
        }
        err.flush();
    }

    /** Writes an HTML report and says where, how large and how long it took. */
    static void writeHtml(PrintWriter stdout, Path file, ReportInput input) {
        long start = System.nanoTime();
        new HtmlReport().write(file, input);
        long nanos = System.nanoTime() - start;
        long bytes;
        try {
            bytes = Files.size(file);
        } catch (IOException e) {
            bytes = -1;
        }
        stdout.printf(Locale.ROOT, "wrote the HTML report %s (%.1f MB in %.0f ms)%n", file, bytes / 1e6, nanos / 1e6);
    }

    /**
     * One line per variant: points asked, matched, unmatched (and why), TP's restarts and route,
     * matching time.
     */
    static String summaryLine(MatchResult r, RoadNetwork network) {
        int asked = r.points().size();
        int matched = r.matched();
        StringBuilder sb = new StringBuilder(String.format(Locale.ROOT, "%-4s %d points, %d matched, %d unmatched",
                r.strategy().code() + ":", asked, matched, asked - matched));
        if (asked > matched) {
            sb.append(String.format(Locale.ROOT, " (%d no candidate, %d time not increasing)", r.noCandidate(),
                    r.timeNotIncreasing()));
        }
        if (r.strategy().followsPath()) {
            int backwards = r.matchedWithTimeNotIncreasing();
            if (backwards > 0) {
                sb.append(String.format(Locale.ROOT, ", %d matched with time not increasing", backwards));
            }
            sb.append(String.format(Locale.ROOT, ", %d restart%s", r.restarts(), r.restarts() == 1 ? "" : "s"));
            Route route = r.route();
            sb.append(String.format(Locale.ROOT, ", route %.2f km in %d part%s", route.lengthM(network) / 1000,
                    route.parts().size(), route.parts().size() == 1 ? "" : "s"));
        }
        sb.append(String.format(Locale.ROOT, ", %.1f ms", r.totalNanos() / 1e6));
        return sb.toString();
    }
}
