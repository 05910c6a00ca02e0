package io.github.stpiwc.tp;

import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.geo.Planar;
import io.github.stpiwc.matching.MatchStatus;
import io.github.stpiwc.matching.MatchedPoint;
import io.github.stpiwc.matching.Matcher;
import io.github.stpiwc.matching.RouteLeg;
import io.github.stpiwc.matching.MatcherState;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.matching.TpDetail;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.stp.StpParameters;
import io.github.stpiwc.trajectory.GpsFix;
import io.github.stpiwc.trajectory.LastHeading;
import java.util.ArrayList;
import java.util.List;

/**
 * TP, the topology-aware strategy: a hidden Markov model over directed road candidates, decoded
 * with Viterbi. Where the thesis's variants judge each point alone, TP adds what the network knows:
 * <ul>
 *   <li>states ({@link CandidateSearch}): each segment within {@link TpParameters#radiusM()} of a
 *       fix, once per direction it may be driven in;</li>
 *   <li>emission and transition ({@link TpProbabilities}): the IWC terms d and a as
 *       log-likelihoods, and the driving distance between two candidates against the straight
 *       distance of their fixes, a U-turn inside a segment charged {@link TpParameters#uTurnPenaltyM()},
 *       at a node {@link TpParameters#nodeUTurnM()}, a step back along a segment driven
 *       ({@link TpParameters#backStepM()}); a fix long after the one before it is weighed with
 *       {@link TpParameters#sparseSigmaM()};
 *       the STP ellipse of the two fixes bounds what is reachable;</li>
 *   <li>decoding ({@link LagViterbi}): online (lag 0-2) a point is decided when {@code lag} more
 *       points have arrived, from the best path at that moment; offline from the best path over the
 *       whole trip;</li>
 *   <li>stops ({@link StopFilter}): a fix that stays near the last one used is no observation: it
 *       takes that fix's segment, or one nearer it on the drive to the next fix;
 *       online, one that comes {@link TpParameters#maxWaitS()} after it has the waiting points
 *       decided on what has arrived, so a standing vehicle's points are not held back.</li>
 * </ul>
 * A point that no candidate of the previous one can reach restarts the path (counted by
 * {@link #restarts()}): what is reachable grows with the time gap, as far as the vehicle can drive in
 * it ({@link TpProbabilities#reachableM}), so a sparse sampling keeps its path; a fix with no
 * candidate is reported unmatched and the path goes on around it. Each match carries the road driven
 * to it from the match before ({@link io.github.stpiwc.matching.RouteLeg}).
 * <p>
 * Its parts, one job each: {@link LagDecoder} (the waiting layers and their decisions),
 * {@link DrivingTransitions} (the transition terms, by the router), {@link RouteLegs} (the road
 * between matches), {@link StopFilter} (fixes that follow another). Its state is the values they
 * hold ({@link TpState}): a layer is never changed, only replaced. The routing graph is the
 * network's, shared; a matcher's own heap is its state and its router's search buffers. Not
 * thread-safe: one instance per trip.
 */
public final class TopologyMatcher implements Matcher {

    /** Paths more than this below the best are not extended [log-likelihood]. */
    static final double PRUNE = 30;

    private final RoadNetwork network;
    private final TpParameters p;
    private final StpParameters stp;
    private final RoadRouter router;
    private final CandidateSearch search;
    private final TpProbabilities probabilities;
    private final StopFilter stops;
    private final LagDecoder decoder = new LagDecoder();
    private final RouteLegs legs;
    private GpsFix previousFix;
    /** The last fix taken, follower or not: the time gap that sets a fix's σ is from it. */
    private GpsFix lastReceived;
    private final LastHeading heading = new LastHeading();
    private int received;

    /**
     * @param network the road network
     * @param tp      the strategy's parameters
     * @param stp     the STP parameters whose window bounds the reachable distance
     */
    public TopologyMatcher(RoadNetwork network, TpParameters tp, StpParameters stp) {
        this.network = network;
        this.p = tp;
        this.stp = stp;
        this.router = new RoadRouter(network.routingGraph(), tp.nodeUTurnM(), tp.turnCostM());
        this.search = new CandidateSearch(network, tp, stp);
        this.probabilities = new TpProbabilities(tp);
        this.stops = new StopFilter(tp);
        this.legs = new RouteLegs(router, probabilities, stp);
    }

    @Override
    public Strategy strategy() {
        return Strategy.TP;
    }

    @Override
    public int restarts() {
        return decoder.restarts();
    }

    /** Takes the next fix; returns the points decided by it, in trip order (none while they wait). */
    @Override
    public List<MatchedPoint> update(GpsFix fix) {
        int index = received++;
        double gapS = lastReceived == null ? Double.NaN : lastReceived.secondsTo(fix);
        lastReceived = fix;
        Layer waitingLeader = decoder.newest();
        Layer leader = waitingLeader == null ? decoder.lastGivenOut() : waitingLeader;
        if (leader != null && leader.hasStates() && stops.follows(leader.fix, fix)) {
            if (waitingLeader == null) {
                return List.of(point(leader, leader, leader.decidedState(), fix, false, fix));
            }
            decoder.replaceNewest(leader.withFollower(new Layer.Follower(fix, index)));
            if (!p.offline() && leader.fix.secondsTo(fix) >= p.maxWaitS()) {
                // standing still since: no lag will fill, so the leader is decided on what has arrived
                decoder.decideBack(leader.index);
                return release(leader.index);
            }
            return List.of();
        }
        heading.update(previousFix, fix);
        double moved = previousFix == null ? 0 : LocalFrame.distanceM(previousFix.latDeg(), previousFix.lonDeg(),
                fix.latDeg(), fix.lonDeg());
        Layer layer = layerOf(fix, index, moved, gapS);
        previousFix = fix;
        decoder.add(layer);
        if (!p.offline() && layer.hasStates()) {
            decoder.decideBack(index - p.lag());
        }
        return release(index - (p.offline() ? Integer.MAX_VALUE / 2 : p.lag()));
    }

    /** Decides every point still waiting, from the best path over what has arrived. */
    @Override
    public List<MatchedPoint> finish() {
        Layer tail = decoder.newest();
        if (tail != null && tail.followers.length > 0) {
            // the trip's last fix always counts as an observation: nothing follows to place it
            Layer.Follower f = tail.followers[tail.followers.length - 1];
            decoder.replaceNewest(tail.withoutLastFollower());
            GpsFix before = tail.followers.length > 1 ? tail.followers[tail.followers.length - 2].fix() : tail.fix;
            decoder.add(layerOf(f.fix(), f.index(), LocalFrame.distanceM(tail.fix.latDeg(), tail.fix.lonDeg(),
                    f.fix().latDeg(), f.fix().lonDeg()), before.secondsTo(f.fix())));
        }
        decoder.decideBack(Integer.MAX_VALUE);
        return release(Integer.MAX_VALUE);
    }

    /**
     * The layer of a fix: its states, and with states a Viterbi step from the last layer, or a new
     * path where none of them can be reached from it.
     *
     * @param movedM how far the fix lies from the previous fix used [m]
     * @param gapS   the time since the fix taken before it [s]; NaN for the first
     */
    private Layer layerOf(GpsFix fix, int index, double movedM, double gapS) {
        double h = heading.rad();
        DirectedCandidate[] states = search.around(fix, h, movedM, gapS);
        if (states.length == 0) {
            return Layer.empty(fix, index);
        }
        double[] emission = new double[states.length];
        for (int i = 0; i < states.length; i++) {
            emission[i] = states[i].emission();
        }
        Layer prev = decoder.last();
        if (prev != null) {
            DrivingTransitions drives = new DrivingTransitions(router, probabilities, p.uTurnPenaltyM(), p.backStepM(),
                    stp, prev, fix, states);
            LagViterbi.Column column = LagViterbi.extend(prev.column, index, emission, drives, PRUNE);
            if (column != null) {
                return Layer.of(fix, index, h, states, column);
            }
            decoder.restart();
        }
        return Layer.of(fix, index, h, states, LagViterbi.start(index, emission));
    }

    /** Emits, in order, the waiting points that are decided (or have no candidate) up to {@code upTo}. */
    private List<MatchedPoint> release(int upTo) {
        List<MatchedPoint> out = new ArrayList<>(2);
        for (Layer l = decoder.giveOut(upTo); l != null; l = decoder.giveOut(upTo)) {
            if (!l.hasStates()) {
                out.add(point(l, l, null, l.fix, false, l.fix));
                continue;
            }
            out.add(point(l, l, l.decidedState(), l.fix, l.column.back(l.decided) < 0, l.fix));
            if (l.followers.length > 0) {
                Layer nextLayer = decoder.firstWithStates();
                DirectedCandidate own = l.decidedState();
                int[] way = onTheWay(l, nextLayer);
                RoadEdge[] edges = new RoadEdge[way.length];
                for (int i = 0; i < way.length; i++) {
                    edges[i] = network.edges().get(RouteLeg.segmentOf(way[i]));
                }
                for (Layer.Follower f : l.followers) {
                    int k = StopFilter.nearest(f.fix(), edges);
                    if (k == 0) {
                        out.add(point(l, l, own, f.fix(), false, f.fix()));
                        continue;
                    }
                    // a follower on the way on is driven to it within the next fix's window
                    DirectedCandidate s = k == way.length - 1 ? nextLayer.decidedOrBest()
                            : through(f.fix(), edges[k], RouteLeg.inWayOrderOf(way[k]));
                    out.add(point(l, nextLayer, s, f.fix(), false, nextLayer.fix));
                }
            }
        }
        return out;
    }

    /**
     * The directed segments a follower of layer l may lie on (the stop rule lets go where the fixes
     * settle nearer the road driven on): its leader's, then, in order, those the drive to the next
     * fix's state enters on the way, and the next fix's. Only the leader's when no fix with states
     * follows, or the next one lies on the same segment; the leader's and the next's while the next
     * is not decided, or when the drive between them is not found within their STP bound.
     */
    private int[] onTheWay(Layer l, Layer nextLayer) {
        DirectedCandidate own = l.decidedState();
        int ownDirected = RouteLeg.directed(own.segment(), own.wayOrder());
        DirectedCandidate next = nextLayer == null ? null : nextLayer.decidedOrBest();
        if (next == null || next.segment() == own.segment()) {
            return new int[] {ownDirected};
        }
        // the drive on is known only once the next fix is decided: online, its best state may still change
        int[] path = nextLayer.decided < 0 ? null
                : legs.pathBetween(own.segment(), own.wayOrder(), own.t(), l.fix, next, nextLayer.fix);
        int n = path == null ? 0 : path.length;
        int[] way = new int[n + 2];
        way[0] = ownDirected;
        if (n > 0) {
            System.arraycopy(path, 0, way, 1, n);
        }
        way[n + 1] = RouteLeg.directed(next.segment(), next.wayOrder());
        return way;
    }

    /** The state of a fix on a segment the drive passes through, in its direction of travel. */
    private static DirectedCandidate through(GpsFix fix, RoadEdge e, boolean wayOrder) {
        LocalFrame f = LocalFrame.at(fix.latDeg(), fix.lonDeg());
        double t = Planar.projectionFraction(0, 0, f.x(e.first().lonDeg()), f.y(e.first().latDeg()),
                f.x(e.second().lonDeg()), f.y(e.second().latDeg()));
        return new DirectedCandidate(e.index(), wayOrder, wayOrder ? t : 1 - t,
                RoadNetwork.distanceM(f, fix.latDeg(), fix.lonDeg(), e), Double.NaN);
    }

    private RoadEdge edge(DirectedCandidate s) {
        return network.edges().get(s.segment());
    }

    /**
     * The match of a fix: unmatched when its layer has no state, else to state s, with the road
     * driven to it from the last match given out. The one place TP makes a {@link MatchedPoint}.
     *
     * @param l         the layer of the fix, or the layer the follower {@code fix} follows
     * @param owner     the layer s is a state of (l, or the next layer for a follower that takes its state)
     * @param s         the state; null when l has no state
     * @param pathStart whether s starts a path of the Viterbi decoding
     * @param bounding  the fix whose STP window with the last match's bounds the drive to s
     */
    private MatchedPoint point(Layer l, Layer owner, DirectedCandidate s, GpsFix fix, boolean pathStart,
                               GpsFix bounding) {
        if (s == null) {
            return MatchedPoint.unmatched(fix, Strategy.TP, MatchStatus.NO_CANDIDATE, TpDetail.UNMATCHED);
        }
        RoadEdge e = edge(s);
        double d = fix == l.fix ? s.distanceM() : RoadNetwork.distanceM(LocalFrame.at(fix.latDeg(), fix.lonDeg()),
                fix.latDeg(), fix.lonDeg(), e);
        return MatchedPoint.matched(fix, Strategy.TP, l.states.length, e, s.wayOrder() ? e.first() : e.second(),
                s.wayOrder() ? e.second() : e.first(), l.decided >= 0 ? l.column.score(l.decided) : Double.NaN, d,
                new TpDetail(angleOf(e, s, owner), legs.legTo(s, bounding, pathStart)));
    }

    /**
     * The angle a of a state to the heading of the fix it was found for (spec section 6) [rad], from
     * way order's: against it, π less. NaN when the heading is undefined. Only a chosen state's is
     * ever needed, so it is worked out here rather than for every candidate.
     */
    private static double angleOf(RoadEdge e, DirectedCandidate s, Layer owner) {
        if (Double.isNaN(owner.headingRad)) {
            return Double.NaN;
        }
        LocalFrame f = LocalFrame.at(owner.fix.latDeg(), owner.fix.lonDeg());
        double vx = f.x(e.second().lonDeg()) - f.x(e.first().lonDeg());
        double vy = f.y(e.second().latDeg()) - f.y(e.first().latDeg());
        double inWayOrder = Planar.angleToRoad(owner.headingRad, Math.atan2(vy, vx), true);
        return s.wayOrder() ? inWayOrder : Math.PI - inWayOrder;
    }

    /** The state of the trip: the values the parts hold, the waiting layers shared, not copied. */
    @Override
    public MatcherState snapshot() {
        return new TpState(decoder.waiting(), decoder.lastGivenOut(), decoder.restarts(), previousFix, heading.rad(),
                received, lastReceived, legs.lastMatch());
    }

    @Override
    public void restore(MatcherState state) {
        if (!(state instanceof TpState s)) {
            throw new IllegalArgumentException("not a snapshot of " + Strategy.TP + ": " + state.strategy());
        }
        decoder.restore(s.waiting(), s.lastGivenOut(), s.restarts());
        previousFix = s.previousFix();
        heading.restore(s.headingRad());
        received = s.received();
        lastReceived = s.lastReceived();
        legs.restore(s.lastMatch());
    }
}
