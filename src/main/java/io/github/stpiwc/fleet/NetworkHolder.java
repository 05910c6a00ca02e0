package io.github.stpiwc.fleet;

import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.osm.LoadOptions;
import io.github.stpiwc.osm.RoadProfile;
import java.nio.file.Path;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;

/**
 * The road networks of this process, each read once, on first use, and shared by every task slot of
 * the process (the slots of a task manager run in one JVM; the holder lives in the job's class loader).
 */
public final class NetworkHolder {

    private static final Map<String, RoadNetwork> NETWORKS = new ConcurrentHashMap<>();

    private NetworkHolder() {
    }

    /** The network of a map file for a profile, within the default budgets. */
    public static RoadNetwork get(String path, RoadProfile profile) {
        return get(path, profile, LoadOptions.defaults());
    }

    /**
     * The network of a map file for a profile, read within the budgets given by the first caller while
     * the others wait.
     *
     * @throws io.github.stpiwc.InputException when the map cannot be read, or is over a budget
     */
    public static RoadNetwork get(String path, RoadProfile profile, LoadOptions budgets) {
        return NETWORKS.computeIfAbsent(Path.of(path).toAbsolutePath().normalize() + "|" + profile + "|" + budgets,
                k -> MapMatching.loadNetwork(Path.of(path), profile, budgets).network());
    }

    /** How many networks this process holds. */
    public static int loaded() {
        return NETWORKS.size();
    }
}
