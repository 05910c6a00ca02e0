package io.github.stpiwc.cli;

import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.geo.Longitude;
import io.github.stpiwc.network.NetworkSummary;
import io.github.stpiwc.network.TurnRestrictions;
import io.github.stpiwc.osm.LoadedNetwork;
import io.github.stpiwc.osm.OsmLoadReport;
import io.github.stpiwc.osm.RoadProfile;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import org.locationtech.jts.geom.Envelope;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code network}: what a map holds, to trust it before matching on it. */
@Command(name = "network", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Load a map and print what it holds as roads: segments by highway class and how many are "
                + "oneway, the bounding box, and its connected components (the largest, and the islands of fewer than "
                + NetworkSummary.ISLAND_SEGMENTS + " segments a match cannot leave)."})
final class NetworkCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Option(names = "--osm", required = true, paramLabel = "FILE",
            description = "Road map: OSM XML (.osm, .osm.gz) or OSM PBF (.osm.pbf).")
    Path osm;

    @Option(names = "--profile", paramLabel = "car|all", defaultValue = "car",
            description = "Which OSM ways are roads: car (motor roads; default) or all (every highway, "
                    + "footways included: the thesis's behaviour).")
    RoadProfile profile;

    @Mixin
    MapBudgetOptions budgets;

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        LoadedNetwork loaded = MapMatching.loadNetwork(osm, profile, budgets.loadOptions());
        OsmLoadReport load = loaded.report();
        NetworkSummary s = NetworkSummary.of(loaded.network());
        out.printf(Locale.ROOT, "map %s, profile %s: %d segments, %d nodes (%d of %d ways kept, %d cut at a missing "
                        + "node%s)%n", osm, s.profile(), s.segments(), s.nodes(), load.waysKept(), load.waysSeen(),
                load.waysCut(), load.dropped());
        Envelope box = s.extent();
        if (!box.isNull()) {
            // west to east: across the antimeridian the east edge is the smaller
            out.printf(Locale.ROOT, "bounding box: longitude %.7f to %.7f, latitude %.7f to %.7f [deg]%n",
                    Longitude.normalize(box.getMinX()), Longitude.normalize(box.getMaxX()), box.getMinY(),
                    box.getMaxY());
        }
        out.printf(Locale.ROOT, "oneway segments: %d (%s)%n", s.onewaySegments(), percent(s.onewaySegments(),
                s.segments()));
        TurnRestrictions t = loaded.network().turnRestrictions();
        out.printf(Locale.ROOT, "turn restrictions for cars: %d applied (%d turns forbidden), %d whose roads are not in "
                + "the map, %d via a way or incomplete (not applied)%n", t.applied(), t.forbiddenTurns(), t.unresolved(),
                t.notApplied());
        out.printf(Locale.ROOT, "connected components: %d; the largest %d segments (%s), %d nodes; "
                        + "%d islands of fewer than %d segments (%d segments)%n", s.components(), s.largestSegments(),
                percent(s.largestSegments(), s.segments()), s.largestNodes(), s.islands(),
                NetworkSummary.ISLAND_SEGMENTS, s.islandSegments());
        out.println("| highway | segments | oneway |");
        out.println("|---|---|---|");
        for (Map.Entry<String, NetworkSummary.HighwayCount> e : s.byHighway().entrySet()) {
            out.printf(Locale.ROOT, "| %s | %d | %d |%n", e.getKey(), e.getValue().segments(), e.getValue().oneway());
        }
        return ExitCodes.OK;
    }

    private static String percent(int part, int whole) {
        return whole == 0 ? "-" : String.format(Locale.ROOT, "%.1f %%", 100.0 * part / whole);
    }
}
