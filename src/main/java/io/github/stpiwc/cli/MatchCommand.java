package io.github.stpiwc.cli;

import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.gpx.GpxWriter;
import io.github.stpiwc.gpx.MatchesCsv;
import io.github.stpiwc.gpx.OutputDirectory;
import io.github.stpiwc.gpx.OutputException;
import io.github.stpiwc.matching.MatchResult;
import io.github.stpiwc.matching.MatchedPoint;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.osm.LoadedNetwork;
import io.github.stpiwc.osm.OsmLoadReport;
import io.github.stpiwc.report.HtmlReport;
import io.github.stpiwc.report.ReportInput;
import io.github.stpiwc.trajectory.Trajectory;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.LocalDateTime;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import org.locationtech.jts.geom.Envelope;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code match}: matches one trip on one map and writes the GPX files and matches.csv. */
@Command(name = "match", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Match a GPS trip onto the roads of an OSM extract with the STP-IWC variants.",
            "Writes one GPX file per matched point and variant (yyyy_MM_dd_HH_mm_ss_XX_candidates_number_N.gpx) "
                + "and the run's table yyyy_MM_dd_HH_mm_ss_matches.csv (also as matches.csv, the latest run's) into the "
                + "output folder, all or nothing, and one summary line per variant.",
            "With neither --osm nor --trip it runs on the sample bundled in data/."})
final class MatchCommand implements Callable<Integer> {

    static final Path SAMPLE_OSM = Path.of("data", "kubicka", "00000051", "map.osm");
    static final Path SAMPLE_TRIP = Path.of("data", "thesis-format", "00000051_matlab_it.csv");

    @Spec
    CommandSpec spec;

    @Option(names = "--osm", paramLabel = "FILE",
            description = "Road map: OSM XML (.osm, .osm.gz) or OSM PBF (.osm.pbf) (default: ${DEFAULT-VALUE}).")
    Path osm = SAMPLE_OSM;

    @Option(names = "--trip", paramLabel = "FILE",
            description = "The trip: MATLAB Mobile CSV export, plain CSV (timestamp, latitude, longitude[, speed]) "
                    + "or GPX track (default: ${DEFAULT-VALUE}).")
    Path trip = SAMPLE_TRIP;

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
        var options = matching.matchOptions();
        var variants = matching.variantSet();
        var tripOptions = matching.tripOptions();
        var profile = matching.roadProfile();
        try (OutputDirectory dir = OutputDirectory.open(out, LocalDateTime.now())) {
            Trajectory t = MapMatching.readTrip(trip, tripOptions);
            MapMatching.requireMatchable(t, variants);
            LoadedNetwork loaded = MapMatching.loadNetwork(osm, profile);
            RoadNetwork network = loaded.network();
            Map<Strategy, MatchResult> results = MapMatching.match(network, t, variants, options);
            int files = 0;
            if (!noGpx) {
                for (MatchResult r : results.values()) {
                    for (MatchedPoint p : r.points()) {
                        if (p.isMatched()) {
                            GpxWriter.write(dir.stage(GpxWriter.fileName(dir.stamp(), p)), p);
                            files++;
                        }
                    }
                }
            }
            // the run's own table, never replaced, and matches.csv, the table of the latest run
            Path runTable = dir.stage(dir.stamp() + "_matches.csv");
            MatchesCsv.write(runTable, results.values());
            Files.copy(runTable, dir.stage("matches.csv"));
            dir.commit();
            OsmLoadReport load = loaded.report();
            stdout.printf(Locale.ROOT, "map %s: %d road segments, %d nodes (profile %s; %d of %d ways kept, %d cut at "
                            + "missing nodes, %d without two known nodes)%n", osm, load.segments(), load.roadNodes(),
                    profile.cliName(), load.waysKept(), load.waysSeen(), load.waysCut(), load.waysWithoutNodes());
            stdout.printf(Locale.ROOT, "trip %s: %d points%s%n", trip, t.size(),
                    t.skippedRows() > 0 ? ", " + t.skippedRows() + " bad rows skipped" : "");
            for (MatchResult r : results.values()) {
                stdout.println(summaryLine(r));
            }
            stdout.printf(Locale.ROOT, "wrote %d GPX files, %s_matches.csv and matches.csv to %s (run %s)%n", files,
                    dir.stamp(), out, dir.stamp());
            warnIfNowhereNear(spec.commandLine().getErr(), results, t, network);
            if (html != null) {
                writeHtml(stdout, html, new ReportInput(trip.getFileName().toString(), network, t, results, null));
            }
            return ExitCodes.OK;
        } catch (IOException e) {
            throw new OutputException(out + ": cannot write (" + e.getMessage() + ")");
        }
    }

    /**
     * When no variant matched a single point and the trip lies wholly outside the map's roads, says
     * so on stderr: the run is not wrong, but the map is most likely not the trip's.
     */
    private void warnIfNowhereNear(PrintWriter err, Map<Strategy, MatchResult> results, Trajectory t,
                                   RoadNetwork network) {
        for (MatchResult r : results.values()) {
            if (r.matched() > 0) {
                return;
            }
        }
        Envelope tripBox = t.extent();
        Envelope roadBox = network.extent();
        if (!tripBox.intersects(roadBox)) {
            err.printf(Locale.ROOT, "stp-iwc: warning: no point matched: trip %s (lat %.4f..%.4f, lon %.4f..%.4f) lies "
                            + "outside the roads of map %s (lat %.4f..%.4f, lon %.4f..%.4f): is it this trip's map?%n",
                    trip, tripBox.getMinY(), tripBox.getMaxY(), tripBox.getMinX(), tripBox.getMaxX(), osm,
                    roadBox.getMinY(), roadBox.getMaxY(), roadBox.getMinX(), roadBox.getMaxX());
            err.flush();
        }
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

    /** One line per variant: points asked, matched, unmatched (and why), TP's restarts, matching time. */
    static String summaryLine(MatchResult r) {
        int asked = r.points().size();
        int matched = r.matched();
        StringBuilder sb = new StringBuilder(String.format(Locale.ROOT, "%-4s %d points, %d matched, %d unmatched",
                r.strategy().code() + ":", asked, matched, asked - matched));
        if (asked > matched) {
            sb.append(String.format(Locale.ROOT, " (%d no candidate, %d time not increasing)", r.noCandidate(),
                    r.timeNotIncreasing()));
        }
        if (r.strategy().followsPath()) {
            sb.append(String.format(Locale.ROOT, ", %d restart%s", r.restarts(), r.restarts() == 1 ? "" : "s"));
        }
        sb.append(String.format(Locale.ROOT, ", %.1f ms", r.totalNanos() / 1e6));
        return sb.toString();
    }
}
