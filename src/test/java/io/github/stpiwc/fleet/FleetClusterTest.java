package io.github.stpiwc.fleet;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.io.IOException;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The fleet jar on a real standalone session cluster of separate JVMs, started from Flink's Maven
 * artifacts as docs/FLEET.md says: a JobManager
 * ({@code StandaloneSessionClusterEntrypoint}) and two TaskManagers ({@code TaskManagerRunner}) of
 * one slot each, all bound to 127.0.0.1, the job submitted with {@code flink run} ({@code CliFrontend}).
 * One TaskManager is killed with SIGKILL mid-stream after a completed checkpoint and a replacement
 * started: the job restores the checkpoint on it and commits exactly the single-process run's rows.
 * Needs {@code target/stp-iwc-fleet.jar}: {@code mvn -Pcluster verify} runs it after {@code package}.
 */
@Tag("cluster")
class FleetClusterTest {

    private static final Path FLEET_JAR = Path.of("target", "stp-iwc-fleet.jar").toAbsolutePath();
    private static final int COPIES = 10;

    /** The packages Flink's own scripts open to it (the distribution's env.java.opts.all), docs/FLEET.md.md's too. */
    static final List<String> JAVA_OPENS = List.of("--add-exports=java.base/sun.net.util=ALL-UNNAMED",
            "--add-exports=java.rmi/sun.rmi.registry=ALL-UNNAMED",
            "--add-exports=java.security.jgss/sun.security.krb5=ALL-UNNAMED",
            "--add-opens=java.base/java.lang=ALL-UNNAMED", "--add-opens=java.base/java.net=ALL-UNNAMED",
            "--add-opens=java.base/java.io=ALL-UNNAMED", "--add-opens=java.base/java.nio=ALL-UNNAMED",
            "--add-opens=java.base/sun.nio.ch=ALL-UNNAMED", "--add-opens=java.base/java.lang.reflect=ALL-UNNAMED",
            "--add-opens=java.base/java.text=ALL-UNNAMED", "--add-opens=java.base/java.time=ALL-UNNAMED",
            "--add-opens=java.base/java.util=ALL-UNNAMED", "--add-opens=java.base/java.util.concurrent=ALL-UNNAMED",
            "--add-opens=java.base/java.util.concurrent.atomic=ALL-UNNAMED",
            "--add-opens=java.base/java.util.concurrent.locks=ALL-UNNAMED");

    @TempDir
    Path dir;

    private final List<Process> processes = new ArrayList<>();

    @AfterEach
    void stopTheCluster() throws InterruptedException {
        for (Process p : processes) {
            p.destroyForcibly();
        }
        for (Process p : processes) {
            p.waitFor(30, TimeUnit.SECONDS);
        }
    }

    @Test
    void aTaskManagerKilledAfterACheckpointIsReplacedAndTheJobCommitsExactlyTheSingleProcessRows() throws Exception {
        assertTrue(Files.isRegularFile(FLEET_JAR), FLEET_JAR + " is built by mvn package (run mvn -Pcluster verify)");
        List<String> lines = new ArrayList<>();
        for (String l : FleetRuns.fleetLines()) {
            int c = l.indexOf(',');
            for (int k = 0; k < COPIES; k++) {
                lines.add(l.substring(0, c) + "c" + k + l.substring(c));
            }
        }
        Path fleet = FleetRuns.write(dir.resolve("fleet10.csv"), lines);
        Path out = dir.resolve("out");
        int rest = freePort();
        Path conf = writeConf(Files.createDirectories(dir.resolve("conf")), freePort(), rest);

        start(conf, "jobmanager", "org.apache.flink.runtime.entrypoint.StandaloneSessionClusterEntrypoint");
        Process tm1 = start(conf, "taskmanager-1", "org.apache.flink.runtime.taskexecutor.TaskManagerRunner");
        start(conf, "taskmanager-2", "org.apache.flink.runtime.taskexecutor.TaskManagerRunner");
        waitFor(() -> taskManagers(rest) == 2, 120, "two task managers registered");

        Process client = start(conf, "client", "org.apache.flink.client.cli.CliFrontend", "run", "-p", "2",
                FLEET_JAR.toString(), "--osm", FleetRuns.MAP.toAbsolutePath().toString(), "--fixes", fleet.toString(),
                "--out", out.toString(), "--parallelism", "2", "--checkpoint-interval", "0.2");
        RunFolder folder = new RunFolder(out, null);
        waitFor(() -> {
            assertTrue(client.isAlive(), "the client ended before a checkpoint: " + log("client"));
            return folder.latestCheckpoint().isPresent()
                    && !FleetRuns.committedLines(out.resolve("matches"), true).isEmpty();
        }, 180, "a completed checkpoint with committed rows");
        tm1.destroyForcibly();
        tm1.waitFor(30, TimeUnit.SECONDS);
        int before = FleetRuns.committedLines(out.resolve("matches"), true).size();
        start(conf, "taskmanager-3", "org.apache.flink.runtime.taskexecutor.TaskManagerRunner");

        assertTrue(client.waitFor(300, TimeUnit.SECONDS), "the job ended: " + log("client"));
        assertEquals(0, client.exitValue(), log("client"));
        assertTrue(before > 0 && before < lines.size(), "killed mid-stream: " + before + " rows committed before");
        Matcher id = Pattern.compile("JobID ([0-9a-f]{32})").matcher(log("client"));
        assertTrue(id.find(), log("client"));
        String checkpoints = get(rest, "/jobs/" + id.group(1) + "/checkpoints");
        assertTrue(checkpoints.matches("(?s).*\"restored\"\\s*:\\s*\\{.*"), "the job restored a checkpoint: "
                + checkpoints);

        Map<String, List<String>> expected = FleetRuns.reference(lines, Files.createDirectories(dir.resolve("trips")));
        assertEquals(expected, FleetRuns.committedRows(out), "every row of the single-process run, once");
        assertEquals(lines.size(), FleetRuns.committedLines(out.resolve("matches"), true).size());
    }

    /**
     * The cluster's configuration, as docs/FLEET.md gives it: every address 127.0.0.1, fixed JobManager
     * and REST ports, TaskManagers of one slot, a TaskManager declared lost after 2 missed heartbeats.
     */
    private static Path writeConf(Path conf, int rpc, int rest) throws IOException {
        Files.writeString(conf.resolve("config.yaml"), String.join("\n",
                "jobmanager.rpc.address: 127.0.0.1",
                "jobmanager.rpc.port: " + rpc,
                "jobmanager.bind-host: 127.0.0.1",
                "jobmanager.memory.process.size: 1g",
                "rest.address: 127.0.0.1",
                "rest.bind-address: 127.0.0.1",
                "rest.port: " + rest,
                "taskmanager.host: 127.0.0.1",
                "taskmanager.bind-host: 127.0.0.1",
                "taskmanager.numberOfTaskSlots: 1",
                // what bin/taskmanager.sh would compute and pass: a TaskManager started by hand needs it all
                "taskmanager.cpu.cores: 1",
                "taskmanager.memory.framework.heap.size: 128m",
                "taskmanager.memory.task.heap.size: 512m",
                "taskmanager.memory.framework.off-heap.size: 128m",
                "taskmanager.memory.task.off-heap.size: 0m",
                "taskmanager.memory.network.min: 64m",
                "taskmanager.memory.network.max: 64m",
                "taskmanager.memory.managed.size: 128m",
                "taskmanager.memory.jvm-metaspace.size: 256m",
                "taskmanager.memory.jvm-overhead.min: 192m",
                "taskmanager.memory.jvm-overhead.max: 192m",
                "heartbeat.interval: 1000",
                "heartbeat.timeout: 5000",
                ""), StandardCharsets.UTF_8);
        return conf;
    }

    /** A JVM of the cluster (or the client) on Flink's jars, FLINK_CONF_DIR set, its output in a log file. */
    private Process start(Path conf, String name, String main, String... args) throws IOException {
        List<String> cmd = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Xmx700m"));
        cmd.addAll(JAVA_OPENS);
        cmd.addAll(List.of("-cp", flinkClasspath(), main));
        if (!main.endsWith("CliFrontend")) {
            cmd.addAll(List.of("--configDir", conf.toString()));
        }
        cmd.addAll(List.of(args));
        ProcessBuilder b = new ProcessBuilder(cmd).redirectErrorStream(true)
                .redirectOutput(dir.resolve(name + ".log").toFile());
        b.environment().put("FLINK_CONF_DIR", conf.toString());
        Process p = b.start();
        processes.add(p);
        return p;
    }

    /** The test classpath without this project's classes: those come from the submitted jar, as on a cluster. */
    private static String flinkClasspath() {
        List<String> kept = new ArrayList<>();
        for (String e : System.getProperty("java.class.path").split(File.pathSeparator)) {
            if (!e.endsWith("classes") && !e.endsWith("classes" + File.separator)) {
                kept.add(e);
            }
        }
        return String.join(File.pathSeparator, kept);
    }

    private String log(String name) {
        try {
            return Files.readString(dir.resolve(name + ".log"), StandardCharsets.UTF_8);
        } catch (IOException e) {
            return e.toString();
        }
    }

    private static int taskManagers(int rest) {
        try {
            String body = get(rest, "/taskmanagers");
            return (int) Pattern.compile("\"id\"").matcher(body).results().count();
        } catch (IOException | InterruptedException e) {
            return 0;
        }
    }

    private static String get(int port, String path) throws IOException, InterruptedException {
        HttpResponse<String> r = HttpClient.newHttpClient().send(HttpRequest.newBuilder(URI.create("http://127.0.0.1:"
                + port + path)).build(), HttpResponse.BodyHandlers.ofString());
        return r.body();
    }

    private static int freePort() throws IOException {
        try (ServerSocket s = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            return s.getLocalPort();
        }
    }

    /** A condition polled until it holds. */
    interface Check {
        boolean holds() throws Exception;
    }

    private static void waitFor(Check c, int seconds, String what) throws Exception {
        long until = System.nanoTime() + TimeUnit.SECONDS.toNanos(seconds);
        while (System.nanoTime() < until) {
            if (c.holds()) {
                return;
            }
            Thread.sleep(20);
        }
        throw new AssertionError("not within " + seconds + " s: " + what);
    }
}
