package io.github.stpiwc.tp;

import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.geo.Planar;
import io.github.stpiwc.iwc.LastHeading;
import io.github.stpiwc.iwc.Variant;
import io.github.stpiwc.matching.MatchStatus;
import io.github.stpiwc.matching.MatchedPoint;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.network.RoadNode;
import io.github.stpiwc.stp.StpParameters;
import io.github.stpiwc.stp.StpWindow;
import io.github.stpiwc.trajectory.GpsFix;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * TP, the topology-aware strategy: a hidden Markov model over directed road candidates, decoded
 * with Viterbi. Where the thesis's variants judge each point alone, TP adds what the network knows:
 * <ul>
 *   <li>states: each segment within {@link TpParameters#radiusM()} of a fix, once per direction it
 *       may be driven in (oneways respected);</li>
 *   <li>per-point score: the IWC terms as log-likelihoods, −½(d/σ)² for the distance d and
 *       −κ·(1 − cos a) for the angle a between the heading and the direction of travel;</li>
 *   <li>transition: −|route − straight| / β, the driving distance between the two candidates
 *       against the straight distance of the fixes, a U-turn inside a segment charged
 *       {@link TpParameters#uTurnPenaltyM()}; the STP ellipse of the two fixes bounds what is
 *       reachable (route ≤ 2L + 2·radius, L its semi-major axis), beyond it a transition is
 *       impossible.</li>
 * </ul>
 * Online (lag 0-2), a point is decided when {@code lag} more points have arrived, from the best
 * path at that moment; offline, every point is decided from the best path over the whole trip. A
 * time gap, or a point that no candidate of the previous one can reach, restarts the path (counted
 * by {@link #restarts()}); a fix with no candidate is reported unmatched and the path goes on
 * around it. Not thread-safe: one instance per trip.
 */
public final class TopologyMatcher {

    private final RoadNetwork network;
    private final TpParameters p;
    private final StpParameters stp;
    private final RoadRouter router;
    private final ArrayDeque<Layer> pending = new ArrayDeque<>();
    private Layer last;
    private GpsFix previousFix;
    private final LastHeading heading = new LastHeading();
    private int received;
    private int restarts;

    /**
     * @param network the road network
     * @param tp      the strategy's parameters
     * @param stp     the STP parameters whose window bounds the reachable distance
     */
    public TopologyMatcher(RoadNetwork network, TpParameters tp, StpParameters stp) {
        this.network = network;
        this.p = tp;
        this.stp = stp;
        this.router = new RoadRouter(network);
    }

    /** Times the path was restarted by a gap in time or in the network (the first start not counted). */
    public int restarts() {
        return restarts;
    }

    /**
     * A directed candidate: travel on {@code edge} in way order or against it, at fraction t from
     * entry; {@code frame} and {@code headingRad} are those of the fix it was found for.
     */
    private record State(RoadEdge edge, boolean wayOrder, double t, double distanceM, double emission,
                         LocalFrame frame, double headingRad) {
        RoadNode entry() {
            return wayOrder ? edge.first() : edge.second();
        }

        RoadNode exit() {
            return wayOrder ? edge.second() : edge.first();
        }
    }

    /** A fix that brought no new observation: it takes the match of the fix it stayed near. */
    private record Follower(GpsFix fix, int index, long nanos) {
    }

    /** The states of one fix and the best path into each. */
    private static final class Layer {
        final GpsFix fix;
        final int index;
        final State[] states;
        final double[] score;
        final int[] back;
        final Layer prev;
        long nanos;
        int decided = -1;
        boolean released;
        /** Later fixes that stayed within the minimum move of this one: they share its match. */
        final List<Follower> followers = new ArrayList<>(0);

        Layer(GpsFix fix, int index, State[] states, double[] score, int[] back, Layer prev) {
            this.fix = fix;
            this.index = index;
            this.states = states;
            this.score = score;
            this.back = back;
            this.prev = prev;
        }

        int best() {
            int b = 0;
            for (int i = 1; i < score.length; i++) {
                if (score[i] > score[b]) {
                    b = i;
                }
            }
            return b;
        }
    }

    /** Takes the next fix; returns the points decided by it, in trip order (none while they wait). */
    public List<MatchedPoint> update(GpsFix fix) {
        long t0 = System.nanoTime();
        int index = received++;
        Layer leader = pending.isEmpty() ? last : pending.peekLast();
        if (leader != null && leader.states.length > 0 && leader.fix.secondsTo(fix) <= p.maxGapS()
                && LocalFrame.distanceM(leader.fix.latDeg(), leader.fix.lonDeg(), fix.latDeg(), fix.lonDeg())
                < p.minMoveM()) {
            // no new observation (Newson and Krumm: GPS error at a stop is not independent)
            Follower f = new Follower(fix, index, System.nanoTime() - t0);
            if (leader.released) {
                return List.of(pointOf(leader, nearer(f.fix, leader, null), f.fix, f.index, f.nanos));
            }
            leader.followers.add(f);
            return List.of();
        }
        heading.update(previousFix, fix);
        double moved = previousFix == null ? 0 : LocalFrame.distanceM(previousFix.latDeg(), previousFix.lonDeg(),
                fix.latDeg(), fix.lonDeg());
        State[] states = candidates(fix, moved);
        Layer layer;
        if (states.length == 0) {
            layer = new Layer(fix, index, states, new double[0], new int[0], null);
        } else {
            layer = step(fix, index, states);
        }
        previousFix = fix;
        if (states.length > 0) {
            last = layer;
        }
        pending.addLast(layer);
        if (!p.offline() && states.length > 0) {
            decideBack(layer, index - p.lag());
        }
        List<MatchedPoint> decided = release(index - (p.offline() ? Integer.MAX_VALUE / 2 : p.lag()));
        layer.nanos = System.nanoTime() - t0;
        return decided;
    }

    /** Decides every point still waiting, from the best path over what has arrived. */
    public List<MatchedPoint> finish() {
        Layer tail = pending.peekLast();
        if (tail != null && !tail.followers.isEmpty()) {
            // the trip's last fix always counts as an observation: nothing follows to place it
            Follower f = tail.followers.remove(tail.followers.size() - 1);
            State[] states = candidates(f.fix, LocalFrame.distanceM(tail.fix.latDeg(), tail.fix.lonDeg(),
                    f.fix.latDeg(), f.fix.lonDeg()));
            Layer end = states.length == 0 ? new Layer(f.fix, f.index, states, new double[0], new int[0], null)
                    : step(f.fix, f.index, states);
            end.nanos = f.nanos;
            if (end.states.length > 0) {
                last = end;
            }
            pending.addLast(end);
        }
        if (last != null) {
            decideBack(last, Integer.MAX_VALUE);
        }
        return release(Integer.MAX_VALUE);
    }

    private Layer step(GpsFix fix, int index, State[] states) {
        int n = states.length;
        double[] score = new double[n];
        int[] back = new int[n];
        Layer prev = last;
        boolean restart = prev == null;
        if (!restart) {
            double dt = prev.fix.secondsTo(fix);
            restart = dt > p.maxGapS() || !transit(prev, fix, states, score, back);
        }
        if (restart) {
            if (prev != null) {
                restarts++;
                decideBack(prev, Integer.MAX_VALUE);
            }
            for (int i = 0; i < n; i++) {
                score[i] = states[i].emission;
                back[i] = -1;
            }
            prev = null;
        }
        return new Layer(fix, index, states, score, back, prev);
    }

    /** The Viterbi step from the previous layer; false when no state can be reached. */
    private boolean transit(Layer prev, GpsFix fix, State[] states, double[] score, int[] back) {
        double straight = LocalFrame.distanceM(prev.fix.latDeg(), prev.fix.lonDeg(), fix.latDeg(), fix.lonDeg());
        double bound = reachableM(prev.fix, fix);
        Arrays.fill(score, Double.NEGATIVE_INFINITY);
        Arrays.fill(back, -1);
        double bestPrev = Double.NEGATIVE_INFINITY;
        for (double s : prev.score) {
            bestPrev = Math.max(bestPrev, s);
        }
        for (int a = 0; a < prev.states.length; a++) {
            if (prev.score[a] < bestPrev - PRUNE) {
                continue;
            }
            State from = prev.states[a];
            double toExit = (1 - from.t) * router.lengthM(from.edge);
            boolean searched = false;
            for (int b = 0; b < states.length; b++) {
                State to = states[b];
                double route;
                if (to.edge == from.edge) {
                    route = to.wayOrder == from.wayOrder
                            ? Math.abs(to.t - from.t) * router.lengthM(to.edge)
                            : Math.abs(position(to) - position(from)) * router.lengthM(to.edge) + p.uTurnPenaltyM();
                } else {
                    if (!searched) {
                        router.searchFrom(from.exit().index(), Math.max(0, bound - toExit));
                        searched = true;
                    }
                    route = toExit + router.distanceM(to.entry().index()) + to.t * router.lengthM(to.edge);
                }
                if (route > bound) {
                    continue;
                }
                double s = prev.score[a] - Math.abs(route - straight) / p.betaM() + to.emission;
                if (s > score[b]) {
                    score[b] = s;
                    back[b] = a;
                }
            }
        }
        double best = Double.NEGATIVE_INFINITY;
        for (double s : score) {
            best = Math.max(best, s);
        }
        if (best == Double.NEGATIVE_INFINITY) {
            return false;
        }
        for (int b = 0; b < score.length; b++) {
            score[b] -= best; // keep the best path at 0 so that scores never drift
        }
        return true;
    }

    /** Paths more than this below the best are not extended [log-likelihood]. */
    private static final double PRUNE = 30;

    /** Way-order position of a state on its segment, from 0 at the first node to 1 at the second. */
    private static double position(State s) {
        return s.wayOrder ? s.t : 1 - s.t;
    }

    /**
     * The farthest driving distance between candidates of two fixes: the STP ellipse bounds the
     * vehicle's own path by its major axis 2L, and each candidate lies up to the radius off its fix.
     */
    private double reachableM(GpsFix a, GpsFix b) {
        double dt = a.secondsTo(b);
        if (!(dt > 0)) {
            return 2 * stp.minDistanceM() + 2 * p.radiusM();
        }
        return 2 * StpWindow.between(a, b, stp).semiMajorM() + 2 * p.radiusM();
    }

    private State[] candidates(GpsFix fix, double movedM) {
        LocalFrame f = LocalFrame.at(fix.latDeg(), fix.lonDeg());
        double r = p.radiusM();
        double dLat = r / LocalFrame.METRES_PER_DEG_LAT;
        double dLon = r / f.metresPerDegLon();
        List<State> out = new ArrayList<>();
        double headingRad = heading.rad();
        double kappa = Double.isNaN(headingRad) ? 0 : p.headingWeight() * Math.min(1, movedM / HEADING_FULL_WEIGHT_M);
        double hx = Math.cos(headingRad);
        double hy = Math.sin(headingRad);
        network.visitSegments(fix.lonDeg() - dLon, fix.latDeg() - dLat, fix.lonDeg() + dLon, fix.latDeg() + dLat,
                stp.index(), e -> {
                    double ax = f.x(e.first().lonDeg());
                    double ay = f.y(e.first().latDeg());
                    double bx = f.x(e.second().lonDeg());
                    double by = f.y(e.second().latDeg());
                    double d = Planar.pointSegmentDistance(0, 0, ax, ay, bx, by);
                    if (d > r) {
                        return;
                    }
                    double vx = bx - ax;
                    double vy = by - ay;
                    double len2 = vx * vx + vy * vy;
                    double t = len2 == 0 ? 0 : Math.max(0, Math.min(1, -(ax * vx + ay * vy) / len2));
                    double distanceTerm = -0.5 * (d / p.sigmaM()) * (d / p.sigmaM());
                    // cos of the angle a to the heading in way order, as the dot product of the unit
                    // heading with the segment: against way order it is the opposite
                    double cosInWayOrder = len2 == 0 ? Math.cos(Planar.angleToRoad(headingRad, 0, true))
                            : (hx * vx + hy * vy) / Math.sqrt(len2);
                    for (int dir = 0; dir < 2; dir++) {
                        boolean wayOrder = dir == 0;
                        if (!RoadRouter.canDrive(e, wayOrder)) {
                            continue;
                        }
                        double cos = wayOrder ? cosInWayOrder : -cosInWayOrder;
                        double headingTerm = Double.isNaN(headingRad) ? 0 : -kappa * (1 - cos);
                        out.add(new State(e, wayOrder, wayOrder ? t : 1 - t, d, distanceTerm + headingTerm, f,
                                headingRad));
                    }
                });
        return out.toArray(new State[0]);
    }

    /** A fix that moved less than this from the previous one gives its heading proportionally less weight [m]. */
    private static final double HEADING_FULL_WEIGHT_M = 5;

    /** Fixes every undecided layer of the chain ending at {@code from} whose index is at most {@code upTo}. */
    private static void decideBack(Layer from, int upTo) {
        int state = from.best();
        for (Layer l = from; l != null; l = l.prev) {
            if (l.index <= upTo) {
                if (l.decided >= 0) {
                    break;
                }
                l.decided = state;
            }
            state = l.back[state];
            if (state < 0) {
                break;
            }
        }
    }

    /** Emits, in order, the waiting points that are decided (or have no candidate) up to {@code upTo}. */
    private List<MatchedPoint> release(int upTo) {
        List<MatchedPoint> out = new ArrayList<>(2);
        while (!pending.isEmpty()) {
            Layer l = pending.peekFirst();
            if (l.states.length > 0 && l.decided < 0) {
                if (l.index > upTo) {
                    break;
                }
                // not reached by any later path (its chain was cut): take its own best
                l.decided = l.best();
            }
            if (l.states.length == 0 && l.index > upTo) {
                break;
            }
            pending.pollFirst();
            l.released = true;
            out.add(pointOf(l, l.fix, l.index, l.nanos));
            if (!l.followers.isEmpty()) {
                State next = nextState();
                for (Follower f : l.followers) {
                    out.add(pointOf(l, nearer(f.fix, l, next), f.fix, f.index, f.nanos));
                }
                l.followers.clear();
            }
        }
        return out;
    }

    /** The state of the next waiting fix with candidates: decided, or the best so far; null if none. */
    private State nextState() {
        for (Layer n : pending) {
            if (n.states.length > 0) {
                return n.states[n.decided >= 0 ? n.decided : n.best()];
            }
        }
        return null;
    }

    /**
     * The state a follower takes: its leader's, or the next fix's when the follower lies nearer to
     * that segment (it stayed near its leader but may have crossed a node on the way on).
     */
    private static State nearer(GpsFix fix, Layer leader, State next) {
        State own = leader.states[leader.decided];
        if (next == null || next.edge == own.edge) {
            return own;
        }
        LocalFrame f = LocalFrame.at(fix.latDeg(), fix.lonDeg());
        double dOwn = RoadNetwork.distanceM(f, fix.latDeg(), fix.lonDeg(), own.edge);
        double dNext = RoadNetwork.distanceM(f, fix.latDeg(), fix.lonDeg(), next.edge);
        return dNext < dOwn ? next : own;
    }

    /** The match of a layer's own fix. */
    private MatchedPoint pointOf(Layer l, GpsFix fix, int index, long nanos) {
        if (l.states.length == 0) {
            return new MatchedPoint(fix, index - 2, Variant.TP, MatchStatus.NO_CANDIDATE, 0, null, null, null,
                    Double.NaN, Double.NaN, Double.NaN, Double.NaN, Double.NaN, nanos);
        }
        return pointOf(l, l.states[l.decided], fix, index, nanos);
    }

    /** The match of a fix to a state of layer l (its own, or one a follower takes). */
    private static MatchedPoint pointOf(Layer l, State s, GpsFix fix, int index, long nanos) {
        int j = index - 2;
        double d = fix == l.fix ? s.distanceM : RoadNetwork.distanceM(LocalFrame.at(fix.latDeg(), fix.lonDeg()),
                fix.latDeg(), fix.lonDeg(), s.edge);
        return new MatchedPoint(fix, j, Variant.TP, MatchStatus.MATCHED, l.states.length, s.edge, s.entry(), s.exit(),
                l.decided >= 0 ? l.score[l.decided] : Double.NaN, d, angleOf(s), Double.NaN, Double.NaN, nanos);
    }

    /**
     * The angle a of a state to the heading of the fix it was found for (spec section 6) [rad], from
     * way order's: against it, π less. NaN when the heading is undefined. Only a chosen state's is
     * ever needed, so it is worked out here rather than for every candidate.
     */
    private static double angleOf(State s) {
        if (Double.isNaN(s.headingRad)) {
            return Double.NaN;
        }
        double vx = s.frame.x(s.edge.second().lonDeg()) - s.frame.x(s.edge.first().lonDeg());
        double vy = s.frame.y(s.edge.second().latDeg()) - s.frame.y(s.edge.first().latDeg());
        double inWayOrder = Planar.angleToRoad(s.headingRad, Math.atan2(vy, vx), true);
        return s.wayOrder ? inWayOrder : Math.PI - inWayOrder;
    }
}
