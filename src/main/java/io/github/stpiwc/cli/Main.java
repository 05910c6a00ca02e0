package io.github.stpiwc.cli;

import io.github.stpiwc.InputException;
import io.github.stpiwc.gpx.OutputException;
import java.io.PrintWriter;
import picocli.CommandLine;
import picocli.CommandLine.Command;

/** The {@code stp-iwc} command line: a thin layer over the library, one subcommand per job. */
@Command(name = "stp-iwc", mixinStandardHelpOptions = true, version = "stp-iwc 0.1.0",
        description = "Real-time map matching of GPS trips onto OpenStreetMap roads with STP-IWC.",
        subcommands = {MatchCommand.class, EvaluateCommand.class, BenchCommand.class, CommandLine.HelpCommand.class},
        footer = {"", "Exit codes: 0 done, 1 internal error, 2 bad command line, 3 bad input file, "
                + "4 output not writable, 5 trip too short to match."})
public final class Main implements Runnable {

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public void run() {
        throw new CommandLine.ParameterException(spec.commandLine(), "choose a command: match, evaluate, bench");
    }

    public static void main(String[] args) {
        System.exit(run(args, new PrintWriter(System.out, true), new PrintWriter(System.err, true)));
    }

    /** Runs a command line with the given streams and returns its exit code, never throwing. */
    public static int run(String[] args, PrintWriter out, PrintWriter err) {
        CommandLine cli = new CommandLine(new Main());
        cli.setOut(out);
        cli.setErr(err);
        cli.setExecutionExceptionHandler((e, commandLine, parseResult) -> {
            commandLine.getErr().println("stp-iwc: " + oneLine(e));
            commandLine.getErr().flush();
            return exitCodeOf(e);
        });
        cli.setParameterExceptionHandler((e, args1) -> {
            CommandLine c = e.getCommandLine();
            c.getErr().println("stp-iwc: " + e.getMessage());
            c.getErr().println("Try '" + c.getCommandSpec().qualifiedName() + " --help' for the options and their units.");
            c.getErr().flush();
            return ExitCodes.USAGE;
        });
        int code = cli.execute(args);
        out.flush();
        err.flush();
        return code;
    }

    static int exitCodeOf(Exception e) {
        if (e instanceof InputException) {
            return ExitCodes.BAD_INPUT;
        }
        if (e instanceof OutputException) {
            return ExitCodes.OUTPUT;
        }
        if (e instanceof NothingToMatchException) {
            return ExitCodes.NOTHING_TO_MATCH;
        }
        if (e instanceof IllegalArgumentException) {
            return ExitCodes.USAGE;
        }
        return ExitCodes.INTERNAL;
    }

    private static String oneLine(Exception e) {
        if (e instanceof InputException || e instanceof OutputException || e instanceof NothingToMatchException
                || e instanceof IllegalArgumentException) {
            return String.valueOf(e.getMessage()).replace('\n', ' ');
        }
        return "internal error (" + e + "); please report it with the command line that caused it";
    }
}
