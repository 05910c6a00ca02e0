package io.github.stpiwc.api;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.matching.MatchResult;
import io.github.stpiwc.matching.MatchedPoint;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.osm.RoadProfile;
import io.github.stpiwc.trajectory.Trajectory;
import io.github.stpiwc.trajectory.TripOptions;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.EnumSet;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.Callable;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;

/** Trips matched in parallel give what each gives alone, in trip order. */
class TripBatchTest {

    private static List<String> segments(MatchResult r) {
        List<String> out = new ArrayList<>();
        for (MatchedPoint p : r.points()) {
            out.add(p.fix().index() + ":" + (p.segment() == null ? "-" : p.segment().index()));
        }
        return out;
    }

    @Test
    void fourTripsOnTwoThreadsMatchAsEachAloneInTheirOrder() {
        Path dir = Path.of("data/kubicka/00000051");
        RoadNetwork n = MapMatching.loadNetwork(dir.resolve("map.osm"), RoadProfile.CAR).network();
        Trajectory whole = MapMatching.readTrip(dir.resolve("track.csv"), TripOptions.defaults());
        List<TripBatch.Task> tasks = new ArrayList<>();
        for (int k = 0; k < 4; k++) {
            Trajectory part = new Trajectory(whole.source(), "part " + k,
                    whole.fixes().subList(k * 200, k * 200 + 150), 0, "", List.of());
            tasks.add(new TripBatch.Task(part, EnumSet.of(Strategy.AV, Strategy.TP)));
        }
        AtomicInteger progress = new AtomicInteger();
        List<TripBatch.Result> done = TripBatch.match(n, tasks, MatchOptions.defaults(), 2, progress::incrementAndGet);
        assertEquals(4, progress.get());
        for (int k = 0; k < 4; k++) {
            assertEquals("part " + k, done.get(k).trip().name());
            for (Strategy s : tasks.get(k).strategies()) {
                MatchResult alone = MapMatching.match(n, tasks.get(k).trip(), s, MatchOptions.defaults());
                assertEquals(segments(alone), segments(done.get(k).results().get(s)), s + " of part " + k);
            }
        }
        assertThrows(IllegalArgumentException.class, () -> TripBatch.match(n, tasks, MatchOptions.defaults(), 0,
                () -> { }));
    }

    @Test
    void resultsComeInTheirOrderAsTheyFinishWithABoundedNumberInFlight() throws Exception {
        int jobs = 12;
        int threads = 2;
        AtomicInteger started = new AtomicInteger();
        AtomicInteger handed = new AtomicInteger();
        AtomicInteger mostAhead = new AtomicInteger();
        List<Callable<Integer>> work = new ArrayList<>();
        for (int k = 0; k < jobs; k++) {
            int id = k;
            work.add(() -> {
                mostAhead.accumulateAndGet(started.incrementAndGet() - handed.get(), Math::max);
                Thread.sleep(id % 3 == 0 ? 30 : 1); // later jobs often finish first
                return id;
            });
        }
        List<Integer> order = new ArrayList<>();
        TripBatch.inOrder(work, threads, id -> {
            order.add(id);
            handed.incrementAndGet();
        });
        List<Integer> expected = new ArrayList<>();
        for (int k = 0; k < jobs; k++) {
            expected.add(k);
        }
        assertEquals(expected, order);
        assertTrue(mostAhead.get() <= 2 * threads, "in flight at once: " + mostAhead.get());
    }

    @Test
    void asManyThreadsAsAnIntHoldsStillHandTheResultsOnInOrder() throws Exception {
        // 2 * Integer.MAX_VALUE is negative: the window of jobs in flight was, and the queue polled empty
        List<Callable<Integer>> work = List.of(() -> 0, () -> 1, () -> 2);
        List<Integer> order = new ArrayList<>();
        TripBatch.inOrder(work, Integer.MAX_VALUE, order::add);
        assertEquals(List.of(0, 1, 2), order);
    }

    @Test
    void aPlanRunsMapByMapHandingEachTripToTheSinkInPlanOrder() throws Exception {
        Path dir = Path.of("data/kubicka/00000051");
        Trajectory whole = MapMatching.readTrip(dir.resolve("track.csv"), TripOptions.defaults());
        List<Trajectory> parts = new ArrayList<>();
        for (int k = 0; k < 5; k++) {
            parts.add(new Trajectory(whole.source(), "part " + k, whole.fixes().subList(k * 100, k * 100 + 80), 0, "",
                    List.of()));
        }
        MatchPlan plan = MatchPlan.ofTrips(dir.resolve("map.osm"), parts, EnumSet.of(Strategy.AV, Strategy.TP),
                MatchPlan.Coverage.THOSE_THAT_CAN, p -> { });
        List<String> names = new ArrayList<>();
        Set<Object> maps = new HashSet<>();
        TripBatch.run(plan, RoadProfile.CAR, MatchOptions.defaults(), 2, done -> {
            names.add(done.trip().name());
            maps.add(done.map());
            MatchResult alone = MapMatching.match(done.network(), done.trip().trajectory(), Strategy.TP,
                    MatchOptions.defaults());
            assertEquals(segments(alone), segments(done.results().get(Strategy.TP)), done.trip().name());
        });
        assertEquals(List.of("part 0", "part 1", "part 2", "part 3", "part 4"), names);
        assertEquals(1, maps.size(), "one load of the map");
    }
}
