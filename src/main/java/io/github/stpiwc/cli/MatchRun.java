package io.github.stpiwc.cli;

import io.github.stpiwc.InputException;
import io.github.stpiwc.api.MapCoverage;
import io.github.stpiwc.api.MatchPlan;
import io.github.stpiwc.api.TripBatch;
import io.github.stpiwc.gpx.MatchesCsv;
import io.github.stpiwc.gpx.OutputDirectory;
import io.github.stpiwc.gpx.RunFiles;
import io.github.stpiwc.gpx.TripFolders;
import io.github.stpiwc.matching.MatchResult;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.osm.LoadedNetwork;
import io.github.stpiwc.osm.OsmLoadReport;
import io.github.stpiwc.osm.RoadProfile;
import io.github.stpiwc.trajectory.Trajectory;
import java.io.IOException;
import java.io.PrintWriter;
import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * What a {@code match} run has written so far: each trip's files and rows as it comes, and the lines
 * of the report (the map line before its first trip, a trip line and a line per variant). A run of
 * several trips gives each its own folder, named ({@link TripFolders}) and made before any trip is
 * matched.
 */
final class MatchRun {

    private final OutputDirectory dir;
    private final boolean many;
    private final boolean noGpx;
    private final RoadProfile profile;
    private final PrintWriter err;
    /** The folder of each trip of a run of several, by identity (two trips may be equal records). */
    private final Map<MatchPlan.Trip, String> folders = new IdentityHashMap<>();
    final List<String> report = new ArrayList<>();
    final List<String> written = new ArrayList<>();
    int files;
    boolean anyMatched;
    private LoadedNetwork lastMap;
    /** The trip of a one-trip run, kept for its HTML report and its warning. */
    TripBatch.Done single;

    /**
     * Claims and makes the folder of every trip of a run of several.
     *
     * @throws io.github.stpiwc.gpx.OutputException when a folder cannot be made: before any matching
     */
    MatchRun(OutputDirectory dir, MatchPlan plan, boolean many, boolean noGpx, RoadProfile profile, PrintWriter err) {
        this.dir = dir;
        this.many = many;
        this.noGpx = noGpx;
        this.profile = profile;
        this.err = err;
        if (many) {
            TripFolders names = new TripFolders();
            for (MatchPlan.MapTrips m : plan.maps()) {
                for (MatchPlan.Trip t : m.trips()) {
                    String folder = names.claim(t.name());
                    dir.stageFolder(folder);
                    folders.put(t, folder);
                }
            }
        }
    }

    void write(TripBatch.Done j, MatchesCsv.TableWriter table) throws IOException {
        RoadNetwork network = j.network();
        if (j.map() != lastMap) {
            lastMap = j.map();
            OsmLoadReport load = j.map().report();
            report.add(String.format(Locale.ROOT, "map %s: %d road segments, %d nodes (profile %s; %d of %d ways "
                            + "kept, %d cut at missing nodes, %d without two known nodes%s)%s", j.trip().osm(),
                    load.segments(), load.roadNodes(), profile.cliName(), load.waysKept(),
                    load.waysSeen(), load.waysCut(), load.waysWithoutNodes(), load.dropped(),
                    MatchCommand.turns(network.turnRestrictions())));
        }
        MapCoverage coverage = MapCoverage.of(j.trip().trajectory(), network);
        String cover = coverage.warning();
        // a single trip's swap is said by the no-match warning, with both extents
        if (cover != null && (many || !coverage.fitsSwapped())) {
            MatchCommand.say(err, String.format(Locale.ROOT, "stp-iwc: warning: %s%s: %s",
                    j.trip().trajectory().source(), many ? " (trip " + j.trip().name() + ")" : "", cover));
        }
        String folder = many ? folders.get(j.trip()) : null;
        String prefix = many ? folder + "/" : "";
        if (!noGpx) {
            files += RunFiles.writeCandidates(dir, prefix, j.results());
        }
        for (String name : RunFiles.writeRoutes(dir, prefix, j.results(), network)) {
            if (!many) {
                written.add(name);
            }
        }
        table.trip(j.trip().name(), j.results().values());
        Trajectory t = j.trip().trajectory();
        report.add(String.format(Locale.ROOT, "trip %s%s: %d points%s%s (%s)", many ? t.name() + " of " : "",
                t.source(), t.size(), t.skippedRows() > 0 ? ", " + t.skippedRows() + " bad rows skipped" : "",
                many && !folder.equals(t.name()) ? ", in folder " + folder : "",
                t.readAs().isEmpty() ? "read as given" : t.readAs()));
        for (MatchResult r : j.results().values()) {
            report.add((many ? "  " : "") + MatchCommand.summaryLine(r, network));
            anyMatched |= r.matched() > 0;
        }
        single = many ? null : j;
    }

    /** The report's lines, each printable (a trip's name of a newline or NUL cannot forge a line). */
    void print(PrintWriter out) {
        for (String line : report) {
            out.println(InputException.printable(line));
        }
    }
}
