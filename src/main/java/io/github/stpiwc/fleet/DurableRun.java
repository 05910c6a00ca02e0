package io.github.stpiwc.fleet;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.regex.Pattern;
import org.apache.flink.configuration.CheckpointingOptions;
import org.apache.flink.configuration.Configuration;
import org.apache.flink.configuration.ExternalizedCheckpointRetention;
import org.apache.flink.configuration.StateBackendOptions;
import org.apache.flink.configuration.StateRecoveryOptions;

/**
 * A fleet run that survives its process: checkpoints in a folder, retained when the job fails or is
 * cancelled, and the same command with {@code --resume} restoring the latest completed one, so that
 * the committed output of a crashed and resumed run equals a clean run's (Flink's file sink commits a
 * part file only with a checkpoint; what a killed attempt had in progress is never committed and is
 * removed when the run finishes). SIGINT and SIGTERM say what was committed and how to resume.
 */
final class DurableRun {

    /** Exit code of a refused output folder (another run, a finished one, or a stopped one not resumed). */
    static final int REFUSED = 7;

    private final RunFolder folder;
    private final StateBackendKind backend;
    private final String options;
    private final String command;
    private final Optional<Path> restore;

    private DurableRun(RunFolder folder, StateBackendKind backend, String options, String command,
                       Optional<Path> restore) {
        this.folder = folder;
        this.backend = backend;
        this.options = options;
        this.command = command;
        this.restore = restore;
    }

    /**
     * Checks and readies the output folder for this run.
     *
     * @param o             the job's options
     * @param checkpointDir {@code --checkpoint-dir}, {@code null} for {@code OUT/.checkpoints}
     * @param backend       the state backend
     * @param mode          new, resume or overwrite, as asked
     * @throws RunFolder.Refused when the folder is refused, with its one line
     */
    static DurableRun prepare(FleetOptions o, String checkpointDir, StateBackendKind backend, RunFolder.Mode mode)
            throws RunFolder.Refused, IOException {
        RunFolder folder = new RunFolder(Path.of(o.out()), checkpointDir == null ? null : Path.of(checkpointDir));
        // what makes two runs the same: the job's options, where its state goes and how it is kept
        String key = o + " checkpoints=" + folder.checkpoints() + " stateBackend=" + backend;
        String command = command();
        Optional<Path> restore = folder.prepare(key, command, mode);
        return new DurableRun(folder, backend, key, command, restore);
    }

    /**
     * What to do with a used output folder, from {@code --resume} and {@code --overwrite}.
     *
     * @throws picocli.CommandLine.ParameterException when both are given
     */
    static RunFolder.Mode mode(boolean resume, boolean overwrite, picocli.CommandLine line) {
        if (resume && overwrite) {
            throw new picocli.CommandLine.ParameterException(line, "give --resume or --overwrite, not both");
        }
        return resume ? RunFolder.Mode.RESUME : overwrite ? RunFolder.Mode.OVERWRITE : RunFolder.Mode.NEW;
    }

    /** The checkpoint this run restores, if it resumes one. */
    Optional<Path> restore() {
        return restore;
    }

    RunFolder folder() {
        return folder;
    }

    /** Sets where checkpoints go, that they are kept, the state backend, and the checkpoint to restore. */
    void configure(Configuration conf) {
        configure(conf, folder.checkpoints(), backend);
        restore.ifPresent(chk -> conf.set(StateRecoveryOptions.SAVEPOINT_PATH, chk.toUri().toString()));
    }

    /** Sets a checkpoint folder, retained checkpoints and a state backend (RocksDB with incremental checkpoints). */
    static void configure(Configuration conf, Path checkpoints, StateBackendKind backend) {
        if (checkpoints != null) {
            conf.set(CheckpointingOptions.CHECKPOINT_STORAGE, "filesystem");
            conf.set(CheckpointingOptions.CHECKPOINTS_DIRECTORY, checkpoints.toUri().toString());
            conf.set(CheckpointingOptions.EXTERNALIZED_CHECKPOINT_RETENTION,
                    ExternalizedCheckpointRetention.RETAIN_ON_CANCELLATION);
        }
        conf.set(StateBackendOptions.STATE_BACKEND, backend.flinkName());
        conf.set(CheckpointingOptions.INCREMENTAL_CHECKPOINTS, backend == StateBackendKind.ROCKSDB);
    }

    /** The run stopped before its job began: the folder is left as it was found ({@link RunFolder#abandon}). */
    void abandon() throws IOException {
        folder.abandon();
    }

    /** Marks the run finished: its in-progress leftovers and checkpoints removed, the folder refused to a new run. */
    void finished() throws IOException {
        folder.finish(options, command);
    }

    /**
     * Answers SIGINT and SIGTERM while the job runs: one line with what was committed and the command
     * that resumes the run, then exit 130 or 143 (the retained checkpoints stay in the folder).
     */
    void answerSignals() {
        for (String name : List.of("INT", "TERM")) {
            try {
                sun.misc.Signal.handle(new sun.misc.Signal(name), s -> stopped(name.equals("INT") ? 130 : 143));
            } catch (IllegalArgumentException e) {
                // a signal this JVM does not let us answer (e.g. under -Xrs): the default stays
            }
        }
    }

    private void stopped(int code) {
        String committed;
        try {
            committed = folder.committedSummary();
        } catch (IOException | RuntimeException e) {
            committed = "the committed rows could not be counted (" + e.getMessage() + ")";
        }
        System.err.println();
        System.err.println("stp-iwc-fleet: stopped: " + committed + "; the checkpoints are kept in "
                + folder.checkpoints());
        System.err.println("stp-iwc-fleet: to resume: " + resumeCommand());
        System.err.flush();
        // the shutdown hooks (Flink's temporary folders) get a few seconds; the checkpoints need none
        Thread halt = new Thread(() -> {
            try {
                Thread.sleep(5_000);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
            Runtime.getRuntime().halt(code);
        }, "halt");
        halt.setDaemon(true);
        halt.start();
        System.exit(code);
    }

    /** The command that resumes this run: the one that started it, with {@code --resume}. */
    String resumeCommand() {
        return command.contains(" --resume") ? command : command + " --resume";
    }

    /** The words of this process's command line: Linux's /proc (whole, however long), else what the JVM says. */
    private static List<String> commandLine() {
        try {
            byte[] b = java.nio.file.Files.readAllBytes(Path.of("/proc/self/cmdline"));
            List<String> words = new ArrayList<>(List.of(new String(b, java.nio.charset.StandardCharsets.UTF_8)
                    .split("\0")));
            if (words.size() > 1) {
                return words;
            }
        } catch (IOException | RuntimeException e) {
            // not Linux: the JVM's own account below
        }
        ProcessHandle.Info info = ProcessHandle.current().info();
        List<String> words = new ArrayList<>();
        words.add(info.command().orElse("java"));
        words.addAll(List.of(info.arguments().orElse(new String[] {"-jar", "stp-iwc-fleet.jar"})));
        return words;
    }

    private static final Pattern PLAIN = Pattern.compile("[A-Za-z0-9_./:=@%+,-]+");

    /** This process's command line, quoted for a shell; {@code --overwrite} left out (a resume must not start over). */
    static String command() {
        List<String> words = new ArrayList<>();
        for (String a : commandLine()) {
            if (!a.equals("--overwrite")) {
                words.add(a);
            }
        }
        StringBuilder b = new StringBuilder();
        for (String w : words) {
            b.append(b.length() == 0 ? "" : " ").append(PLAIN.matcher(w).matches() ? w : "'" + w.replace("'", "'\\''")
                    + "'");
        }
        return b.toString();
    }
}
