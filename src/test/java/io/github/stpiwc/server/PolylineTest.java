package io.github.stpiwc.server;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

/** The encoded polyline, pinned on the example of its own definition (Google's Encoded Polyline Algorithm Format). */
class PolylineTest {

    private static final double[] LAT = {38.5, 40.7, 43.252};
    private static final double[] LON = {-120.2, -120.95, -126.453};
    private static final String GOOGLES_EXAMPLE = "_p~iF~ps|U_ulLnnqC_mqNvxq`@";

    @Test
    void encodesTheFormatsOwnExample() {
        assertEquals(GOOGLES_EXAMPLE, Polyline.encode(LON, LAT, 3, 5));
    }

    @Test
    void decodesTheFormatsOwnExampleLongitudeFirst() {
        double[][] d = Polyline.decode(GOOGLES_EXAMPLE, 5, 100);
        assertArrayEquals(LON, d[0], 1e-9);
        assertArrayEquals(LAT, d[1], 1e-9);
    }

    @Test
    void sixDecimalsRoundTrip() {
        double[] lon = {1.532909, 1.53312, 1.533435};
        double[] lat = {42.623636, 42.623543, 42.623376};
        double[][] d = Polyline.decode(Polyline.encode(lon, lat, 3, 6), 6, 100);
        assertArrayEquals(lon, d[0], 1e-9);
        assertArrayEquals(lat, d[1], 1e-9);
    }

    @Test
    void aValueCutShortOrACharacterOutsideTheAlphabetIsMalformed() {
        assertThrows(Polyline.Malformed.class, () -> Polyline.decode("_p~iF~ps|U_", 5, 100));
        assertThrows(Polyline.Malformed.class, () -> Polyline.decode("_p~iF ps|U", 5, 100));
        assertThrows(Polyline.Malformed.class, () -> Polyline.decode("_p~iF", 5, 100), "a latitude without its longitude");
    }

    @Test
    void moreValuesThanAllowedAreNotDecodedPastTheLimit() {
        assertNull(Polyline.decode(GOOGLES_EXAMPLE, 5, 2));
    }
}
