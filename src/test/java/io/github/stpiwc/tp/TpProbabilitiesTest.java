package io.github.stpiwc.tp;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

/** TP's emission and transition terms against values worked out by hand (σ 8 m, κ 2, β 5 m, radius 80 m). */
class TpProbabilitiesTest {

    private final TpProbabilities p = new TpProbabilities(TpParameters.defaults());

    @Test
    void distanceTermIsMinusHalfTheSquareOfDistanceOverSigma() {
        assertEquals(0, p.distanceTerm(0), 0);
        assertEquals(-0.125, p.distanceTerm(4), 1e-15); // -(4/8)^2 / 2
        assertEquals(-0.5, p.distanceTerm(8), 1e-15);
        assertEquals(-4.5, p.distanceTerm(24), 1e-15); // three sigma
    }

    @Test
    void headingWeightGrowsWithTheMoveUpToFiveMetresAndIsZeroWithoutHeading() {
        assertEquals(1.0, p.headingWeight(0.3, 2.5), 1e-15); // half of 5 m: half of κ = 2
        assertEquals(2.0, p.headingWeight(0.3, 5), 1e-15);
        assertEquals(2.0, p.headingWeight(0.3, 40), 1e-15);
        assertEquals(0, p.headingWeight(Double.NaN, 40), 0);
    }

    @Test
    void headingTermIsZeroAlongTheHeadingAndMinusTwoKappaAgainstIt() {
        assertEquals(0, TpProbabilities.headingTerm(2, 1), 0);
        assertEquals(-1.0, TpProbabilities.headingTerm(2, 0.5), 1e-15); // a = 60°
        assertEquals(-2.0, TpProbabilities.headingTerm(2, 0), 1e-15); // a = 90°
        assertEquals(-4.0, TpProbabilities.headingTerm(2, -1), 1e-15); // a = 180°
    }

    @Test
    void transitionTermChargesTheDetourEitherWayOverBeta() {
        assertEquals(0, p.transitionTerm(100, 100), 0);
        assertEquals(-6.0, p.transitionTerm(130, 100), 1e-12); // 30 m longer than straight
        assertEquals(-2.0, p.transitionTerm(90, 100), 1e-12); // 10 m shorter: the fixes' noise
    }

    @Test
    void reachableDistanceIsTheMajorAxisPlusTwoRadii() {
        assertEquals(2 * 50 + 2 * 80, p.reachableM(50), 1e-12);
    }
}
