package io.github.stpiwc.flags;

import picocli.CommandLine;
import picocli.CommandLine.ParameterException;

/**
 * The range of a command's own whole-number option (those of the matching parameters are declared in
 * {@link io.github.stpiwc.api.MatchParameters}), told as they are: {@code --threads must be in 1..1024,
 * got 2147483647}.
 */
public final class OptionRanges {

    private OptionRanges() {
    }

    /**
     * Refuses a value outside {@code least..most}: a bad command line naming the flag and its range.
     *
     * @throws ParameterException when the value is outside
     */
    public static void require(CommandLine commandLine, String flag, long value, long least, long most) {
        if (value < least || value > most) {
            throw new ParameterException(commandLine, flag + " must be in " + least + ".." + most + ", got " + value);
        }
    }
}
