package io.github.stpiwc.fleet;

import io.github.stpiwc.Activity;
import io.github.stpiwc.InputException;
import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.api.MatchParameter.Group;
import io.github.stpiwc.api.MatchParameters;
import io.github.stpiwc.flags.ParameterFlags;
import io.github.stpiwc.flags.UsageErrors;
import io.github.stpiwc.flags.VersionText;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.osm.LoadOptions;
import io.github.stpiwc.osm.RoadProfile;
import io.github.stpiwc.trajectory.TripOptions;
import java.io.BufferedReader;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Arrays;
import java.util.EnumSet;
import java.util.Locale;
import java.util.Set;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutionException;
import java.util.stream.Collectors;
import org.apache.flink.api.common.JobExecutionResult;
import org.apache.flink.configuration.Configuration;
import org.apache.flink.configuration.RestartStrategyOptions;
import org.apache.flink.core.execution.JobClient;
import org.apache.flink.streaming.api.environment.LocalStreamEnvironment;
import org.apache.flink.streaming.api.environment.StreamExecutionEnvironment;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.IModelTransformer;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * Starts the fleet job: with {@code java -jar stp-iwc-fleet.jar} on a local mini cluster in this JVM,
 * with a progress line, its ports on 127.0.0.1 only ({@link LoopbackPorts}); with {@code flink run
 * stp-iwc-fleet.jar} on the cluster that runs it. Exit codes as the CLI's: 0 done, 1 the job failed, 2
 * bad command line, 3 unreadable map or fixes (every line bad, or a file changed while it was read),
 * 4 output folder not writable, 5 no fix at all, 6 no fix matched; 7 an output folder that holds
 * another run ({@link DurableRun}); 130 and 143 stopped by SIGINT or SIGTERM. Every matching parameter
 * of {@code match} (STP, IWC, TP) and its trip-reading options (columns, units, zone) are options here
 * too, from the one table of {@link MatchParameters}.
 */
@Command(name = "stp-iwc-fleet", mixinStandardHelpOptions = true, versionProvider = VersionText.class,
        sortOptions = false, modelTransformer = FleetMain.Parameters.class,
        description = "Matches the fixes of a fleet online, one Flink task per vehicle key range.",
        footer = {"", "Exit codes: 0 done, 1 the job failed, 2 bad command line, 3 map or fixes unreadable (every "
                + "line bad, or a file changed while it was read), 4 output not writable, 5 no fix in the input, "
                + "6 no fix matched (outputs written), 7 --out holds another run (--resume or --overwrite), 130/143 "
                + "stopped by SIGINT/SIGTERM (the run resumes with --resume)."})
public final class FleetMain implements Callable<Integer> {

    @Option(names = "--osm", required = true, paramLabel = "MAP", description = "the map (OSM XML, .osm.gz or PBF),"
            + " readable at this path on every task manager")
    String osm;
    @Option(names = "--fixes", paramLabel = "FILE", description = "the fixes: a CSV file (or a folder of them) whose"
            + " header names the vehicle, time, latitude, longitude and optional speed columns, read as match reads a"
            + " trip (the vehicle is the trip column)")
    String fixes;
    @Option(names = "--follow", paramLabel = "DIR", description = "watch a folder for new fixes files until stopped"
            + " (write each file elsewhere and move it in complete)")
    String follow;
    @Option(names = "--columns", paramLabel = "HEADER", defaultValue = FixReading.TOPIC_HEADER, description = "the"
            + " header the records of --in-topic follow, which carry none (default ${DEFAULT-VALUE})")
    String columns;
    @Option(names = "--kafka-bootstrap", paramLabel = "HOST:PORT", description = "Kafka's bootstrap servers")
    String kafkaBootstrap;
    @Option(names = "--in-topic", paramLabel = "TOPIC", description = "read the fixes from this topic (one line a record)")
    String inTopic;
    @Option(names = "--kafka-bounded", description = "stop at the topic's end as found at start (a replay)")
    boolean kafkaBounded;
    @Option(names = "--out", paramLabel = "DIR", description = "folder of matches/, late/ and bad/ (committed on checkpoints)")
    String out;
    @Option(names = "--out-topic", paramLabel = "TOPIC", description = "write the matches to this topic, transactionally")
    String outTopic;
    @Option(names = "--parallelism", paramLabel = "N", defaultValue = "1", description = "matching tasks (default ${DEFAULT-VALUE})")
    int parallelism;
    @Option(names = "--variant", paramLabel = "S", defaultValue = "TP", description = "S0, GV, AV, iwc, TP or nearest (default ${DEFAULT-VALUE})")
    String variant;
    @Option(names = "--profile", paramLabel = "car|all", description = "car or all (default car)")
    RoadProfile profile = RoadProfile.CAR;
    @Option(names = "--max-out-of-order", paramLabel = "S", defaultValue = "5", description = "how far behind the latest fix a fix may come [s] (default ${DEFAULT-VALUE})")
    double maxOutOfOrderS;
    @Option(names = "--idle-timeout", paramLabel = "S", defaultValue = "120", description = "event time after its last fix at which a vehicle's trip is finished [s] (default ${DEFAULT-VALUE})")
    double idleS;
    @Option(names = "--checkpoint-interval", paramLabel = "S", defaultValue = "1", description = "[s] (default ${DEFAULT-VALUE})")
    double checkpointS;
    @Option(names = "--web-ui", paramLabel = "PORT", description = "embedded: open Flink's web UI and REST API on"
            + " 127.0.0.1:PORT (default: no port but a read-only REST one on 127.0.0.1)")
    int webUiPort;
    @Option(names = "--checkpoint-dir", paramLabel = "DIR", description = "folder of the retained checkpoints"
            + " (default OUT/.checkpoints)")
    String checkpointDir;
    @Option(names = "--state-backend", paramLabel = "heap|rocksdb", description = "keyed state on the heap, or in"
            + " RocksDB on local disk with incremental checkpoints (default heap)")
    StateBackendKind stateBackend = StateBackendKind.HEAP;
    @Option(names = "--resume", description = "continue the stopped run in --out (same input and options) from its"
            + " last checkpoint")
    boolean resume;
    @Option(names = "--overwrite", description = "remove the run in --out and start over")
    boolean overwrite;

    @Spec
    CommandSpec spec;

    /**
     * Adds the options of the matching parameters (STP, IWC, TP) and of trip reading after the fleet's
     * own; not --skip-bad-rows: a stream always goes past a bad line, counted and written to bad/.
     */
    static final class Parameters implements IModelTransformer {
        @Override
        public CommandSpec transform(CommandSpec command) {
            Set<Group> groups = EnumSet.copyOf(MatchParameters.matching());
            groups.add(Group.TRIP);
            groups.add(Group.MAP);
            ParameterFlags.addTo(command, groups);
            command.remove(command.findOption("--skip-bad-rows"));
            return command;
        }
    }

    public static void main(String[] args) {
        System.exit(run(args));
    }

    /** Runs the command line and returns its exit code. */
    public static int run(String... args) {
        CommandLine cl = new CommandLine(new FleetMain());
        cl.setCaseInsensitiveEnumValuesAllowed(true);
        cl.setParameterExceptionHandler((e, a) -> {
            System.err.println(UsageErrors.told("stp-iwc-fleet", e));
            return 2;
        });
        try {
            return cl.execute(args);
        } catch (OutOfMemoryError e) {
            return fail(1, Activity.outOfMemory());
        }
    }

    @Override
    public Integer call() {
        FleetOptions o = options();
        if (o == null) {
            return 2;
        }
        if (webUiPort < 0 || webUiPort > 65535) {
            return fail(2, "--web-ui must be a port in 1..65535: " + webUiPort);
        }
        Configuration conf = LoopbackPorts.apply(new Configuration(), webUiPort);
        conf.set(RestartStrategyOptions.RESTART_STRATEGY, "fixed-delay");
        conf.set(RestartStrategyOptions.RESTART_STRATEGY_FIXED_DELAY_ATTEMPTS, 3);
        conf.set(RestartStrategyOptions.RESTART_STRATEGY_FIXED_DELAY_DELAY, Duration.ofSeconds(1));
        DurableRun durable = null;
        RunFolder.Mode mode = DurableRun.mode(resume, overwrite, spec.commandLine());
        if (o.out() != null && !o.out().contains("://")) {
            try {
                durable = DurableRun.prepare(o, checkpointDir, stateBackend, mode);
            } catch (RunFolder.Refused e) {
                return fail(DurableRun.REFUSED, e.getMessage());
            } catch (IOException | RuntimeException e) {
                return fail(4, o.out() + ": output folder not writable (" + e.getMessage() + ")");
            }
            durable.configure(conf);
        } else {
            DurableRun.configure(conf, checkpointDir == null ? null : Path.of(checkpointDir), stateBackend);
        }
        StreamExecutionEnvironment env = StreamExecutionEnvironment.getExecutionEnvironment(conf);
        boolean embedded = env instanceof LocalStreamEnvironment;
        if (embedded) {
            Integer bad = checkLocally(o);
            if (bad != null) {
                if (durable != null) {
                    try {
                        durable.abandon();
                    } catch (IOException e) {
                        return fail(4, o.out() + ": output folder not writable (" + e.getMessage() + ")");
                    }
                }
                return bad;
            }
        }
        FleetJob.build(env, o, rows -> rows);
        try {
            if (durable != null && durable.restore().isPresent()) {
                System.err.println("stp-iwc-fleet: resuming from " + durable.restore().get());
            }
            if (!embedded) {
                env.execute("stp-iwc-fleet");
                if (durable != null) {
                    durable.finished();
                }
                return 0;
            }
            if (durable != null) {
                durable.answerSignals();
            }
            long t0 = System.nanoTime();
            Activity.begin("running the fleet job on " + (o.fixes() != null ? o.fixes() : "topic " + o.inTopic()));
            JobClient job = env.executeAsync("stp-iwc-fleet");
            Thread progress = new Thread(() -> FleetProgress.print(t0), "progress");
            progress.setDaemon(true);
            progress.start();
            JobExecutionResult r = job.getJobExecutionResult().get();
            progress.interrupt();
            if (durable != null) {
                durable.finished();
            }
            return FleetSummary.print(r, o, (System.nanoTime() - t0) / 1e9);
        } catch (ExecutionException | RuntimeException e) {
            if (outOfMemory(e)) {
                return fail(1, Activity.outOfMemory());
            }
            return fail(1, "the job failed: " + rootCause(e));
        } catch (Exception e) {
            return fail(1, "the job failed: " + rootCause(e));
        }
    }

    /**
     * The job's options from the command line; {@code null} when they are refused, said in one line.
     *
     * @throws picocli.CommandLine.ParameterException when a matching parameter is refused (told in flags)
     */
    FleetOptions options() {
        MatchOptions matching = ParameterFlags.matchOptions(spec);
        LoadOptions budgets = ParameterFlags.loadOptions(spec);
        TripOptions trip = ParameterFlags.tripOptions(spec);
        Strategy strategy = strategy(variant);
        if (strategy == null) {
            fail(2, "--variant: unknown strategy '" + variant + "': the fleet runs one per job, choose one of "
                    + Arrays.stream(Strategy.values()).map(Strategy::code).collect(Collectors.joining(", ")));
            return null;
        }
        if (fixes != null && follow != null) {
            fail(2, "give --fixes FILE or --follow DIR, not both");
            return null;
        }
        if (inTopic != null) {
            try {
                FixLines.ofHeader("--columns", columns, trip);
            } catch (InputException e) {
                fail(2, FixLines.told(e));
                return null;
            }
        }
        try {
            FleetOptions o = new FleetOptions(osm, profile, budgets, strategy, matching, follow != null ? follow : fixes,
                    kafkaBootstrap, inTopic, kafkaBounded, out, outTopic, parallelism, Math.round(maxOutOfOrderS * 1000),
                    Math.round(idleS * 1000), Math.round(checkpointS * 1000), new FixReading(trip, columns),
                    follow != null);
            return o;
        } catch (IllegalArgumentException e) {
            fail(2, e.getMessage());
            return null;
        }
    }

    /** A strategy by its code; {@code null} for none the fleet runs (such as {@code all}). */
    private static Strategy strategy(String code) {
        try {
            return Strategy.ofCode(code);
        } catch (IllegalArgumentException e) {
            return null;
        }
    }

    /** The map, the fixes (a file's header) and the output folder, checked here before the job starts. */
    private static Integer checkLocally(FleetOptions o) {
        if (o.fixes() != null && !Files.isReadable(Path.of(o.fixes()))) {
            return fail(3, o.fixes() + ": cannot be read");
        }
        if (o.follow() && !Files.isDirectory(Path.of(o.fixes()))) {
            return fail(3, o.fixes() + ": not a folder (--follow watches a folder for new files)");
        }
        if (o.fixes() != null && Files.isRegularFile(Path.of(o.fixes()))) {
            try (BufferedReader in = Files.newBufferedReader(Path.of(o.fixes()), StandardCharsets.UTF_8)) {
                String header = in.readLine();
                FixLines lines = FixLines.ofHeader(Path.of(o.fixes()).getFileName().toString(),
                        header == null ? "" : header,
                        o.reading().trip());
                System.err.println("stp-iwc-fleet: " + o.fixes() + ": " + lines.readAs());
            } catch (InputException e) {
                return fail(3, FixLines.told(e));
            } catch (IOException e) {
                return fail(3, o.fixes() + ": cannot be read (" + e.getMessage() + ")");
            }
        }
        if (o.out() != null) {
            try {
                Path dir = Files.createDirectories(Path.of(o.out()));
                Files.delete(Files.createTempFile(dir, ".probe", ""));
            } catch (IOException | SecurityException e) {
                return fail(4, o.out() + ": output folder not writable (" + e.getMessage() + ")");
            }
        }
        try {
            long t = System.nanoTime();
            NetworkHolder.get(o.osm(), o.profile(), o.budgets());
            System.err.printf(Locale.ROOT, "stp-iwc-fleet: map %s read in %.1f s%n", o.osm(), (System.nanoTime() - t) / 1e9);
        } catch (InputException e) {
            return fail(3, FixLines.told(e));
        } catch (RuntimeException e) {
            return fail(3, o.osm() + ": " + e.getMessage());
        }
        return null;
    }

    /** Whether the job failed for want of heap, in a task or here. */
    private static boolean outOfMemory(Throwable e) {
        for (Throwable t = e; t != null; t = t.getCause() == t ? null : t.getCause()) {
            if (t instanceof OutOfMemoryError) {
                return true;
            }
        }
        return false;
    }

    private static String rootCause(Throwable e) {
        Throwable t = e;
        while (t.getCause() != null && t.getCause() != t) {
            t = t.getCause();
        }
        return t.getClass().getSimpleName() + ": " + t.getMessage();
    }

    /** Prints the launcher's one line for a refusal or failure and returns its exit code. */
    static int fail(int code, String message) {
        System.err.println("stp-iwc-fleet: " + message);
        return code;
    }
}
