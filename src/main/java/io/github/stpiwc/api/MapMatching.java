package io.github.stpiwc.api;

import io.github.stpiwc.Activity;
import io.github.stpiwc.iwc.CandidateScorer;
import io.github.stpiwc.iwc.IwcMatcher;
import io.github.stpiwc.iwc.Variant;
import io.github.stpiwc.matching.MatchLoop;
import io.github.stpiwc.matching.MatchResult;
import io.github.stpiwc.matching.Matcher;
import io.github.stpiwc.matching.NearestRoadMatcher;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.osm.LoadOptions;
import io.github.stpiwc.osm.LoadedNetwork;
import io.github.stpiwc.osm.OsmReader;
import io.github.stpiwc.osm.RoadProfile;
import io.github.stpiwc.tp.TopologyMatcher;
import io.github.stpiwc.trajectory.Trajectory;
import io.github.stpiwc.trajectory.TripOptions;
import io.github.stpiwc.trajectory.TripReader;
import java.io.InputStream;
import java.nio.file.Path;
import java.util.Collection;
import java.util.EnumMap;
import java.util.EnumSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * The library's way in: load a road network, read a trip, build the matcher of a strategy, and
 * match a whole trip or feed it fix by fix. Every command of the CLI goes through here.
 *
 * <pre>{@code
 * RoadNetwork roads = MapMatching.loadNetwork(Path.of("map.osm"), RoadProfile.CAR).network();
 * Matcher tp = MapMatching.matcher(roads, Strategy.TP, MatchOptions.defaults());
 * MatchLoop loop = new MatchLoop(tp);
 * for (GpsFix fix : fixes) { loop.feed(fix).forEach(System.out::println); }
 * loop.finish().forEach(System.out::println);
 * }</pre>
 */
public final class MapMatching {

    private MapMatching() {
    }

    /**
     * Reads the road network of an OSM file (XML, plain or gzip, or PBF; recognised by content), with
     * what reading kept and dropped.
     *
     * @throws io.github.stpiwc.InputException naming file, line and problem when it cannot be read
     */
    public static LoadedNetwork loadNetwork(Path file, RoadProfile profile) {
        return loadNetwork(file, profile, LoadOptions.defaults());
    }

    /**
     * Reads the road network of an OSM file as {@link #loadNetwork(Path, RoadProfile)}, a PBF file
     * kept to the budgets given (its uncompressed bytes, nodes, ways, relations and strings).
     *
     * @throws io.github.stpiwc.InputException also when the file passes a budget, naming it
     */
    public static LoadedNetwork loadNetwork(Path file, RoadProfile profile, LoadOptions budgets) {
        Activity.begin("reading the map " + file);
        return new OsmReader(profile, budgets).load(file);
    }

    /**
     * Reads the road network of a stream of OSM data, as {@link #loadNetwork(Path, RoadProfile)}.
     *
     * @param name what error messages call the stream
     */
    public static LoadedNetwork loadNetwork(InputStream in, String name, RoadProfile profile) {
        return loadNetwork(in, name, profile, LoadOptions.defaults());
    }

    /** Reads the road network of a stream of OSM data, as {@link #loadNetwork(Path, RoadProfile, LoadOptions)}. */
    public static LoadedNetwork loadNetwork(InputStream in, String name, RoadProfile profile, LoadOptions budgets) {
        Activity.begin("reading the map " + name);
        return new OsmReader(profile, budgets).load(in, name);
    }

    /**
     * Reads a trip: a CSV (the thesis's MATLAB Mobile export or plain) or a GPX track.
     *
     * @throws io.github.stpiwc.InputException naming file, line and problem when it cannot be read
     */
    public static Trajectory readTrip(Path file, TripOptions options) {
        Activity.begin("reading the trip " + file);
        return new TripReader(options).read(file);
    }

    /**
     * Reads every trip of a file (a CSV split by its trip column gives several), of a folder (every
     * {@code .csv} and {@code .gpx} in it), or of a stream.
     *
     * @throws io.github.stpiwc.InputException naming file, line and problem when one cannot be read
     */
    public static List<Trajectory> readTrips(Path fileOrFolder, TripOptions options) {
        Activity.begin("reading the trips of " + fileOrFolder);
        return new TripReader(options).readAll(fileOrFolder);
    }

    /**
     * Reads the trips of a folder (every {@code .csv} and {@code .gpx} in it), saying which entries it
     * skipped: those that are not regular files (never opened), and, when asked, the files that
     * cannot be read as trips.
     *
     * @param goOnPastBadFiles whether a file that cannot be read is skipped rather than stop the reading
     * @throws io.github.stpiwc.InputException naming the folder, or the file that cannot be read
     */
    public static TripReader.Folder readTripFolder(Path folder, TripOptions options, boolean goOnPastBadFiles) {
        Activity.begin("reading the trips of " + folder);
        return new TripReader(options).readFolder(folder, goOnPastBadFiles);
    }

    /** Reads every trip of a stream, as {@link #readTrips(Path, TripOptions)}; {@code name} names it in messages. */
    public static List<Trajectory> readTrips(InputStream in, String name, TripOptions options) {
        Activity.begin("reading the trips of " + name);
        return new TripReader(options).readAll(in, name);
    }

    /**
     * Which of the strategies asked can match a trip, and why the others cannot: too few fixes
     * ({@link Strategy#minFixes()}), or no times for a strategy that needs them.
     *
     * @param run     the strategies that can match it, in strategy order
     * @param skipped per strategy that cannot, the reason in one line
     */
    public record Applicable(Set<Strategy> run, Map<Strategy, String> skipped) {
    }

    /** The strategies of {@code asked} that can match the trip. */
    public static Applicable applicable(Trajectory trip, Collection<Strategy> asked) {
        Set<Strategy> run = EnumSet.noneOf(Strategy.class);
        Map<Strategy, String> skipped = new EnumMap<>(Strategy.class);
        for (Strategy s : asked) {
            if (trip.size() < s.minFixes()) {
                skipped.put(s, trip.size() + " point" + (trip.size() == 1 ? "" : "s") + ", fewer than the "
                        + s.minFixes() + " it needs");
            } else if (s.needsTime() && !trip.timed()) {
                skipped.put(s, "the trip has no times, which the STP window needs (TP and nearest match it)");
            } else {
                run.add(s);
            }
        }
        return new Applicable(run, skipped);
    }

    /** Strategies as a message lists them: "TP and nearest". */
    private static String names(Set<Strategy> strategies) {
        List<String> codes = strategies.stream().map(Strategy::code).toList();
        return codes.size() == 1 ? codes.get(0) : String.join(", ", codes.subList(0, codes.size() - 1)) + " and "
                + codes.get(codes.size() - 1);
    }

    /** A fresh matcher of a strategy for one trip, on a network, with the parameters. */
    public static Matcher matcher(RoadNetwork network, Strategy strategy, MatchOptions options) {
        return switch (strategy) {
            case S0, GV, AV, IWC -> new IwcMatcher(network, options.stp(),
                    CandidateScorer.of(Variant.of(strategy), options.iwc()));
            case TP -> new TopologyMatcher(network, options.tp(), options.stp());
            case NEAREST -> new NearestRoadMatcher(network);
        };
    }

    /**
     * Matches a whole trip with one strategy, fix by fix as online.
     *
     * @throws TripTooShortException when the trip has fewer fixes than the strategy needs
     */
    public static MatchResult match(RoadNetwork network, Trajectory trip, Strategy strategy, MatchOptions options) {
        requireMatchable(trip, List.of(strategy));
        Activity.begin("matching the trip " + trip.name());
        return MatchLoop.run(matcher(network, strategy, options), trip);
    }

    /**
     * Matches a whole trip with each strategy asked; results in strategy order.
     *
     * @throws TripTooShortException when the trip has fewer fixes than one of the strategies needs
     */
    public static Map<Strategy, MatchResult> match(RoadNetwork network, Trajectory trip,
                                                   Collection<Strategy> strategies, MatchOptions options) {
        requireMatchable(trip, strategies);
        Activity.begin("matching the trip " + trip.name());
        Map<Strategy, MatchResult> out = new EnumMap<>(Strategy.class);
        for (Strategy s : strategies) {
            out.put(s, MatchLoop.run(matcher(network, s, options), trip));
        }
        return out;
    }

    /**
     * Refuses a trip with fewer fixes than one of the strategies needs ({@link Strategy#minFixes()}),
     * naming how many rows were skipped as bad, or without times for a strategy that needs them.
     */
    public static void requireMatchable(Trajectory t, Collection<Strategy> strategies) {
        int need = 1;
        for (Strategy s : strategies) {
            need = Math.max(need, s.minFixes());
        }
        if (t.size() < need) {
            Set<Strategy> would = EnumSet.noneOf(Strategy.class);
            for (Strategy s : Strategy.values()) {
                if (t.size() >= Math.max(1, s.minFixes()) && (t.timed() || !s.needsTime())) {
                    would.add(s);
                }
            }
            throw new TripTooShortException(t.source() + ": " + t.size() + " point" + (t.size() == 1 ? "" : "s")
                    + (t.skippedRows() > 0 ? " (" + t.skippedRows() + " bad rows skipped)" : "")
                    + ": nothing to match (" + (need == 3
                    ? "STP-IWC needs at least 3: the window of two fixes matches the third)" : "no fix)")
                    + (would.isEmpty() ? "" : "; " + names(would) + " match " + (t.size() == 1 ? "it" : "them")
                    + ": ask for " + (would.size() == 1 ? "it" : "them") + " alone"), would);
        }
        for (Strategy s : strategies) {
            if (s.needsTime() && !t.timed()) {
                throw new TripTooShortException(t.source() + ": no times: nothing to match for " + s
                        + " (the STP window needs the time of every fix; TP and nearest match a trip without times)");
            }
        }
    }
}
