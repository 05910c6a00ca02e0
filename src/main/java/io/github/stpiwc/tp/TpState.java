package io.github.stpiwc.tp;

import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.matching.MatcherState;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.trajectory.GpsFix;
import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;

/**
 * The online state of TP for one trip, as a value: the fixes still waiting for a decision and the
 * last one used, each with its states (segments by index), and the Viterbi columns their paths
 * still reach. Online (lag 0-2) it holds a few layers; offline every layer not yet decided.
 *
 * @param layers       the waiting layers in trip order, then the last layer used if it no longer waits
 * @param waiting      how many of {@code layers} are waiting
 * @param last         position of the last layer with states in {@code layers}; -1 when none
 * @param columns      the Viterbi columns reachable from the layers
 * @param previousFix  the last fix used (not a follower); null before the first
 * @param headingRad   the heading after it [rad]; NaN while undefined
 * @param received     fixes taken so far
 * @param restarts     times the path was restarted
 * @param lastEdge     the segment of the last match given out (where the next route leg starts); -1
 *                     before the first
 * @param lastWayOrder its direction of travel
 * @param lastT        its position from the node entered
 * @param lastFix      its fix; null before the first
 */
record TpState(LayerState[] layers, int waiting, int last, ColumnState[] columns, GpsFix previousFix,
               double headingRad, int received, int restarts, int lastEdge, boolean lastWayOrder, double lastT,
               GpsFix lastFix) implements MatcherState {

    /**
     * One layer: its fix, its states as arrays, its column, and its followers.
     *
     * @param column position of its column in {@link TpState#columns}; -1 without states
     */
    record LayerState(GpsFix fix, int index, int[] edge, boolean[] wayOrder, double[] t, double[] distanceM,
                      double[] emission, double headingRad, int column, boolean released, GpsFix[] followerFix,
                      int[] followerIndex) implements java.io.Serializable {
    }

    /**
     * One Viterbi column.
     *
     * @param prev position of the column before in {@link TpState#columns}; -1 when none
     */
    record ColumnState(int observation, double[] score, int[] back, int decided, int prev)
            implements java.io.Serializable {
    }

    @Override
    public Strategy strategy() {
        return Strategy.TP;
    }

    /** The state of a matcher. */
    static TpState of(TopologyMatcher m) {
        List<TopologyMatcher.Layer> layers = new ArrayList<>(m.pending());
        int waiting = layers.size();
        TopologyMatcher.Layer lastLayer = m.last();
        int last = -1;
        if (lastLayer != null) {
            last = layers.indexOf(lastLayer);
            if (last < 0) {
                layers.add(lastLayer);
                last = layers.size() - 1;
            }
        }
        Map<LagViterbi.Column, Integer> ids = new IdentityHashMap<>();
        List<LagViterbi.Column> columns = new ArrayList<>();
        for (TopologyMatcher.Layer l : layers) {
            for (LagViterbi.Column c = l.column; c != null && !ids.containsKey(c); c = c.prev()) {
                ids.put(c, columns.size());
                columns.add(c);
            }
        }
        ColumnState[] cs = new ColumnState[columns.size()];
        for (int i = 0; i < cs.length; i++) {
            LagViterbi.Column c = columns.get(i);
            cs[i] = new ColumnState(c.observation, c.score.clone(), c.back.clone(), c.decided,
                    c.prev() == null ? -1 : ids.get(c.prev()));
        }
        LayerState[] ls = new LayerState[layers.size()];
        for (int i = 0; i < ls.length; i++) {
            TopologyMatcher.Layer l = layers.get(i);
            int n = l.states.length;
            int[] edge = new int[n];
            boolean[] wayOrder = new boolean[n];
            double[] t = new double[n];
            double[] d = new double[n];
            double[] e = new double[n];
            double h = Double.NaN;
            for (int k = 0; k < n; k++) {
                DirectedCandidate s = l.states[k];
                edge[k] = s.edge().index();
                wayOrder[k] = s.wayOrder();
                t[k] = s.t();
                d[k] = s.distanceM();
                e[k] = s.emission();
                h = s.headingRad();
            }
            GpsFix[] ff = new GpsFix[l.followers.size()];
            int[] fi = new int[ff.length];
            for (int k = 0; k < ff.length; k++) {
                ff[k] = l.followers.get(k).fix();
                fi[k] = l.followers.get(k).index();
            }
            ls[i] = new LayerState(l.fix, l.index, edge, wayOrder, t, d, e, h,
                    l.column == null ? -1 : ids.get(l.column), l.released, ff, fi);
        }
        TopologyMatcher.LastMatch lm = m.lastMatch();
        return new TpState(ls, waiting, last, cs, m.previousFix(), m.headingRad(), m.received(), m.restarts(),
                lm == null ? -1 : lm.edge().index(), lm != null && lm.wayOrder(), lm == null ? 0 : lm.t(),
                lm == null ? null : lm.fix());
    }

    /** Puts this state into a fresh matcher on the same network. */
    void restoreInto(TopologyMatcher m) {
        LagViterbi.Column[] cols = new LagViterbi.Column[columns.length];
        for (int i = 0; i < cols.length; i++) {
            ColumnState c = columns[i];
            cols[i] = LagViterbi.restored(c.observation(), c.score().clone(), c.back().clone(), c.decided());
        }
        for (int i = 0; i < cols.length; i++) {
            if (columns[i].prev() >= 0) {
                cols[i].prev = cols[columns[i].prev()];
            }
        }
        List<RoadEdge> edges = m.network().edges();
        List<TopologyMatcher.Layer> restored = new ArrayList<>(layers.length);
        for (LayerState l : layers) {
            LocalFrame frame = LocalFrame.at(l.fix().latDeg(), l.fix().lonDeg());
            DirectedCandidate[] states = new DirectedCandidate[l.edge().length];
            for (int k = 0; k < states.length; k++) {
                states[k] = new DirectedCandidate(edges.get(l.edge()[k]), l.wayOrder()[k], l.t()[k],
                        l.distanceM()[k], l.emission()[k], frame, l.headingRad());
            }
            TopologyMatcher.Layer layer = new TopologyMatcher.Layer(l.fix(), l.index(), states,
                    l.column() < 0 ? null : cols[l.column()]);
            layer.released = l.released();
            for (int k = 0; k < l.followerFix().length; k++) {
                layer.followers.add(new TopologyMatcher.Follower(l.followerFix()[k], l.followerIndex()[k]));
            }
            restored.add(layer);
        }
        m.restoreFrom(restored.subList(0, waiting), last < 0 ? null : restored.get(last), previousFix, headingRad,
                received, restarts, lastEdge < 0 ? null
                        : new TopologyMatcher.LastMatch(edges.get(lastEdge), lastWayOrder, lastT, lastFix));
    }
}
