package io.github.stpiwc.eval;

import static io.github.stpiwc.Plane.fix;
import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.stpiwc.Plane;
import io.github.stpiwc.matching.SegmentChoice;
import io.github.stpiwc.network.Oneway;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.trajectory.GpsFix;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/**
 * The scores of spec section 11 on a hand-made map: the true route runs east along y = 0 over
 * nodes 1-2-3, then (after a break) on 5-6 at x = 1000; way 20 is a parallel road at y = 15, way 30
 * a perpendicular one at x = 50, way 40 a road far from the route.
 */
class RouteJudgeTest {

    private RoadNetwork n;
    private RouteJudge judge;

    @BeforeEach
    void layOut() {
        n = new Plane()
                .node(1, 0, 0).node(2, 100, 0).node(3, 200, 0)
                .node(5, 1000, 0).node(6, 1100, 0)
                .node(7, 0, 15).node(8, 100, 15)
                .node(9, 50, -100).node(10, 50, 100)
                .node(11, 500, 300).node(12, 600, 300)
                .way(10, Oneway.NO, 1, 2, 3).way(15, Oneway.NO, 5, 6)
                .way(20, Oneway.NO, 7, 8).way(30, Oneway.NO, 9, 10).way(40, Oneway.NO, 11, 12)
                .network();
        GroundTruth truth = new GroundTruth(Path.of("route.csv"), List.of(
                new GroundTruth.TrueSegment(0, 10, 1, 2), new GroundTruth.TrueSegment(1, 10, 2, 3),
                new GroundTruth.TrueSegment(2, 15, 5, 6)));
        judge = new RouteJudge(truth, n);
    }

    private RoadEdge way(long id) {
        return n.edges().stream().filter(e -> e.wayId() == id).findFirst().orElseThrow();
    }

    private Score scoreAt(double x, double y, RoadEdge chosen) {
        GpsFix f = fix(2, 2, x, y, 10);
        int t = judge.nearestTrueSegment(f);
        return judge.score(f, t, chosen);
    }

    @Test
    void pointOnATrueSegmentScoresTwo() {
        assertEquals(Score.POSITION, scoreAt(40, 3, way(10)));
    }

    @Test
    void trueSegmentCountsInEitherDirection() {
        GroundTruth reversed = new GroundTruth(Path.of("r.csv"), List.of(new GroundTruth.TrueSegment(0, 10, 2, 1)));
        RouteJudge j = new RouteJudge(reversed, n);
        GpsFix f = fix(2, 2, 40, 3, 10);
        assertEquals(Score.POSITION, j.score(f, j.nearestTrueSegment(f), way(10)));
    }

    @Test
    void parallelRoadScoresOne() {
        assertEquals(Score.DIRECTION, scoreAt(40, 8, way(20)));
    }

    @Test
    void perpendicularRoadScoresMinusOne() {
        assertEquals(Score.WRONG, scoreAt(48, 2, way(30)));
    }

    @Test
    void unmatchedPointScoresMinusOne() {
        assertEquals(Score.WRONG, scoreAt(40, 3, null));
    }

    @Test
    void pointFartherThan50mFromTheWholeRouteIsNotJudged() {
        assertEquals(-1, judge.nearestTrueSegment(fix(2, 2, 550, 290, 10)));
        assertEquals(-1, judge.nearestTrueSegment(fix(2, 2, 100, 51, 10)));
        assertEquals(1, judge.nearestTrueSegment(fix(2, 2, 150, 49, 10)));
    }

    @Test
    void routeWithABreakJudgesBothParts() {
        // the gap 200..1000 m is not route: a point in it is not judged; the far part still is
        assertEquals(-1, judge.nearestTrueSegment(fix(2, 2, 600, 0, 10)));
        assertEquals(Score.POSITION, scoreAt(1050, 2, way(15)));
    }

    /** A matcher's choice for one point, as the evaluator reads it. */
    private record Chosen(GpsFix fix, RoadEdge segment, long nanos) implements SegmentChoice {
    }

    @Test
    void evaluatorCountsJudgedUnjudgedAndUnmatched() {
        GpsFix[] fixes = {fix(2, 2, 40, 3, 10), fix(3, 3, 40, 8, 10), fix(4, 4, 550, 290, 10), fix(5, 5, 48, 2, 10)};
        int[] nearest = new int[6];
        for (GpsFix f : fixes) {
            nearest[f.index()] = judge.nearestTrueSegment(f);
        }
        RoadEdge[] chosen = {way(10), way(20), null, null};
        List<SegmentChoice> choices = new java.util.ArrayList<>();
        for (int i = 0; i < fixes.length; i++) {
            choices.add(new Chosen(fixes[i], chosen[i], 0));
        }
        VariantScore s = Evaluator.score("t", "x", judge, nearest, choices, new java.util.ArrayList<>());
        assertEquals(3, s.judged());
        assertEquals(1, s.unjudged());
        assertEquals(2, s.unmatched());
        assertEquals(1, s.position());
        assertEquals(1, s.direction());
        assertEquals(1, s.wrong());
        assertEquals(100.0 / 3, s.goodnessPct(), 1e-9);
        assertEquals(200.0 / 3, s.directionPct(), 1e-9);
    }
}
