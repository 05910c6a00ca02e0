package io.github.stpiwc.iwc;

import static io.github.stpiwc.Plane.fix;
import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.stpiwc.Plane;
import io.github.stpiwc.network.Oneway;
import io.github.stpiwc.network.RoadNetwork;
import org.junit.jupiter.api.Test;

/** The w_d rules of spec section 7: window nodes N1 (0, 0), N2 (30, 0), N3 (0, 10); O = N1. */
class WeightCirclesTest {

    private static StepGeometry stepAt(double px, double py) {
        RoadNetwork n = new Plane().node(1, 0, 0).node(2, 30, 0).node(3, 0, 10)
                .way(1, Oneway.NO, 1, 2).way(2, Oneway.NO, 1, 3).network();
        return Steps.allSegments(n, fix(0, 0, px - 20, py, 10), fix(1, 1, px - 10, py, 10), fix(2, 2, px, py, 10));
    }

    private static double wdAroundN1(StepGeometry g) {
        int o = WeightCircles.nearestNode(g);
        return WeightCircles.distanceWeight(g, g.nodeX(o), g.nodeY(o));
    }

    @Test
    void pointBeyondTheLargestCircleWeighsOnlyDistance() {
        // |OP| = 40 >= R_MAX = 30
        assertEquals(1.0, wdAroundN1(stepAt(0, -40)), 1e-9);
    }

    @Test
    void insideTheSmallestCircleRIsItsRadius() {
        // |OP| = 8, radii 0, 10, 30: R = 10
        assertEquals(0.8, wdAroundN1(stepAt(0, -8)), 1e-6);
    }

    @Test
    void betweenCirclesRIsTheSmallestContainingRadius() {
        // |OP| = 12: R = 30
        assertEquals(0.4, wdAroundN1(stepAt(0, -12)), 1e-6);
    }

    @Test
    void pointAtTheCentreWeighsOnlyAngles() {
        assertEquals(0.0, wdAroundN1(stepAt(0, 0)), 1e-6);
    }
}
