package io.github.stpiwc.matching;

import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.iwc.CandidateScorer;
import io.github.stpiwc.iwc.Choice;
import io.github.stpiwc.iwc.LastHeading;
import io.github.stpiwc.iwc.StepGeometry;
import io.github.stpiwc.iwc.Variant;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.stp.CandidateCollector;
import io.github.stpiwc.stp.Candidates;
import io.github.stpiwc.stp.StpWindow;
import io.github.stpiwc.trajectory.GpsFix;
import java.util.ArrayList;
import java.util.Collection;
import java.util.List;

/**
 * STP-IWC in real time (thesis Algorithm 1): a state of the last two fixes and the last defined
 * heading, and a step per arriving fix. When p_{j+2} arrives, the STP window of (p_j, p_{j+1}) is
 * built once, its candidates collected once, and every asked variant scores the same candidates;
 * so results of all variants are comparable point by point through the window counter j. The
 * first two fixes get no match (spec section 3). Not thread-safe: one instance per trip.
 */
public final class OnlineMatcher {

    private final CandidateCollector collector;
    private final MatchOptions options;
    private final CandidateScorer[] scorers;
    private GpsFix previous2;
    private GpsFix previous1;
    private int received;
    private final LastHeading heading = new LastHeading();

    /**
     * @param network  the road network to match on
     * @param options  the STP and IWC parameters
     * @param variants the thesis variants to run, in the order their results are returned (TP has its
     *                 own matcher, {@link io.github.stpiwc.tp.TopologyMatcher})
     */
    public OnlineMatcher(RoadNetwork network, MatchOptions options, Collection<Variant> variants) {
        if (variants.isEmpty()) {
            throw new IllegalArgumentException("at least one variant is needed");
        }
        for (Variant v : variants) {
            if (!v.isThesisVariant()) {
                throw new IllegalArgumentException(v + " is not a thesis variant: match it with TripMatcher");
            }
        }
        this.collector = new CandidateCollector(network, options.stp());
        this.options = options;
        this.scorers = new CandidateScorer[variants.size()];
        int i = 0;
        for (Variant v : variants) {
            scorers[i++] = CandidateScorer.of(v, options.iwc());
        }
    }

    /**
     * Takes the next fix and matches it: one result per variant, in the order given at
     * construction; none for the first two fixes of the trip.
     */
    public List<MatchedPoint> update(GpsFix fix) {
        long start = System.nanoTime();
        GpsFix pj = previous2;
        GpsFix pj1 = previous1;
        double headingRad = heading.update(pj1, fix);
        previous2 = previous1;
        previous1 = fix;
        int j = received - 2;
        received++;
        if (pj == null) {
            return List.of();
        }
        List<MatchedPoint> out = new ArrayList<>(scorers.length);
        if (!(pj.secondsTo(pj1) > 0)) {
            long nanos = System.nanoTime() - start;
            for (CandidateScorer s : scorers) {
                out.add(MatchedPoint.unmatched(fix, j, s.variant(), MatchStatus.TIME_NOT_INCREASING, nanos));
            }
            return out;
        }
        Candidates candidates = collector.collect(StpWindow.between(pj, pj1, options.stp()));
        if (candidates.isEmpty()) {
            long nanos = System.nanoTime() - start;
            for (CandidateScorer s : scorers) {
                out.add(MatchedPoint.unmatched(fix, j, s.variant(), MatchStatus.NO_CANDIDATE, nanos));
            }
            return out;
        }
        StepGeometry g = new StepGeometry(candidates, pj, pj1, fix, headingRad);
        long shared = System.nanoTime() - start;
        for (CandidateScorer s : scorers) {
            long t0 = System.nanoTime();
            Choice c = g.size() == 1 ? new Choice(0, 1.0, Double.NaN) : s.choose(g);
            out.add(pointOf(fix, j, s.variant(), g, c, shared + System.nanoTime() - t0));
        }
        return out;
    }

    private static MatchedPoint pointOf(GpsFix fix, int j, Variant v, StepGeometry g, Choice c, long nanos) {
        int i = c.candidate();
        RoadEdge e = g.candidate(i);
        boolean wayOrder = g.travelsInWayOrder(i);
        return new MatchedPoint(fix, j, v, MatchStatus.MATCHED, g.size(), e,
                wayOrder ? e.first() : e.second(), wayOrder ? e.second() : e.first(),
                c.score(), g.distanceM(i), g.a(i), g.b(i), c.distanceWeight(), nanos);
    }
}
