package io.github.stpiwc;

import java.nio.file.Path;

/**
 * Bad input: a file that cannot be read as what it should be. The message is one line naming the
 * file, the line (and column, for XML) where known, and the problem, as
 * {@code file:line:column: problem}.
 */
public final class InputException extends RuntimeException {

    private final transient Path file;
    private final long line;
    private final long column;
    private final String problem;

    /**
     * @param file    the file at fault
     * @param line    1-based line, or 0 when the problem is not on one line
     * @param column  1-based column, or 0 when unknown
     * @param problem what is wrong, and what to change where that is clear
     */
    public InputException(Path file, long line, long column, String problem) {
        super(format(file, line, column, problem));
        this.file = file;
        this.line = line;
        this.column = column;
        this.problem = problem;
    }

    /** The same, caused by a lower-level failure (kept for debugging, never printed by the CLI). */
    public InputException(Path file, long line, long column, String problem, Throwable cause) {
        this(file, line, column, problem);
        initCause(cause);
    }

    private static String format(Path file, long line, long column, String problem) {
        StringBuilder sb = new StringBuilder(String.valueOf(file));
        if (line > 0) {
            sb.append(':').append(line);
            if (column > 0) {
                sb.append(':').append(column);
            }
        }
        return sb.append(": ").append(problem).toString();
    }

    public Path file() {
        return file;
    }

    public long line() {
        return line;
    }

    public long column() {
        return column;
    }

    public String problem() {
        return problem;
    }
}
