package io.github.stpiwc.report;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.matching.MatchResult;
import io.github.stpiwc.matching.MatchedPoint;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.trajectory.GpsFix;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;

/** The report draws the roads near the trip, not the whole map, and always the chosen segments. */
class NetworkClipTest {

    private final RecordedTrip t = RecordedTrip.track51();

    @Test
    void keepsTheSegmentsNearTheTripAndDropsTheFarOnes() {
        double marginM = 100;
        NetworkClip clip = NetworkClip.of(t.network, t.trip, t.results.values(), marginM);
        LocalFrame f = clip.frame();
        double[] box = tripBox(f);
        Set<RoadEdge> kept = new HashSet<>(clip.edges());
        Set<RoadEdge> chosen = chosen(t.results.values());
        int inside = 0;
        for (RoadEdge e : t.network.edges()) {
            double x1 = f.x(e.first().lonDeg());
            double y1 = f.y(e.first().latDeg());
            double x2 = f.x(e.second().lonDeg());
            double y2 = f.y(e.second().latDeg());
            boolean endInBox = within(x1, y1, box, 0) || within(x2, y2, box, 0);
            boolean boxesApart = Math.max(x1, x2) < box[0] - marginM - 1 || Math.min(x1, x2) > box[2] + marginM + 1
                    || Math.max(y1, y2) < box[1] - marginM - 1 || Math.min(y1, y2) > box[3] + marginM + 1;
            if (endInBox) {
                inside++;
                assertTrue(kept.contains(e), "kept: " + e);
            }
            if (boxesApart && !chosen.contains(e)) {
                assertTrue(!kept.contains(e), "dropped: " + e);
            }
        }
        assertTrue(inside > 1000, "the trip's box holds many segments: " + inside);
        assertTrue(clip.edges().size() < t.network.edges().size(), "some segments are dropped");
        assertTrue(kept.containsAll(chosen));
    }

    @Test
    void aWiderMarginKeepsMore() {
        int narrow = NetworkClip.of(t.network, t.trip, List.of(), 0).edges().size();
        int wide = NetworkClip.of(t.network, t.trip, List.of(), 2000).edges().size();
        assertTrue(narrow < wide, narrow + " < " + wide);
        assertEquals(t.network.edges().size(), wide);
    }

    @Test
    void slotsNumberTheKeptSegmentsAndNodes() {
        NetworkClip clip = NetworkClip.of(t.network, t.trip, t.results.values(), 50);
        for (int i = 0; i < clip.edges().size(); i++) {
            RoadEdge e = clip.edges().get(i);
            assertEquals(i, clip.slotOf(e));
            assertEquals(e.first(), clip.nodes().get(clip.slotOf(e.first())));
            assertEquals(e.second(), clip.nodes().get(clip.slotOf(e.second())));
        }
        assertEquals(t.network.edges().size(), clip.segmentsInMap());
    }

    @Test
    void refusesANegativeMargin() {
        assertThrows(IllegalArgumentException.class, () -> new HtmlReport(-1));
    }

    private double[] tripBox(LocalFrame f) {
        double[] b = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY,
            Double.NEGATIVE_INFINITY};
        for (GpsFix p : t.trip.fixes()) {
            b[0] = Math.min(b[0], f.x(p.lonDeg()));
            b[1] = Math.min(b[1], f.y(p.latDeg()));
            b[2] = Math.max(b[2], f.x(p.lonDeg()));
            b[3] = Math.max(b[3], f.y(p.latDeg()));
        }
        return b;
    }

    private static boolean within(double x, double y, double[] box, double m) {
        return x >= box[0] - m && x <= box[2] + m && y >= box[1] - m && y <= box[3] + m;
    }

    private static Set<RoadEdge> chosen(Iterable<MatchResult> results) {
        Set<RoadEdge> out = new HashSet<>();
        for (MatchResult r : results) {
            for (MatchedPoint p : r.points()) {
                if (p.segment() != null) {
                    out.add(p.segment());
                }
            }
        }
        return out;
    }
}
