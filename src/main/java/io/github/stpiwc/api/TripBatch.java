package io.github.stpiwc.api;

import io.github.stpiwc.matching.MatchResult;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.trajectory.Trajectory;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

/**
 * Many trips on one network, matched in parallel: each trip with its own matchers (the network is
 * shared, read only), results in the order of the trips.
 */
public final class TripBatch {

    private TripBatch() {
    }

    /**
     * A trip to match and the strategies to match it with.
     *
     * @param trip       the trip
     * @param strategies the strategies (see {@link MapMatching#applicable})
     */
    public record Task(Trajectory trip, Set<Strategy> strategies) {
    }

    /**
     * A trip and its results.
     *
     * @param trip    the trip
     * @param results per strategy, in strategy order
     */
    public record Done(Trajectory trip, Map<Strategy, MatchResult> results) {
    }

    /**
     * Matches every task, {@code threads} at once.
     *
     * @param progress called once per trip matched, from the thread that matched it
     */
    public static List<Done> match(RoadNetwork network, List<Task> tasks, MatchOptions options, int threads,
                                   Runnable progress) {
        if (threads < 1) {
            throw new IllegalArgumentException("threads must be at least 1, got " + threads);
        }
        if (tasks.size() <= 1 || threads == 1) {
            List<Done> done = new ArrayList<>();
            for (Task t : tasks) {
                done.add(new Done(t.trip(), MapMatching.match(network, t.trip(), t.strategies(), options)));
                progress.run();
            }
            return done;
        }
        ExecutorService pool = Executors.newFixedThreadPool(Math.min(threads, tasks.size()));
        try {
            List<Future<Done>> futures = new ArrayList<>();
            for (Task t : tasks) {
                futures.add(pool.submit(() -> {
                    Done d = new Done(t.trip(), MapMatching.match(network, t.trip(), t.strategies(), options));
                    progress.run();
                    return d;
                }));
            }
            List<Done> done = new ArrayList<>();
            for (Future<Done> f : futures) {
                done.add(f.get());
            }
            return done;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while matching", e);
        } catch (ExecutionException e) {
            if (e.getCause() instanceof RuntimeException re) {
                throw re;
            }
            throw new IllegalStateException(e.getCause());
        } finally {
            pool.shutdownNow();
        }
    }
}
