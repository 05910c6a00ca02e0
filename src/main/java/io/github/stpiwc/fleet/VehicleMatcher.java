package io.github.stpiwc.fleet;

import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.gpx.MatchesCsv;
import io.github.stpiwc.matching.MatchedPoint;
import io.github.stpiwc.matching.Matcher;
import io.github.stpiwc.matching.MatcherState;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.osm.LoadOptions;
import io.github.stpiwc.osm.RoadProfile;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.apache.flink.api.common.functions.OpenContext;
import org.apache.flink.api.common.state.ListState;
import org.apache.flink.api.common.state.ListStateDescriptor;
import org.apache.flink.api.common.state.ValueState;
import org.apache.flink.api.common.state.ValueStateDescriptor;
import org.apache.flink.api.common.typeinfo.TypeInformation;
import org.apache.flink.api.common.accumulators.LongCounter;
import org.apache.flink.streaming.api.functions.KeyedProcessFunction;
import org.apache.flink.util.Collector;
import org.apache.flink.util.OutputTag;

/**
 * Matches the fixes of each vehicle online, one fix at a time, in event-time order. A fix waits in
 * keyed state until the watermark passes its time (fixes arrive out of order up to the watermark's
 * bound), then goes to the vehicle's matcher; a fix at or behind the watermark is late and goes to
 * {@link #LATE}. The matcher's state is a {@link MatcherState} value in keyed state, updated after
 * every fix, so a checkpoint carries it and a restarted job continues exactly. Each vehicle has its
 * own matcher in the task (a matcher holds its trip's state, about 9 kB whatever the map: the routing
 * graph is the network's and a search's slots its thread's), so a switch between vehicles restores
 * nothing; a matcher is restored from the keyed state only when the task has none for the vehicle
 * (after a restart, when the vehicle's key moved to this task, or when the task let it go: it holds
 * at most {@link #MATCHERS_HELD} (or {@link #MATCHERS_HELD_PROPERTY}), the least recently used let go
 * first, so that a fleet whose state is larger than memory, in RocksDB, needs no more heap than that).
 * A vehicle silent for the idle timeout (event time) is finished: its pending matches come out, its matcher is dropped and its state is
 * cleared, but for the number of its next trip: a vehicle that comes back starts trip 1, 2, ... with
 * its indices from 0 again, so that (vehicle, trip, index) is a key of the output.
 */
public final class VehicleMatcher extends KeyedProcessFunction<String, FleetFix, MatchRow> {

    private static final long serialVersionUID = 1L;
    /** Fixes that came later than the out-of-order bound allows: counted, written, not matched. */
    public static final OutputTag<FleetFix> LATE = new OutputTag<>("late-fixes", TypeInformation.of(FleetFix.class));
    /** One record per finished trip. */
    public static final OutputTag<VehicleFinished> FINISHED =
            new OutputTag<>("finished-vehicles", TypeInformation.of(VehicleFinished.class));

    private final String osm;
    private final RoadProfile profile;
    private final LoadOptions budgets;
    private final Strategy strategy;
    private final MatchOptions options;
    private final long idleMs;

    /**
     * The most matchers a task holds: 10,000 vehicles of some 9 kB each. A matcher let go loses
     * nothing: the keyed state holds its snapshot, updated after each of its fixes.
     */
    static final int MATCHERS_HELD = 10_000;
    /** The system property that sets another cap for a task manager's JVM ({@code -Dstp-iwc.fleet.matchers-held=N}). */
    static final String MATCHERS_HELD_PROPERTY = "stp-iwc.fleet.matchers-held";

    private transient RoadNetwork network;
    /** Per vehicle of this task, its matcher, holding its trip so far; the least recently used first. */
    private transient Map<String, Matcher> matchers;
    /** Per vehicle, the read times of its fed fixes whose match has not come out yet: index, ms. */
    private transient Map<String, ArrayDeque<long[]>> ingest;
    private transient ValueState<MatcherState> matcherState;
    private transient ListState<FleetFix> waiting;
    private transient ValueState<VehicleProgress> progress;
    /** The number of the vehicle's trip, the count of its trips finished (none: {@code null}, trip 0). */
    private transient ValueState<Integer> trip;
    private transient LongCounter lateFixes;
    private transient LongCounter rows;
    private transient LongCounter matched;

    /**
     * @param osm      the map, a path every task manager can read
     * @param profile  the roads kept
     * @param budgets  the limits on reading the map
     * @param strategy the strategy of every vehicle
     * @param options  the parameters of the matcher
     * @param idleMs   the idle timeout [ms of event time]
     */
    public VehicleMatcher(String osm, RoadProfile profile, LoadOptions budgets, Strategy strategy, MatchOptions options,
                          long idleMs) {
        if (idleMs <= 0) {
            throw new IllegalArgumentException("idle timeout must be > 0 ms: " + idleMs);
        }
        this.osm = osm;
        this.profile = profile;
        this.budgets = budgets;
        this.strategy = strategy;
        this.options = options;
        this.idleMs = idleMs;
    }

    @Override
    public void open(OpenContext context) {
        network = NetworkHolder.get(osm, profile, budgets);
        int held = Math.max(1, Integer.getInteger(MATCHERS_HELD_PROPERTY, MATCHERS_HELD));
        matchers = new LinkedHashMap<>(16, 0.75f, true) {
            @Override
            protected boolean removeEldestEntry(Map.Entry<String, Matcher> eldest) {
                return size() > held;
            }
        };
        ingest = new HashMap<>();
        matcherState = getRuntimeContext().getState(new ValueStateDescriptor<>("matcher",
                MatcherStateSerializer.INSTANCE));
        waiting = getRuntimeContext().getListState(new ListStateDescriptor<>("waiting",
                TypeInformation.of(FleetFix.class)));
        progress = getRuntimeContext().getState(new ValueStateDescriptor<>("progress",
                TypeInformation.of(VehicleProgress.class)));
        trip = getRuntimeContext().getState(new ValueStateDescriptor<>("trip", Integer.class));
        lateFixes = getRuntimeContext().getLongCounter(FleetJob.LATE_FIXES);
        rows = getRuntimeContext().getLongCounter(FleetJob.ROWS);
        matched = getRuntimeContext().getLongCounter(FleetJob.MATCHED);
    }

    @Override
    public void processElement(FleetFix fix, Context ctx, Collector<MatchRow> out) throws Exception {
        if (fix.timeMs() <= ctx.timerService().currentWatermark()) {
            lateFixes.add(1);
            ctx.output(LATE, fix);
            return;
        }
        waiting.add(fix);
        ctx.timerService().registerEventTimeTimer(fix.timeMs());
    }

    @Override
    public void onTimer(long timestamp, OnTimerContext ctx, Collector<MatchRow> out) throws Exception {
        String vehicle = ctx.getCurrentKey();
        long watermark = ctx.timerService().currentWatermark();
        List<FleetFix> due = new ArrayList<>();
        List<FleetFix> rest = new ArrayList<>();
        for (FleetFix f : waiting.get()) {
            (f.timeMs() <= watermark ? due : rest).add(f);
        }
        VehicleProgress p = progress.value();
        if (!due.isEmpty()) {
            waiting.update(rest);
            due.sort(Comparator.comparingLong(FleetFix::timeMs)); // stable: equal times keep their order
            Matcher m = matcherOf(vehicle);
            ArrayDeque<long[]> read = ingest.computeIfAbsent(vehicle, k -> new ArrayDeque<>());
            int index = p == null ? 0 : p.nextIndex();
            int number = tripNumber(); // keyed state: read once for the fixes due, not per fix
            for (FleetFix f : due) {
                read.add(new long[] {index, f.ingestMs()});
                emit(vehicle, number, read, m.update(f.toGpsFix(index++)), out);
            }
            matcherState.update(m.snapshot());
            if (p != null) {
                ctx.timerService().deleteEventTimeTimer(p.deadlineMs());
            }
            long last = due.get(due.size() - 1).timeMs();
            p = new VehicleProgress(index, last, last + idleMs);
            progress.update(p);
            ctx.timerService().registerEventTimeTimer(p.deadlineMs());
        }
        if (p != null && timestamp >= p.deadlineMs()) {
            int number = tripNumber();
            emit(vehicle, number, ingest.getOrDefault(vehicle, new ArrayDeque<>()), matcherOf(vehicle).finish(), out);
            trip.update(number + 1);
            ingest.remove(vehicle);
            matchers.remove(vehicle);
            matcherState.clear();
            progress.clear();
            int left = (matcherState.value() == null ? 0 : 1) + (progress.value() == null ? 0 : 1);
            for (FleetFix ignored : waiting.get()) {
                left++;
            }
            ctx.output(FINISHED, new VehicleFinished(vehicle, timestamp, watermark, p.nextIndex(), left));
        }
    }

    /**
     * The vehicle's matcher: the one the task holds for it, else a new one, continuing from the
     * vehicle's keyed state when it has one (the task restarted, or the key moved here).
     */
    private Matcher matcherOf(String vehicle) throws Exception {
        Matcher m = matchers.get(vehicle);
        if (m == null) {
            m = MapMatching.matcher(network, strategy, options);
            MatcherState s = matcherState.value();
            if (s != null) {
                m.restore(s);
            }
            matchers.put(vehicle, m);
        }
        return m;
    }

    /** The number of the vehicle's current trip, from 0. */
    private int tripNumber() throws Exception {
        Integer n = trip.value();
        return n == null ? 0 : n;
    }

    private void emit(String vehicle, int tripNumber, ArrayDeque<long[]> read, List<MatchedPoint> points,
                      Collector<MatchRow> out) {
        rows.add(points.size());
        FleetProgress.ROWS.addAndGet(points.size());
        String trip = String.valueOf(tripNumber);
        for (MatchedPoint m : points) {
            if (m.isMatched()) {
                matched.add(1);
            }
            int index = m.fix().index();
            long ingest = -1;
            while (!read.isEmpty() && read.peek()[0] <= index) {
                long[] w = read.poll();
                if (w[0] == index) {
                    ingest = w[1];
                }
            }
            out.collect(new MatchRow(vehicle, m.fix().time().toEpochMilli(), ingest, MatchesCsv.line(m, trip)));
        }
    }
}
