package io.github.stpiwc.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.util.List;
import java.util.concurrent.Callable;
import org.junit.jupiter.api.Test;
import picocli.CommandLine.Command;
import picocli.CommandLine;

/** Only the command line's own mistakes are exit 2; a failure inside is exit 1, its trace under --debug. */
class ExitCodesCliTest {

    private record Run(int exit, String out, String err) {
    }

    private static Run run(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int exit = Main.run(args, new PrintWriter(out), new PrintWriter(err));
        return new Run(exit, out.toString(), err.toString());
    }

    @Test
    void aValueAParameterRecordRefusesIsABadCommandLineNamingTheFlag() {
        Run r = run("match", "--wd", "1.5", "--no-gpx");
        assertEquals(ExitCodes.USAGE, r.exit);
        assertTrue(r.err.startsWith("stp-iwc: --wd must be in [0, 1], got 1.5"), r.err);
        Run axes = run("match", "--max-axis", "2", "--no-gpx");
        assertEquals(ExitCodes.USAGE, axes.exit);
        assertTrue(axes.err.startsWith("stp-iwc: --max-axis (2.0 m) must be at least --min-distance and --min-axis"),
                axes.err);
    }

    @Test
    void anEnumOrLagThatIsNoneOfTheChoicesIsABadCommandLine() {
        assertEquals(ExitCodes.USAGE, run("match", "--tp-lag", "3", "--no-gpx").exit);
        assertEquals(ExitCodes.USAGE, run("match", "--profile", "bike", "--no-gpx").exit);
        assertEquals(ExitCodes.USAGE, run("match", "--window-index", "quadtree", "--no-gpx").exit);
        assertEquals(ExitCodes.USAGE, run("match", "--zone", "Mars/Olympus", "--no-gpx").exit);
    }

    @Test
    void helpShowsTheDefaultsOfTheParameterRecords() {
        Run r = run("match", "--help");
        assertEquals(0, r.exit);
        for (String expected : List.of("--min-distance=M", "Least semi-major axis", "(default: 5)",
                "(default: 300)", "(default: 0.5)", "(default: 2)", "(default: 80)", "--tp-max-speed=M/S", "(default: 40)")) {
            assertTrue(r.out.contains(expected), expected + " in\n" + r.out);
        }
    }

    @Command(name = "broken")
    static final class Broken implements Callable<Integer> {
        @CommandLine.Option(names = "--debug")
        boolean debug;

        @Override
        public Integer call() {
            throw new IllegalArgumentException("a guard inside the library failed");
        }
    }

    @Test
    void anUnexpectedExceptionIsAnInternalErrorOnOneLine() {
        StringWriter err = new StringWriter();
        int exit = Main.execute(new CommandLine(new Broken()), new String[0], new PrintWriter(new StringWriter()),
                new PrintWriter(err));
        assertEquals(ExitCodes.INTERNAL, exit, "an IllegalArgumentException inside is no bad command line");
        assertEquals(1, err.toString().lines().count(), err.toString());
        assertTrue(err.toString().startsWith("stp-iwc: internal error (java.lang.IllegalArgumentException: a guard"),
                err.toString());
        assertFalse(err.toString().contains("\tat "));
    }

    @Test
    void debugPrintsTheStackTraceOfAnInternalError() {
        StringWriter err = new StringWriter();
        int exit = Main.execute(new CommandLine(new Broken()), new String[] {"--debug"},
                new PrintWriter(new StringWriter()), new PrintWriter(err));
        assertEquals(ExitCodes.INTERNAL, exit);
        assertTrue(err.toString().contains("\tat io.github.stpiwc.cli.ExitCodesCliTest$Broken.call"), err.toString());
    }
}
