package io.github.stpiwc.iwc;

import static io.github.stpiwc.Plane.fix;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.Plane;
import io.github.stpiwc.network.Oneway;
import io.github.stpiwc.network.RoadNetwork;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/** What every variant must do, run once per variant. */
class CandidateScorerContractTest {

    private static CandidateScorer scorer(Variant v) {
        return CandidateScorer.of(v, IwcParameters.defaults());
    }

    @ParameterizedTest
    @EnumSource(Variant.class)
    void picksTheNearAlignedRoadOverAFarPerpendicularOne(Variant v) {
        RoadNetwork n = new Plane().node(1, -100, 0).node(2, 100, 0).node(3, 20, -100).node(4, 20, 100)
                .way(1, Oneway.NO, 3, 4).way(2, Oneway.NO, 1, 2).network();
        StepGeometry g = Steps.allSegments(n, fix(0, 0, -20, 1, 10), fix(1, 1, -10, 1, 10), fix(2, 2, 0, 1, 10));
        assertEquals(2, g.candidate(scorer(v).choose(g).candidate()).wayId());
    }

    @ParameterizedTest
    @EnumSource(Variant.class)
    void tieGoesToTheLowerWayId(Variant v) {
        // two parallel ways over the same two nodes: every parameter is equal
        RoadNetwork n = new Plane().node(1, -100, 0).node(2, 100, 0)
                .way(7, Oneway.NO, 1, 2).way(3, Oneway.NO, 1, 2).network();
        StepGeometry g = Steps.allSegments(n, fix(0, 0, -20, 1, 10), fix(1, 1, -10, 1, 10), fix(2, 2, 0, 1, 10));
        assertEquals(3, g.candidate(scorer(v).choose(g).candidate()).wayId());
    }

    @ParameterizedTest
    @EnumSource(Variant.class)
    void tieGoesToTheLowerSegmentIndexWithinAWay(Variant v) {
        // a way that runs east and comes back west along the same line: segments 0 and 1 coincide
        RoadNetwork n = new Plane().node(1, -100, 0).node(2, 100, 0).node(3, -100, 0.0)
                .way(5, Oneway.NO, 2, 1, 2).network();
        StepGeometry g = Steps.allSegments(n, fix(0, 0, -20, 1, 10), fix(1, 1, -10, 1, 10), fix(2, 2, 0, 1, 10));
        assertEquals(2, g.size());
        assertEquals(0, g.candidate(scorer(v).choose(g).candidate()).segmentIndex());
    }

    @ParameterizedTest
    @EnumSource(value = Variant.class, names = {"AV", "IWC"})
    void candidateUnderThePointGetsAFiniteWinningWeight(Variant v) {
        // d = 0 and a = 0: the thesis's 1/x = 0 would make it lose; the ε floors keep it finite
        RoadNetwork n = new Plane().node(1, -100, 0).node(2, 100, 0).node(3, -100, 6).node(4, 100, 6)
                .way(1, Oneway.NO, 3, 4).way(2, Oneway.NO, 1, 2).network();
        StepGeometry g = Steps.allSegments(n, fix(0, 0, -20, 0, 10), fix(1, 1, -10, 0, 10), fix(2, 2, 0, 0, 10));
        Choice c = scorer(v).choose(g);
        assertEquals(2, g.candidate(c.candidate()).wayId());
        assertTrue(Double.isFinite(c.score()));
    }

    @ParameterizedTest
    @EnumSource(value = Variant.class, names = {"AV"})
    void distancesBelowTheFloorCountAsEqual(Variant v) {
        // d = 0.00 and d = 0.05 m are both floored to 0.1 m and AV has one w_d: the tie rule decides
        // (iwc centres each candidate's circles on its own end, so its w_d differ)
        RoadNetwork n = new Plane().node(1, -100, 0).node(2, 100, 0).node(3, -100, 0.05).node(4, 100, 0.05)
                .way(9, Oneway.NO, 1, 2).way(4, Oneway.NO, 3, 4).network();
        StepGeometry g = Steps.allSegments(n, fix(0, 0, -20, 0, 10), fix(1, 1, -10, 0, 10), fix(2, 2, 0, 0, 10));
        assertEquals(4, g.candidate(scorer(v).choose(g).candidate()).wayId());
    }

    @ParameterizedTest
    @EnumSource(value = Variant.class, names = {"AV", "IWC"})
    void aSmallerFloorLetsTheFartherAlignedRoadWin(Variant v) {
        // the reason for ε_a = 0.05 rad: near road 1 m off at 2.3°; far road 8 m off at 0°
        RoadNetwork n = new Plane().node(1, -100, -3).node(2, 100, 5).node(3, -100, 8).node(4, 100, 8)
                .way(1, Oneway.NO, 1, 2).way(2, Oneway.NO, 3, 4).network();
        StepGeometry g = Steps.allSegments(n, fix(0, 0, -20, 0, 10), fix(1, 1, -10, 0, 10), fix(2, 2, 0, 0, 10));
        Choice floored = CandidateScorer.of(v, IwcParameters.defaults()).choose(g);
        Choice tiny = CandidateScorer.of(v, new IwcParameters(0.5, 0.1, 1e-6)).choose(g);
        assertEquals(1, g.candidate(floored.candidate()).wayId());
        assertEquals(2, g.candidate(tiny.candidate()).wayId());
    }
}
