package io.github.stpiwc.stp;

import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.geo.Planar;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.network.RoadNode;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;

/**
 * Collects the candidate segments of an STP window (spec section 5): those that meet the window
 * (or, in the thesis's {@link CandidateRule#ENDPOINTS} mode, lie in it with both ends), doubling an
 * empty window about its centre up to {@link StpParameters#growIfEmpty()} times.
 */
public final class CandidateCollector {

    private final RoadNetwork network;
    private final StpParameters parameters;

    public CandidateCollector(RoadNetwork network, StpParameters parameters) {
        this.network = network;
        this.parameters = parameters;
    }

    /** The candidates of the window, grown until one is found or the growth limit is reached. */
    public Candidates collect(StpWindow window) {
        StpWindow w = window;
        List<RoadEdge> found = collectOnce(w);
        while (found.isEmpty() && w.growths() < parameters.growIfEmpty()) {
            w = w.doubled();
            found = collectOnce(w);
        }
        return new Candidates(w, found);
    }

    private List<RoadEdge> collectOnce(StpWindow w) {
        Collector c = new Collector(w, parameters.rule());
        network.visitSegments(w.minLonDeg(), w.minLatDeg(), w.maxLonDeg(), w.maxLatDeg(), parameters.index(), c);
        return c.found;
    }

    private static final class Collector implements Consumer<RoadEdge> {
        private final StpWindow w;
        private final LocalFrame f;
        private final CandidateRule rule;
        final List<RoadEdge> found = new ArrayList<>(8);

        Collector(StpWindow w, CandidateRule rule) {
            this.w = w;
            this.f = w.frame();
            this.rule = rule;
        }

        @Override
        public void accept(RoadEdge e) {
            RoadNode a = e.first();
            RoadNode b = e.second();
            double ax = f.x(a.lonDeg());
            double ay = f.y(a.latDeg());
            double bx = f.x(b.lonDeg());
            double by = f.y(b.latDeg());
            boolean in = rule == CandidateRule.ENDPOINTS
                    ? w.contains(ax, ay) && w.contains(bx, by)
                    : Planar.segmentIntersectsRect(ax, ay, bx, by,
                            -w.halfWidthM(), -w.halfHeightM(), w.halfWidthM(), w.halfHeightM());
            if (in) {
                found.add(e);
            }
        }
    }
}
