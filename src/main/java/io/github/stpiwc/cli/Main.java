package io.github.stpiwc.cli;

import io.github.stpiwc.Activity;
import io.github.stpiwc.InputException;
import io.github.stpiwc.api.TripTooShortException;
import io.github.stpiwc.flags.Remedies;
import io.github.stpiwc.flags.UsageErrors;
import io.github.stpiwc.flags.VersionText;
import io.github.stpiwc.gpx.OutputException;
import io.github.stpiwc.matching.Strategy;
import java.io.PrintWriter;
import java.util.Arrays;
import picocli.CommandLine.Command;
import picocli.CommandLine;

/** The {@code stp-iwc} command line: a thin layer over the library, one subcommand per job. */
@Command(name = "stp-iwc", mixinStandardHelpOptions = true, versionProvider = VersionText.class,
        description = "Real-time map matching of GPS trips onto OpenStreetMap roads with STP-IWC.",
        subcommands = {MatchCommand.class, EvaluateCommand.class, BenchCommand.class, NetworkCommand.class, ServeCommand.class,
                CommandLine.HelpCommand.class},
        footer = {"", "Exit codes: 0 done, 1 internal error, 2 bad command line, 3 bad input file (with "
                + "--skip-bad-trips: the other trips' outputs written), 4 output not writable, 5 trip too short to "
                + "match, 6 no point matched (outputs written)."})
public final class Main implements Runnable {

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public void run() {
        throw new CommandLine.ParameterException(spec.commandLine(), "choose a command: match, evaluate, bench, network, serve");
    }

    @CommandLine.Option(names = "--debug", scope = CommandLine.ScopeType.INHERIT,
            description = "On an internal error, also print its stack trace.")
    boolean debug;

    public static void main(String[] args) {
        System.exit(run(args, new PrintWriter(System.out, true), new PrintWriter(System.err, true)));
    }

    /** Runs a command line with the given streams and returns its exit code, never throwing. */
    public static int run(String[] args, PrintWriter out, PrintWriter err) {
        return execute(new CommandLine(new Main()), args, out, err);
    }

    /**
     * Executes a command line with this tool's handling: parameter errors are exit 2 with a hint,
     * errors of the run one line with their exit code, and an internal error's stack trace only under
     * {@code --debug}.
     */
    static int execute(CommandLine cli, String[] args, PrintWriter out, PrintWriter err) {
        boolean debug = Arrays.asList(args).contains("--debug");
        cli.setOut(out);
        cli.setErr(err);
        cli.setCaseInsensitiveEnumValuesAllowed(true);
        cli.setExecutionExceptionHandler((e, commandLine, parseResult) -> {
            PrintWriter w = commandLine.getErr();
            // a file's name or a value quoted from it never breaks the line nor forges another
            w.println("stp-iwc: " + InputException.printable(oneLine(e)));
            if (exitCodeOf(e) == ExitCodes.INTERNAL && debug) {
                e.printStackTrace(w);
            }
            w.flush();
            return exitCodeOf(e);
        });
        cli.setParameterExceptionHandler((e, args1) -> {
            CommandLine c = e.getCommandLine();
            c.getErr().println(UsageErrors.told("stp-iwc", e));
            if (!(e instanceof OutputPaths.OutputIsInput)) {
                c.getErr().println("Try '" + c.getCommandSpec().qualifiedName() + " --help' for the options and their "
                        + "units.");
            }
            c.getErr().flush();
            return ExitCodes.USAGE;
        });
        int code;
        try {
            code = cli.execute(args);
        } catch (OutOfMemoryError e) {
            // the run's output folder was closed on the way out (its staging folder removed)
            err.println("stp-iwc: " + Activity.outOfMemory() + "; nothing was written");
            code = ExitCodes.INTERNAL;
        }
        out.flush();
        err.flush();
        return code;
    }

    /** Bad input 3, output 4, a trip too short 5; anything else is an internal error (1). */
    static int exitCodeOf(Exception e) {
        if (e instanceof InputException) {
            return ExitCodes.BAD_INPUT;
        }
        if (e instanceof OutputException) {
            return ExitCodes.OUTPUT;
        }
        if (e instanceof TripTooShortException) {
            return ExitCodes.NOTHING_TO_MATCH;
        }
        return ExitCodes.INTERNAL;
    }

    private static String oneLine(Exception e) {
        if (e instanceof InputException ie) {
            return ie.messageWithRemedy(Remedies.inFlags(ie.remedy()));
        }
        if (e instanceof TripTooShortException t && !t.wouldMatch().isEmpty()) {
            return t.getMessage() + " (--variant " + String.join(",", t.wouldMatch().stream().map(Strategy::code)
                    .toList()) + ")";
        }
        if (e instanceof OutputException || e instanceof TripTooShortException) {
            return String.valueOf(e.getMessage()).replace('\n', ' ');
        }
        return "internal error (" + String.valueOf(e).replace('\n', ' ')
                + "); please report it with the command line that caused it (--debug prints the stack trace)";
    }
}
