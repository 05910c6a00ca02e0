package io.github.stpiwc.server.valhalla;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.List;
import org.junit.jupiter.api.Test;

/** Polyline6 reads Valhalla's shapes and writes what Valhalla reads. */
class Polyline6Test {

    /** The start of the shape Valhalla 3.9.1 answered for the Andorra trip (its first point 42.623625, 1.5329). */
    private static final String VALHALLA = "qgphpAg}p|AnMk]hPec@";

    @Test
    void valhallasShapeDecodesToItsPointsInMicrodegrees() {
        List<double[]> pts = Polyline6.decode(VALHALLA);
        assertEquals(3, pts.size());
        assertArrayEquals(new double[] {42.623625, 1.5329}, pts.get(0), 1e-9);
    }

    @Test
    void encodingTheDecodedPointsGivesTheSameText() {
        assertEquals(VALHALLA, Polyline6.encode(Polyline6.decode(VALHALLA)));
        assertEquals("", Polyline6.encode(List.of()));
        List<double[]> south = List.of(new double[] {-33.8688, 151.2093}, new double[] {-33.8689, 151.2094});
        List<double[]> back = Polyline6.decode(Polyline6.encode(south));
        assertArrayEquals(south.get(1), back.get(1), 1e-9);
    }

    @Test
    void aTextEndingInsideAPairOrWithAForeignCharacterIsRefused() {
        assertThrows(IllegalArgumentException.class, () -> Polyline6.decode("qgphpA"));
        assertThrows(IllegalArgumentException.class, () -> Polyline6.decode("qgphp"));
        assertThrows(IllegalArgumentException.class, () -> Polyline6.decode("qg ph"));
    }
}
