package io.github.stpiwc.tp;

import java.util.Arrays;

/**
 * The Viterbi algorithm over log-likelihoods, decoded online with a lag: each observation is a
 * {@link Column} of states holding the score of the best path into each state and the state before
 * it on that path. A column is decided when a later column's best path is traced back to it
 * ({@link #decideBack}); once decided it is never traced through again, so it lets go of the columns
 * before it and an online decoder holds only the last few. Knows nothing of roads: states are
 * numbers, the model's terms are given.
 */
public final class LagViterbi {

    private LagViterbi() {
    }

    /** The log-likelihood of moving from one state of the previous column to one of the next. */
    @FunctionalInterface
    public interface Transitions {
        /**
         * The transition term from state {@code from} to state {@code to} [log-likelihood];
         * {@link Double#NEGATIVE_INFINITY} when impossible. Asked for every {@code to} of one
         * {@code from} before the next {@code from}, so that work per {@code from} can be shared.
         */
        double logLikelihood(int from, int to);
    }

    /** The states of one observation and the best path into each. */
    public static final class Column {
        final int observation;
        final double[] score;
        final int[] back;
        Column prev;
        int decided = -1;

        Column(int observation, double[] score, int[] back, Column prev) {
            this.observation = observation;
            this.score = score;
            this.back = back;
            this.prev = prev;
        }

        /** The observation's index. */
        public int observation() {
            return observation;
        }

        /** The score of the best path into a state [log-likelihood]. */
        public double score(int state) {
            return score[state];
        }

        /** The state before {@code state} on the best path into it; -1 where a path starts. */
        public int back(int state) {
            return back[state];
        }

        /** The states of the column. */
        public int size() {
            return score.length;
        }

        /** The state chosen for the observation; -1 while undecided. */
        public int decided() {
            return decided;
        }

        /** The column before on the path; null where it starts, and once this column is decided. */
        public Column prev() {
            return prev;
        }

        /** The state with the best path into it; the lowest such on a tie. */
        public int best() {
            int b = 0;
            for (int i = 1; i < score.length; i++) {
                if (score[i] > score[b]) {
                    b = i;
                }
            }
            return b;
        }
    }

    /** A column that starts a path: each state's score is its emission. */
    public static Column start(int observation, double[] emission) {
        int[] back = new int[emission.length];
        Arrays.fill(back, -1);
        return new Column(observation, emission.clone(), back, null);
    }

    /**
     * The Viterbi step: for each state of the new observation, the best of (score of a previous
     * state + transition) + emission, the best path kept at 0 so that scores never drift. Previous
     * states more than {@code prune} below the best previous one are not extended.
     *
     * @return the new column, or null when no state can be reached from any previous one
     */
    public static Column extend(Column prev, int observation, double[] emission, Transitions transitions,
                                double prune) {
        int n = emission.length;
        double[] score = new double[n];
        int[] back = new int[n];
        Arrays.fill(score, Double.NEGATIVE_INFINITY);
        Arrays.fill(back, -1);
        double bestPrev = Double.NEGATIVE_INFINITY;
        for (double s : prev.score) {
            bestPrev = Math.max(bestPrev, s);
        }
        for (int a = 0; a < prev.score.length; a++) {
            if (prev.score[a] < bestPrev - prune) {
                continue;
            }
            for (int b = 0; b < n; b++) {
                double tr = transitions.logLikelihood(a, b);
                if (tr == Double.NEGATIVE_INFINITY) {
                    continue;
                }
                double s = prev.score[a] + tr + emission[b];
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
            return null;
        }
        for (int b = 0; b < n; b++) {
            score[b] -= best;
        }
        return new Column(observation, score, back, prev);
    }

    /**
     * Decides, along the best path into the best state of {@code from}, every undecided column
     * whose observation is at most {@code upTo}, stopping at the first decided one.
     */
    public static void decideBack(Column from, int upTo) {
        int state = from.best();
        Column c = from;
        while (c != null) {
            Column before = c.prev;
            if (c.observation <= upTo) {
                if (c.decided >= 0) {
                    break;
                }
                decide(c, state);
            }
            state = c.back[state];
            if (state < 0) {
                break;
            }
            c = before;
        }
    }

    /** Decides a column's state: no later trace goes past it, so it lets go of the columns before. */
    public static void decide(Column c, int state) {
        c.decided = state;
        c.prev = null;
    }

    /** A column as a snapshot restores it. */
    static Column restored(int observation, double[] score, int[] back, int decided) {
        Column c = new Column(observation, score, back, null);
        c.decided = decided;
        return c;
    }
}
