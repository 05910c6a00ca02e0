package io.github.stpiwc.cli;

/** The exit codes of every command, as documented in README.md. */
public final class ExitCodes {

    /** Done. */
    public static final int OK = 0;
    /** An unexpected internal error (a bug: please report it). */
    public static final int INTERNAL = 1;
    /** The command line is wrong (unknown option, bad value). */
    public static final int USAGE = 2;
    /** An input file cannot be read as what it should be. */
    public static final int BAD_INPUT = 3;
    /** The output cannot be written. */
    public static final int OUTPUT = 4;
    /** The trip has fewer points than its strategies need: nothing to match. */
    public static final int NOTHING_TO_MATCH = 5;
    /** The run was made and its outputs written, but no strategy matched a single point (OSRM's NoMatch). */
    public static final int NO_MATCH = 6;

    private ExitCodes() {
    }
}
