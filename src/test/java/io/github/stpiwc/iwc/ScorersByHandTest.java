package io.github.stpiwc.iwc;

import static io.github.stpiwc.Plane.fix;
import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.stpiwc.Plane;
import io.github.stpiwc.network.Oneway;
import io.github.stpiwc.network.RoadNetwork;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/**
 * The four variants on one hand-computed step: a car driving east at y = 2 m, P = (0, 2);
 * candidate A the east-west road y = 0 (d = 2, a = b = 0), candidate B the north-south road x = 3
 * (d = 3, a = b = π/2). Window nodes N1 (-50, 0), N2 (50, 0), N3 (3, -50), N4 (3, 50).
 * Expected numbers were computed by hand from spec sections 7 and 8.
 */
class ScorersByHandTest {

    private static final double TOL = 1e-6;
    private StepGeometry step;

    @BeforeEach
    void layOut() {
        RoadNetwork n = new Plane()
                .node(1, -50, 0).node(2, 50, 0).node(3, 3, -50).node(4, 3, 50)
                .way(10, Oneway.NO, 1, 2)
                .way(20, Oneway.NO, 3, 4)
                .network();
        step = Steps.allSegments(n, fix(0, 0, -20, 2, 10), fix(1, 1, -10, 2, 10), fix(2, 2, 0, 2, 10));
    }

    @Test
    void parametersAreDistanceToSegmentAndFoldedAngles() {
        assertEquals(2, step.distanceM(0), 1e-4);
        assertEquals(3, step.distanceM(1), 1e-4);
        assertEquals(0, step.a(0), 1e-4);
        assertEquals(Math.PI / 2, step.a(1), 1e-4);
        assertEquals(0, step.b(0), 1e-4);
        assertEquals(Math.PI / 2, step.b(1), 1e-4);
        assertEquals(4, step.nodeCount());
    }

    @Test
    void constantWeightsCostHalfDistanceHalfAngle() {
        Choice c = CandidateScorer.of(Variant.S0, IwcParameters.defaults()).choose(step);
        assertEquals(0, c.candidate());
        assertEquals(1.0, c.score(), 1e-4);
    }

    @Test
    void generalizedCentresTheCirclesOnTheNodeNearestToP() {
        // O = N4, |OP| = 48.094, smallest containing radius |N4 N2| = 68.622
        Choice c = CandidateScorer.of(Variant.GV, IwcParameters.defaults()).choose(step);
        assertEquals(0, c.candidate());
        assertEquals(0.7008474, c.distanceWeight(), 1e-5);
        assertEquals(1.4016948, c.score(), 1e-4);
    }

    @Test
    void advancedWeighsNormalizedReciprocalsWithTheFlooredAngle() {
        // d̄ = 0.6 / 0.4; a = 0 is floored to 0.05 rad before its reciprocal
        Choice c = CandidateScorer.of(Variant.AV, IwcParameters.defaults()).choose(step);
        assertEquals(0, c.candidate());
        assertEquals(0.7008474, c.distanceWeight(), 1e-5);
        assertEquals(1.0003565, c.score(), 1e-4);
    }

    @Test
    void classicCentresEachCandidateOnItsEndAhead() {
        // A: O = N2 (ahead, east), w_d = 50.04 / 68.62; B is perpendicular to h: O = its second node N4
        Choice c = CandidateScorer.of(Variant.IWC, IwcParameters.defaults()).choose(step);
        assertEquals(0, c.candidate());
        assertEquals(0.7292103, c.distanceWeight(), 1e-5);
        assertEquals(0.9623983, c.score(), 1e-4);
        assertEquals(1, step.aheadEnd(0));
        assertEquals(1, step.aheadEnd(1));
    }
}
