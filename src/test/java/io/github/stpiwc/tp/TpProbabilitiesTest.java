package io.github.stpiwc.tp;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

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
    void aFixLongAfterTheOneBeforeWeighsItsDistanceWithTheSparseSigma() {
        assertEquals(-0.5, p.distanceTerm(8, 1), 1e-15); // 1 Hz: sigma 8 m
        assertEquals(-0.5, p.distanceTerm(8, 29.9), 1e-15);
        assertEquals(-0.5 * (8.0 / 6) * (8.0 / 6), p.distanceTerm(8, 30), 1e-15); // from 30 s: 6 m
        assertEquals(-0.5 * (8.0 / 6) * (8.0 / 6), p.distanceTerm(8, 120), 1e-15);
        assertEquals(-0.5, p.distanceTerm(8, Double.NaN), 1e-15); // gap unknown: sigma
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

    /** 40 m/s, detour factor 3 (the defaults, written out). */
    private final TpProbabilities sparse = new TpProbabilities(TpParameters.defaults().withReach(40, 3));

    @Test
    void transitionTermChargesTheDetourEitherWayOverBeta() {
        assertEquals(0, p.transitionTerm(100, 100), 0);
        assertEquals(-6.0, p.transitionTerm(130, 100), 1e-12); // 30 m longer than straight
        assertEquals(-2.0, p.transitionTerm(90, 100), 1e-12); // 10 m shorter: the fixes' noise
    }

    @Test
    void reachableDistanceIsTheMajorAxisPlusTwoRadiiWhenTheGapIsShort() {
        // 1 s at 10 m/s: L = 10 m, v·Δt = 40 m but k·s = 3 · 10 m = 30 m; 2L = 20 m < 30 m
        assertEquals(2 * 80 + 30, sparse.reachableM(10, 1, 10), 1e-12);
        // 1 s, a jump of 100 m (L = c + 5 = 55 m): 2L = 110 m > min(40 m, 300 m)
        assertEquals(2 * 80 + 110, sparse.reachableM(55, 1, 100), 1e-12);
        // no time: the major axis alone
        assertEquals(2 * 80 + 10, sparse.reachableM(5, 0, 100), 1e-12);
    }

    @Test
    void reachableDistanceGrowsWithWhatTheVehicleCanDriveInTheGap() {
        // 120 s, 1,500 m apart, L capped at 300 m: min(40 · 120, 3 · 1,500) = min(4,800, 4,500) = 4,500 m
        assertEquals(2 * 80 + 4500, sparse.reachableM(300, 120, 1500), 1e-12);
        // 60 s, 1,000 m apart: min(2,400, 3,000) = 2,400 m
        assertEquals(2 * 80 + 2400, sparse.reachableM(300, 60, 1000), 1e-12);
        // an hour parked, 20 m apart: min(144,000, 60) = 60 m, less than 2L = 600 m
        assertEquals(2 * 80 + 600, sparse.reachableM(300, 3600, 20), 1e-12);
    }

    @Test
    void aTurnCostsNothingStraightOnAndMostBackTheWayItCame() {
        double f = 200;
        assertEquals(0, TpProbabilities.turnCostM(f, 0), 1e-12);
        assertEquals(200 * (Math.exp(-3) - Math.exp(-4)), TpProbabilities.turnCostM(f, Math.PI / 4), 1e-9); // 6.3 m
        assertEquals(200 * (Math.exp(-2) - Math.exp(-4)), TpProbabilities.turnCostM(f, Math.PI / 2), 1e-9); // 23.4 m
        assertEquals(200 * (1 - Math.exp(-4)), TpProbabilities.turnCostM(f, Math.PI), 1e-9); // 196.3 m
        assertEquals(0, TpProbabilities.turnCostM(0, Math.PI / 2), 0);
        double before = -1;
        for (int deg = 0; deg <= 180; deg += 5) {
            double c = TpProbabilities.turnCostM(f, Math.toRadians(deg));
            assertTrue(c > before, deg + "°: the sharper the dearer");
            before = c;
        }
    }
}
