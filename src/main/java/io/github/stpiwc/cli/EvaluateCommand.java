package io.github.stpiwc.cli;

import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.api.MatchPlan;
import io.github.stpiwc.api.TripBatch;
import io.github.stpiwc.api.Dataset;
import io.github.stpiwc.eval.DatasetReport;
import io.github.stpiwc.eval.Evaluator;
import io.github.stpiwc.eval.GroundTruth;
import io.github.stpiwc.eval.PeerMatches;
import io.github.stpiwc.eval.ReportFormats;
import io.github.stpiwc.eval.TrackReport;
import io.github.stpiwc.eval.VariantScore;
import io.github.stpiwc.gpx.AtomicFile;
import io.github.stpiwc.matching.MatchResult;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.osm.LoadOptions;
import io.github.stpiwc.report.Evaluation;
import io.github.stpiwc.report.ReportInput;
import io.github.stpiwc.trajectory.Trajectory;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.EnumMap;
import java.util.EnumSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.Callable;
import me.tongfei.progressbar.ProgressBar;
import me.tongfei.progressbar.ProgressBarBuilder;
import me.tongfei.progressbar.ProgressBarStyle;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Spec;

/** {@code evaluate}: the thesis's validation tables, computed against the true route. */
@Command(name = "evaluate", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Score each variant, and the nearest-segment reference, against the true route "
                + "(2 on the route, 1 right direction, -1 wrong; points over 50 m from the route are not judged).",
            "One trip (--osm, --trip, --truth) or a folder of track folders in the Kubicka layout (--dataset)."})
final class EvaluateCommand implements Callable<Integer> {

    static final class Single {
        @Option(names = "--osm", required = true, paramLabel = "FILE", description = "Road map: OSM XML (.osm, .osm.gz) or OSM PBF (.osm.pbf).")
        Path osm;

        @Option(names = "--trip", required = true, paramLabel = "FILE", description = "The trip (CSV or GPX).")
        Path trip;

        @Option(names = "--truth", required = true, paramLabel = "ROUTE.csv",
                description = "The true route: seq,arc_index,way_id,from_node_id,to_node_id,direction.")
        Path truth;
    }

    static final class DatasetOptions {
        @Option(names = "--dataset", required = true, paramLabel = "DIR",
                description = "Folder of track folders, each with map.osm, track.csv and ground_truth_route.csv.")
        Path dir;

        @Option(names = "--tracks", split = ",", paramLabel = "NAME",
                description = "Only these track folders (comma-separated; default: all).")
        List<String> tracks;

        @Option(names = "--exclude", split = ",", paramLabel = "NAME",
                description = "Leave out these track folders (comma-separated).")
        List<String> exclude;
    }

    static final class Source {
        @ArgGroup(exclusive = false)
        Single single;

        @ArgGroup(exclusive = false)
        DatasetOptions dataset;
    }

    @Spec
    CommandSpec spec;

    @ArgGroup(exclusive = true, multiplicity = "1")
    Source source;

    @Option(names = "--no-nearest", description = "Leave out the nearest-segment reference row.")
    boolean noNearest;

    @Option(names = "--json", paramLabel = "FILE", description = "Also write the report as JSON.")
    Path json;

    @Option(names = "--per-point", paramLabel = "FILE", description = "Also write every judged point with its score (CSV).")
    Path perPoint;

    @Option(names = "--html", paramLabel = "FILE",
            description = "Also write a self-contained HTML report of the trip: the evaluation table, the roads, the "
                    + "true route, the GPS points and one layer per variant, points coloured by score. "
                    + "One trip only (--osm, --trip, --truth), not with --dataset.")
    Path html;

    @Option(names = "--peer", paramLabel = "NAME=FOLDER",
            description = {"Also score another matcher's answers as a row named NAME, on the same judged points by "
                    + "the same rule (repeatable). FOLDER holds, per track, <track>.csv or <track>/matches.csv in the "
                    + "columns of matches.csv (index and way_id; segment_index, or source_node and target_node, where "
                    + "a way has several segments); a point without a row, or with an empty way_id, is unmatched. With one "
                    + "trip, FOLDER may be that table. Its route mismatch and times are not known."})
    Map<String, Path> peers = new LinkedHashMap<>();

    @Mixin
    MatchingOptions matching;

    @Override
    public Integer call() throws IOException {
        PrintWriter out = spec.commandLine().getOut();
        if (html != null && source.single == null) {
            throw new ParameterException(spec.commandLine(),
                    "--html draws one trip: use it with --osm, --trip and --truth, not with --dataset");
        }
        MatchOptions options = matching.matchOptions(); // refused before anything is read
        LoadOptions budgets = matching.loadOptions();
        var tripOptions = matching.tripOptions();
        Map<String, Path> outputs = new LinkedHashMap<>();
        outputs.put("--html", html);
        outputs.put("--json", json);
        outputs.put("--per-point", perPoint);
        OutputPaths.refuseInputs(spec.commandLine(), outputs, inputs());
        for (Path file : new Path[] {html, json, perPoint}) {
            if (file != null) {
                AtomicFile.checkWritable(file); // before the run: not after minutes of matching
            }
        }
        Evaluator evaluator = new Evaluator(options);
        Set<Strategy> strategies = matching.variantSet();
        Set<Strategy> scored = EnumSet.noneOf(Strategy.class);
        scored.addAll(strategies);
        if (!noNearest) {
            scored.add(Strategy.NEAREST);
        }
        List<Dataset.Track> tracks = source.single != null
                ? List.of(new Dataset.Track(source.single.trip.getFileName().toString(), source.single.osm,
                        source.single.trip, source.single.truth))
                : Dataset.tracks(source.dataset.dir, source.dataset.tracks, source.dataset.exclude);
        Map<String, Map<String, Path>> peerTables = peerTables(tracks); // before the run: a missing table fails now
        MatchPlan plan = MatchPlan.ofDataset(tracks, file -> List.of(MapMatching.readTrip(file, tripOptions)), scored,
                MatchPlan.Coverage.EVERY_STRATEGY, t -> { });
        if (plan.firstRefusal() != null) {
            throw plan.firstRefusal();
        }
        List<TrackReport> reports = new ArrayList<>();
        try (ProgressBar bar = progressBar(plan.matchedTrips())) {
            // one thread: the per-point times of the tables are those of a matcher alone on its core
            TripBatch.run(plan, matching.roadProfile(), budgets, options, 1, done -> {
                Dataset.Track t = done.trip().track();
                Trajectory trip = done.trip().trajectory();
                GroundTruth truth = GroundTruth.read(t.truth());
                List<PeerMatches> peerRows = new ArrayList<>();
                for (Map.Entry<String, Map<String, Path>> p : peerTables.entrySet()) {
                    peerRows.add(PeerMatches.read(p.getKey(), p.getValue().get(t.name()), null, done.network(), trip));
                }
                TrackReport trackReport = evaluator.evaluate(t.name(), done.network(), trip, truth, done.results(),
                        peerRows);
                reports.add(trackReport);
                if (html != null) {
                    Map<Strategy, MatchResult> drawn = new EnumMap<>(done.results());
                    drawn.keySet().retainAll(strategies);
                    MatchCommand.writeHtml(out, html, new ReportInput(t.name(), done.network(), trip, drawn,
                            new Evaluation(truth, trackReport)));
                }
                if (bar != null) {
                    bar.step();
                    bar.setExtraMessage(t.name());
                }
            });
        }
        DatasetReport report = new DatasetReport(reports);
        if (reports.size() > 1) {
            for (TrackReport t : reports) {
                out.printf(Locale.ROOT, "Track %s (%d judged points):%n", t.track(),
                        t.scores().values().iterator().next().judged());
                out.print(ReportFormats.table(t.scores(), null));
                out.println();
            }
            out.println("Goodness % (share of judged points on the true route) per track:");
            out.println(ReportFormats.perTrackTable(report));
        }
        Map<String, Double> medians = new LinkedHashMap<>();
        for (String m : report.matchers()) {
            medians.put(m, report.medianGoodnessPct(m));
        }
        int judged = report.pooled().values().stream().mapToInt(VariantScore::judged).max().orElse(0);
        out.printf(Locale.ROOT, "%s (%d tracks, %d judged points):%n", reports.size() > 1 ? "Pooled" : "Track "
                + reports.get(0).track(), reports.size(), judged);
        out.print(ReportFormats.table(report.pooled(), reports.size() > 1 ? medians : null));
        for (Map.Entry<String, VariantScore> e : report.pooled().entrySet()) {
            if (e.getValue().trueRouteM() > 0) {
                out.printf(Locale.ROOT, "%s route mismatch (Newson and Krumm): %.2f %% pooled, %.2f %% median over "
                                + "tracks; %.1f of %.1f km of true route%n", e.getKey(), e.getValue().routeMismatchPct(),
                        report.medianRouteMismatchPct(e.getKey()), e.getValue().routeErrorM() / 1000,
                        e.getValue().trueRouteM() / 1000);
            }
        }
        if (json != null) {
            AtomicFile.write(json, p -> ReportFormats.writeJson(p, report));
        }
        if (perPoint != null) {
            AtomicFile.write(perPoint, p -> ReportFormats.writePerPoint(p, report));
        }
        return ExitCodes.OK;
    }

    /**
     * The files and folders evaluate reads, by flag: an output must be none of them (nor a track's file
     * of a dataset, which lies in its folder).
     */
    private Map<String, Path> inputs() {
        Map<String, Path> in = new LinkedHashMap<>();
        if (source.single != null) {
            in.put("--osm", source.single.osm);
            in.put("--trip", source.single.trip);
            in.put("--truth", source.single.truth);
        } else {
            in.put("--dataset", source.dataset.dir);
        }
        peers.forEach((name, folder) -> in.put("--peer " + name, folder));
        return in;
    }

    /** Per peer, the table of each track; a usage error when a track has none or a name is taken. */
    private Map<String, Map<String, Path>> peerTables(List<Dataset.Track> tracks) {
        Map<String, Map<String, Path>> out = new LinkedHashMap<>();
        for (Map.Entry<String, Path> p : peers.entrySet()) {
            String name = p.getKey();
            if (name.isBlank() || name.equalsIgnoreCase(Strategy.NEAREST.code())
                    || Strategy.all().stream().anyMatch(s -> s.code().equalsIgnoreCase(name))) {
                throw new ParameterException(spec.commandLine(), "--peer " + name + "=...: the name of a row "
                        + "evaluate already prints; name the peer otherwise");
            }
            Map<String, Path> byTrack = new LinkedHashMap<>();
            for (Dataset.Track t : tracks) {
                Path table = tracks.size() == 1 && Files.isRegularFile(p.getValue()) ? p.getValue()
                        : PeerMatches.find(p.getValue(), t.name());
                if (table == null) {
                    throw new ParameterException(spec.commandLine(), "--peer " + name + ": no " + t.name() + ".csv nor "
                            + t.name() + "/matches.csv in " + p.getValue());
                }
                byTrack.put(t.name(), table);
            }
            out.put(name, byTrack);
        }
        return out;
    }

    private ProgressBar progressBar(int total) {
        if (System.console() == null || total < 2) {
            return null;
        }
        return new ProgressBarBuilder().setTaskName("tracks").setInitialMax(total)
                .setStyle(ProgressBarStyle.ASCII).setUpdateIntervalMillis(250).build();
    }
}
