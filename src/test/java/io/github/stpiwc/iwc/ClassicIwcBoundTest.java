package io.github.stpiwc.iwc;

import static io.github.stpiwc.Plane.fix;
import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.stpiwc.Plane;
import io.github.stpiwc.network.Oneway;
import io.github.stpiwc.network.RoadNetwork;
import java.util.Random;
import org.junit.jupiter.api.RepeatedTest;
import org.junit.jupiter.api.RepetitionInfo;

/** Weighing a huge window best bound first chooses exactly what weighing every candidate does. */
class ClassicIwcBoundTest {

    @RepeatedTest(20)
    void boundedChoiceEqualsTheExhaustiveOne(RepetitionInfo r) {
        Random rnd = new Random(r.getCurrentRepetition());
        Plane plane = new Plane();
        int k = 150 + rnd.nextInt(150);
        for (int i = 0; i < k; i++) {
            double x = rnd.nextGaussian() * 80;
            double y = rnd.nextGaussian() * 80;
            double len = 5 + rnd.nextDouble() * 60;
            double t = rnd.nextDouble() * Math.PI;
            plane.node(2L * i + 1, x, y).node(2L * i + 2, x + len * Math.cos(t), y + len * Math.sin(t));
            plane.way(1000 + rnd.nextInt(50), rnd.nextInt(4) == 0 ? Oneway.FORWARD : Oneway.NO, 2L * i + 1, 2L * i + 2);
        }
        RoadNetwork n = plane.network();
        StepGeometry g = Steps.allSegments(n, fix(0, 0, -20, 1, 10), fix(1, 1, -10, 2, 10), fix(2, 2, 0, 2.5, 10));
        Choice bounded = CandidateScorer.of(Variant.IWC, IwcParameters.defaults()).choose(g);

        NormalizedWeights w = new NormalizedWeights(g, 0.1, 0.05);
        int best = -1;
        double bestWeight = 0;
        for (int i = 0; i < g.size(); i++) {
            int end = g.aheadEnd(i);
            double weight = w.weight(i, WeightCircles.distanceWeight(g, g.endX(i, end), g.endY(i, end)));
            if (WeightCircles.beats(g, i, weight, best, bestWeight, false)) {
                best = i;
                bestWeight = weight;
            }
        }
        assertEquals(best, bounded.candidate());
        assertEquals(bestWeight, bounded.score(), 0);
    }
}
