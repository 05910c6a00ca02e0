package io.github.stpiwc.tp;

import static io.github.stpiwc.Plane.fix;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.Plane;
import io.github.stpiwc.matching.MatchedPoint;
import io.github.stpiwc.network.Oneway;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.stp.StpParameters;
import io.github.stpiwc.trajectory.GpsFix;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The online state and step of TP on hand-made roads. */
class TopologyMatcherTest {

    /**
     * A main road along y = 0 (way 1) and, 12 m north of it, a parallel road (way 2) that joins it
     * only through a long detour: node 3 to node 4 via (500, 300).
     */
    private static RoadNetwork parallelRoads() {
        return new Plane().node(1, -300, 0).node(2, 300, 0).node(3, -300, 12).node(4, 300, 12)
                .node(5, 0, 300).node(6, 600, 300)
                .way(1, Oneway.NO, 1, 2).way(2, Oneway.NO, 3, 4).way(3, Oneway.NO, 4, 6, 5)
                .network();
    }

    private static TopologyMatcher matcher(RoadNetwork n, int lag) {
        return new TopologyMatcher(n, TpParameters.defaults().withLag(lag), StpParameters.defaults());
    }

    @Test
    void onlineMatchIsDecidedExactlyLagPointsLater() {
        TopologyMatcher m = matcher(parallelRoads(), 2);
        List<Integer> decidedAt = new ArrayList<>();
        for (int i = 0; i < 10; i++) {
            for (MatchedPoint p : m.update(fix(i, i, -200 + 10 * i, 1, 10))) {
                assertEquals(i - 2, p.fix().index(), "point decided when two more have arrived");
                decidedAt.add(p.fix().index());
            }
        }
        List<MatchedPoint> rest = m.finish();
        assertEquals(List.of(8, 9), rest.stream().map(p -> p.fix().index()).toList());
        assertEquals(8, decidedAt.size());
    }

    @Test
    void everyPointIsMatchedTheFirstTwoIncluded() {
        TopologyMatcher m = matcher(parallelRoads(), 0);
        List<MatchedPoint> out = new ArrayList<>();
        for (int i = 0; i < 5; i++) {
            out.addAll(m.update(fix(i, i, -200 + 10 * i, 2, 10)));
        }
        out.addAll(m.finish());
        assertEquals(5, out.size());
        for (MatchedPoint p : out) {
            assertTrue(p.isMatched());
            assertEquals(1, p.segment().wayId());
        }
    }

    @Test
    void continuityKeepsTheMainRoadThroughADriftTowardsTheParallelOne() {
        // fixes drift to 7-8 m north for a few seconds: nearer the parallel road, which the network
        // reaches only by a long detour, so the offline path stays on the main road
        double[] y = {1, 1, 2, 7, 8, 8, 7, 2, 1, 1};
        TopologyMatcher m = matcher(parallelRoads(), TpParameters.FULL_LAG);
        List<MatchedPoint> out = new ArrayList<>();
        for (int i = 0; i < y.length; i++) {
            out.addAll(m.update(fix(i, i, -200 + 10 * i, y[i], 10)));
        }
        assertTrue(out.isEmpty(), "offline decides at the end");
        out.addAll(m.finish());
        for (MatchedPoint p : out) {
            assertEquals(1, p.segment().wayId(), "point " + p.fix().index());
        }
    }

    @Test
    void aLongTimeGapKeepsThePathWhenTheVehicleCouldHaveDrivenIt() {
        TopologyMatcher m = matcher(parallelRoads(), 2);
        for (int i = 0; i < 4; i++) {
            m.update(fix(i, i, -200 + 10 * i, 1, 10));
        }
        m.update(fix(4, 4 + 3600, -150, 1, 10));
        m.update(fix(5, 5 + 3600, -140, 1, 10));
        m.finish();
        assertEquals(0, m.restarts());
    }

    /** A U: east along y = 0 to x = 300, north to y = 150, back west; fixes at 10 m/s on the lower leg. */
    private static int restartsAfterTheTurn(double gapS) {
        RoadNetwork u = new Plane().node(1, 0, 0).node(2, 300, 0).node(3, 300, 150).node(4, 0, 150)
                .way(1, Oneway.NO, 1, 2, 3, 4).network();
        TopologyMatcher m = matcher(u, 2);
        for (int i = 0; i < 4; i++) {
            m.update(fix(i, i, 10 * i, 0, 10));
        }
        // (200, 150): 227 m straight from (30, 0), 520 m by road
        m.update(fix(4, 3 + gapS, 200, 150, 10));
        m.update(fix(5, 4 + gapS, 190, 150, 10));
        m.finish();
        return m.restarts();
    }

    @Test
    void aFixFartherByRoadThanTheVehicleCanDriveInTheGapRestartsThePath() {
        // 1 s: 2r + max(2L, min(40 m/s · 1 s, 3 · 227 m)) = 160 + 2 · 118.4 = 397 m < 520 m
        assertEquals(1, restartsAfterTheTurn(1));
        // 120 s: 160 + max(2 · 300, min(4,800, 680)) = 840 m >= 520 m: the path goes on
        assertEquals(0, restartsAfterTheTurn(120));
    }

    @Test
    void aFollowerBesideASegmentTheDriveCrossesIsMatchedToIt() {
        // east along y = 0: way 1 to x = 0, the 8 m way 2, way 3 on; the fix at x = 2.5 stays within
        // the minimum move of the one at x = -3, and lies 0.5 m from way 2, which the drive from the
        // leader's road (way 1) to the next fix's (way 3) enters on the way
        RoadNetwork n = new Plane().node(1, -300, 0).node(2, 0, 0).node(3, 8, 0).node(4, 300, 0)
                .way(1, Oneway.NO, 1, 2).way(2, Oneway.NO, 2, 3).way(3, Oneway.NO, 3, 4).network();
        double[] x = {-100, -90, -80, -70, -60, -50, -40, -30, -20, -10, -3, 2.5, 20, 30, 40, 50};
        TopologyMatcher m = matcher(n, TpParameters.FULL_LAG);
        List<MatchedPoint> out = new ArrayList<>();
        for (int i = 0; i < x.length; i++) {
            out.addAll(m.update(fix(i, i, x[i], 0.5, 10)));
        }
        out.addAll(m.finish());
        assertEquals(x.length, out.size());
        assertEquals(1, out.get(10).segment().wayId(), "the leader");
        assertEquals(2, out.get(11).segment().wayId(), "its follower");
        assertEquals(3, out.get(12).segment().wayId(), "the next fix");
    }

    /** Points given out while a car drives 10 fixes and then stands {@code standS} seconds, fix by fix. */
    private static List<Integer> givenOutWhileStanding(TpParameters tp, int standS) {
        TopologyMatcher m = new TopologyMatcher(parallelRoads(), tp, StpParameters.defaults());
        for (int i = 0; i < 10; i++) {
            m.update(fix(i, i, -200 + 10 * i, 1, 10));
        }
        List<Integer> out = new ArrayList<>();
        for (int i = 10; i < 10 + standS; i++) {
            // standing at (-110, 1), the fixes jittering by half a metre
            out.add(m.update(fix(i, i, -110 + 0.5 * (i % 2), 1, 0)).size());
        }
        return out;
    }

    @Test
    void aStandingVehiclesPointsAreGivenOutOnceTheLongestWaitHasPassed() {
        TpParameters tp = TpParameters.defaults();
        List<Integer> out = givenOutWhileStanding(tp, 700);
        // fix 9, at (-110, 1), is the last one used: points 8 and 9 and the fixes that follow 9 wait until
        // 600 s after it (fix 609), then come out together, and each standing fix after at once
        assertEquals(0, out.subList(0, 599).stream().mapToInt(Integer::intValue).sum(), "before the wait");
        assertEquals(2 + 600, out.get(599), "at 600 s: points 8 and 9 and fixes 10 to 609");
        for (int k = 600; k < out.size(); k++) {
            assertEquals(1, out.get(k), "then each standing fix at once: " + k);
        }
        List<Integer> forever = givenOutWhileStanding(tp.withMaxWait(Double.POSITIVE_INFINITY), 700);
        assertEquals(0, forever.stream().mapToInt(Integer::intValue).sum(), "without a longest wait, until it moves");
    }

    @Test
    void parkedCarStaysOnOneRoad() {
        // 60 fixes jittering by a metre around a point 4 m from the main road and 8 m from the other
        TopologyMatcher m = matcher(parallelRoads(), 2);
        List<MatchedPoint> out = new ArrayList<>();
        for (int i = 0; i < 5; i++) {
            out.addAll(m.update(fix(i, i, -100 + 10 * i, 1, 10)));
        }
        for (int i = 5; i < 65; i++) {
            out.addAll(m.update(fix(i, i, -50 + Math.sin(i), 4 + Math.cos(i), 0)));
        }
        out.addAll(m.finish());
        assertEquals(65, out.size());
        for (MatchedPoint p : out) {
            assertEquals(1, p.segment().wayId(), "point " + p.fix().index());
        }
    }

    @Test
    void onewayIsNotDrivenAgainstItsDirection() {
        // two oneway roads 10 m apart, one per direction; the car drives west along the middle
        RoadNetwork n = new Plane().node(1, -300, 0).node(2, 300, 0).node(3, 300, 10).node(4, -300, 10)
                .way(1, Oneway.FORWARD, 1, 2).way(2, Oneway.FORWARD, 3, 4).network();
        TopologyMatcher m = matcher(n, 2);
        List<MatchedPoint> out = new ArrayList<>();
        for (int i = 0; i < 8; i++) {
            GpsFix f = fix(i, i, 100 - 10 * i, 4, 10);
            out.addAll(m.update(f));
        }
        out.addAll(m.finish());
        for (MatchedPoint p : out) {
            assertEquals(2, p.segment().wayId(), "point " + p.fix().index());
        }
    }
}
