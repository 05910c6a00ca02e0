package io.github.stpiwc.stp;

import static io.github.stpiwc.Plane.fix;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.stpiwc.trajectory.GpsFix;
import org.junit.jupiter.api.Test;

/** The window of spec section 4 on hand-computed pairs. */
class StpWindowTest {

    private static final double TOL = 1e-3;
    private final StpParameters p = StpParameters.defaults();

    @Test
    void diagonalPairGivesTheBoundingBoxOfTheTiltedEllipse() {
        // |P1P2| = 50, c = 25, L = v·dt = 60, l = sqrt(3600 - 625), cos θ = 0.6, sin θ = 0.8
        StpWindow w = StpWindow.between(fix(0, 0, 0, 0, 12), fix(1, 5, 30, 40, 12), p);
        assertEquals(60, w.semiMajorM(), TOL);
        assertEquals(25, w.halfFocalM(), TOL);
        assertEquals(Math.sqrt(2975), w.semiMinorM(), TOL);
        assertEquals(Math.sqrt(3200), w.halfWidthM(), TOL);
        assertEquals(Math.sqrt(3375), w.halfHeightM(), TOL);
        // centred on the midpoint (15, 20)
        assertEquals(20, (w.frame().lat0Deg() - io.github.stpiwc.Plane.BASE.lat0Deg())
                * io.github.stpiwc.geo.LocalFrame.METRES_PER_DEG_LAT, TOL);
    }

    @Test
    void northSouthPairNeedsNoSpecialCase() {
        // x1 = x2: the thesis's 3-4..3-7, X = xc ± l, Y = yc ± L
        StpWindow w = StpWindow.between(fix(0, 0, 0, 0, 10), fix(1, 4, 0, 40, 10), p);
        assertEquals(Math.sqrt(1200), w.halfWidthM(), TOL);
        assertEquals(40, w.halfHeightM(), TOL);
    }

    @Test
    void eastWestPairKeepsTheMajorAxis() {
        // y1 = y2: not the thesis's square "L = l"
        StpWindow w = StpWindow.between(fix(0, 0, 0, 0, 10), fix(1, 4, 40, 0, 10), p);
        assertEquals(40, w.halfWidthM(), TOL);
        assertEquals(Math.sqrt(1200), w.halfHeightM(), TOL);
    }

    @Test
    void jumpFartherThanSpeedAllowsSetsLToCPlusMinDistance() {
        // v·dt = 10 <= c = 50: L = 55, l = sqrt(55² - 50²)
        StpWindow w = StpWindow.between(fix(0, 0, 0, 0, 10), fix(1, 1, 100, 0, 10), p);
        assertEquals(55, w.semiMajorM(), TOL);
        assertEquals(Math.sqrt(525), w.semiMinorM(), TOL);
        assertEquals(55, w.halfWidthM(), TOL);
        assertEquals(Math.sqrt(525), w.halfHeightM(), TOL);
    }

    @Test
    void zeroSpeedGivesTheMinimumWindow() {
        StpWindow w = StpWindow.between(fix(0, 0, 0, 0, 0), fix(1, 1, 2, 0, 0), p);
        assertEquals(5, w.semiMajorM(), TOL);
        assertEquals(5, w.semiMinorM(), TOL); // sqrt(24) raised to the min axis
        assertEquals(5, w.halfWidthM(), TOL);
        assertEquals(5, w.halfHeightM(), TOL);
        assertEquals(0, w.speedMps(), TOL);
    }

    @Test
    void missingSpeedIsDerivedFromTheFixes() {
        // v = 50 m / 5 s = 10 m/s, L = 50, l = sqrt(2500 - 625)
        StpWindow w = StpWindow.between(fix(0, 0, 0, 0, Double.NaN), fix(1, 5, 30, 40, Double.NaN), p);
        assertEquals(10, w.speedMps(), TOL);
        assertEquals(50, w.semiMajorM(), TOL);
        assertEquals(Math.sqrt(2100), w.halfWidthM(), TOL);
        assertEquals(Math.sqrt(2275), w.halfHeightM(), TOL);
    }

    @Test
    void negativeSpeedCountsAsMissing() {
        StpWindow w = StpWindow.between(fix(0, 0, 0, 0, -3), fix(1, 5, 30, 40, -3), p);
        assertEquals(10, w.speedMps(), TOL);
    }

    @Test
    void longTimeGapIsBoundedByMaxAxis() {
        StpWindow w = StpWindow.between(fix(0, 0, 0, 0, 30), fix(1, 50_400, 10, 0, 30), p);
        assertEquals(300, w.semiMajorM(), TOL);
        assertEquals(300, w.halfWidthM(), TOL);
    }

    @Test
    void pairNotInTimeOrderIsRefused() {
        GpsFix a = fix(0, 5, 0, 0, 10);
        assertThrows(IllegalArgumentException.class, () -> StpWindow.between(a, fix(1, 5, 10, 0, 10), p));
        assertThrows(IllegalArgumentException.class, () -> StpWindow.between(a, fix(1, 4, 10, 0, 10), p));
    }

    @Test
    void doublingGrowsEachHalfSideAboutTheCentre() {
        StpWindow w = StpWindow.between(fix(0, 0, 0, 0, 10), fix(1, 4, 40, 0, 10), p).doubled();
        assertEquals(80, w.halfWidthM(), TOL);
        assertEquals(2 * Math.sqrt(1200), w.halfHeightM(), TOL);
        assertEquals(1, w.growths());
    }
}
