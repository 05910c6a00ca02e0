package io.github.stpiwc.api;

import io.github.stpiwc.matching.MatchResult;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.osm.LoadOptions;
import io.github.stpiwc.osm.LoadedNetwork;
import io.github.stpiwc.osm.RoadProfile;
import io.github.stpiwc.trajectory.Trajectory;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

/**
 * Runs a {@link MatchPlan}: map after map, each loaded once, its trips matched in parallel (each trip
 * with its own matchers; the network is shared, read only), and each trip's results handed to a sink
 * as soon as it and every trip before it are done, in the order of the plan. At most twice as many
 * trips as threads are in flight, so a run holds the map and those trips, not the trips done.
 */
public final class TripBatch {

    private TripBatch() {
    }

    /** Where each trip's results go, one trip at a time, in the order of the plan, on the calling thread. */
    @FunctionalInterface
    public interface Sink {
        void accept(Done done) throws IOException;
    }

    /**
     * A trip matched.
     *
     * @param trip    the trip, as planned
     * @param map     the map it was matched on, with its load report
     * @param results per strategy, in strategy order
     */
    public record Done(MatchPlan.Trip trip, LoadedNetwork map, Map<Strategy, MatchResult> results) {

        /** The network it was matched on. */
        public RoadNetwork network() {
            return map.network();
        }
    }

    /**
     * Matches every trip of a plan, {@code threads} at once, handing each to the sink in plan order.
     *
     * @throws IOException when the sink throws it; the trips still in flight are then abandoned
     */
    public static void run(MatchPlan plan, RoadProfile profile, MatchOptions options, int threads, Sink sink)
            throws IOException {
        run(plan, profile, LoadOptions.defaults(), options, threads, sink);
    }

    /**
     * Matches every trip of a plan as {@link #run(MatchPlan, RoadProfile, MatchOptions, int, Sink)},
     * each map read within the budgets given.
     */
    public static void run(MatchPlan plan, RoadProfile profile, LoadOptions budgets, MatchOptions options,
                           int threads, Sink sink) throws IOException {
        requireThreads(threads);
        for (MatchPlan.MapTrips m : plan.maps()) {
            LoadedNetwork map = MapMatching.loadNetwork(m.osm(), profile, budgets);
            List<Callable<Done>> jobs = new ArrayList<>();
            for (MatchPlan.Trip t : m.trips()) {
                jobs.add(() -> new Done(t, map, MapMatching.match(map.network(), t.trajectory(), t.strategies(),
                        options)));
            }
            inOrder(jobs, threads, sink::accept);
        }
    }

    /**
     * A trip to match on a network already loaded, and the strategies to match it with.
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
    public record Result(Trajectory trip, Map<Strategy, MatchResult> results) {
    }

    /**
     * Matches every task on one network, {@code threads} at once; results in the order of the tasks.
     *
     * @param progress called once per trip matched
     */
    public static List<Result> match(RoadNetwork network, List<Task> tasks, MatchOptions options, int threads,
                                     Runnable progress) {
        requireThreads(threads);
        List<Callable<Result>> jobs = new ArrayList<>();
        for (Task t : tasks) {
            jobs.add(() -> new Result(t.trip(), MapMatching.match(network, t.trip(), t.strategies(), options)));
        }
        List<Result> out = new ArrayList<>();
        try {
            inOrder(jobs, threads, r -> {
                out.add(r);
                progress.run();
            });
        } catch (IOException e) {
            throw new UncheckedIOException(e); // the sink above throws none
        }
        return out;
    }

    private static void requireThreads(int threads) {
        if (threads < 1) {
            throw new IllegalArgumentException("threads must be at least 1, got " + threads);
        }
    }

    interface OrderedSink<T> {
        void accept(T t) throws IOException;
    }

    /** Runs the jobs {@code threads} at once, at most {@code 2 threads} in flight, handing results on in job order. */
    static <T> void inOrder(List<Callable<T>> jobs, int threads, OrderedSink<? super T> sink)
            throws IOException {
        if (jobs.size() <= 1 || threads == 1) {
            for (Callable<T> j : jobs) {
                sink.accept(call(j));
            }
            return;
        }
        int workers = Math.min(threads, jobs.size());
        ExecutorService pool = Executors.newFixedThreadPool(workers);
        try {
            Deque<Future<T>> inFlight = new ArrayDeque<>();
            for (Callable<T> j : jobs) {
                // of the workers there are, not of the threads asked: 2 * Integer.MAX_VALUE is negative
                if (inFlight.size() >= 2 * workers) {
                    sink.accept(get(inFlight.poll()));
                }
                inFlight.add(pool.submit(j));
            }
            while (!inFlight.isEmpty()) {
                sink.accept(get(inFlight.poll()));
            }
        } finally {
            pool.shutdownNow();
        }
    }

    private static <T> T call(Callable<T> job) {
        try {
            return job.call();
        } catch (RuntimeException e) {
            throw e;
        } catch (Exception e) {
            throw new IllegalStateException(e);
        }
    }

    private static <T> T get(Future<T> f) {
        try {
            return f.get();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while matching", e);
        } catch (ExecutionException e) {
            if (e.getCause() instanceof RuntimeException re) {
                throw re;
            }
            if (e.getCause() instanceof Error err) {
                throw err; // a memory error of a trip's thread is the run's, told as such
            }
            throw new IllegalStateException(e.getCause());
        }
    }
}
