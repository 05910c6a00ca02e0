package io.github.stpiwc.geo;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** Distances and frames across the antimeridian are taken the short way round. */
class AntimeridianDistanceTest {

    /** 0.004 degrees of longitude at latitude -16.8 [m]. */
    private static final double FOUR_THOUSANDTHS_M = 0.004 * LocalFrame.METRES_PER_DEG_LAT
            * Math.cos(Math.toRadians(-16.8));

    @Test
    void twoPointsAcrossTheAntimeridianAreMetresApartNotHalfTheWorld() {
        double d = LocalFrame.distanceM(-16.8, 179.998, -16.8, -179.998);
        assertEquals(FOUR_THOUSANDTHS_M, d, 1e-6);
        assertTrue(d > 420 && d < 430, d + " m");
        assertEquals(d, LocalFrame.distanceM(-16.8, -179.998, -16.8, 179.998), 1e-9);
    }

    @Test
    void aFrameNearTheAntimeridianPutsAPointAcrossItEastOrWestByMetres() {
        LocalFrame f = LocalFrame.at(-16.8, 179.999);
        assertEquals(FOUR_THOUSANDTHS_M / 4, f.x(-180.0), 1e-6);
        assertEquals(3 * FOUR_THOUSANDTHS_M / 4, f.x(-179.998), 1e-6);
        LocalFrame g = LocalFrame.at(-16.8, -179.999);
        assertEquals(-3 * FOUR_THOUSANDTHS_M / 4, g.x(179.998), 1e-6);
        // and back: a longitude east of 180 is given in [-180, 180)
        assertEquals(-179.998, f.lon(f.x(-179.998)), 1e-12);
        assertEquals(179.998, g.lon(g.x(179.998)), 1e-12);
    }

    @Test
    void theMidpointOfTwoLongitudesAcrossTheAntimeridianLiesOnIt() {
        assertEquals(180, Math.abs(Longitude.midpoint(179.998, -179.998)), 1e-12);
        assertEquals(179.999, Longitude.midpoint(179.998, -180.0), 1e-12);
        assertEquals(-179.999, Longitude.midpoint(-179.998, 180.0), 1e-12);
        // off the antimeridian, the plain mean: the same double
        assertEquals((14.123 + 14.456) / 2, Longitude.midpoint(14.123, 14.456));
    }

    @Test
    void offTheAntimeridianEveryFunctionGivesThePlainArithmetic() {
        double a = 14.4212345;
        double b = 14.4298765;
        assertEquals(b - a, Longitude.delta(a, b));
        LocalFrame f = new LocalFrame(50.1, a, 71_000.123);
        assertEquals((b - a) * 71_000.123, f.x(b));
        assertEquals(a + 12.5 / 71_000.123, f.lon(12.5));
        assertEquals(Math.sqrt(Math.pow((50.2 - 50.1) * LocalFrame.METRES_PER_DEG_LAT, 2)
                + Math.pow((b - a) * LocalFrame.METRES_PER_DEG_LAT * Math.cos(Math.toRadians((50.1 + 50.2) / 2)), 2)),
                LocalFrame.distanceM(50.1, a, 50.2, b));
        assertEquals(a, Longitude.normalize(a));
        assertEquals(-179.5, Longitude.normalize(180.5), 1e-12);
        assertEquals(179.5, Longitude.normalize(-180.5), 1e-12);
        assertEquals(-180, Longitude.normalize(180));
    }
}
