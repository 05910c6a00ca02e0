package io.github.stpiwc.eval;

/** The thesis's score of one judged point (section 4.3, made mechanical by spec section 11). */
public enum Score {
    /** 2, "candidate includes position": the chosen segment is a segment of the true route. */
    POSITION(2),
    /** 1, "candidate includes direction": within 30° of the nearest true segment, undirected. */
    DIRECTION(1),
    /** -1, "wrong candidate", unmatched points included. */
    WRONG(-1);

    private final int value;

    Score(int value) {
        this.value = value;
    }

    /** 2, 1 or -1. */
    public int value() {
        return value;
    }
}
