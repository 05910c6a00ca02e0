package io.github.stpiwc.fleet;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import io.github.stpiwc.cli.Main;
import java.io.PrintStream;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The embedded launcher refuses bad arguments and unreadable inputs with one line and its exit code, and
 * ends a run whose every line was bad, or that matched nothing, with the CLI's exit code.
 */
class FleetMainTest {

    @TempDir
    Path dir;

    /** The exit code, standard error and standard output of a run in this JVM. */
    private String[] run(String... args) {
        PrintStream err = System.err;
        PrintStream out = System.out;
        ByteArrayOutputStream b = new ByteArrayOutputStream();
        ByteArrayOutputStream o = new ByteArrayOutputStream();
        System.setErr(new PrintStream(b, true, StandardCharsets.UTF_8));
        System.setOut(new PrintStream(o, true, StandardCharsets.UTF_8));
        try {
            int code = FleetMain.run(args);
            return new String[] {String.valueOf(code), b.toString(StandardCharsets.UTF_8), o.toString(StandardCharsets.UTF_8)};
        } finally {
            System.setErr(err);
            System.setOut(out);
        }
    }

    @Test
    void versionPrintsWhatTheCliPrints() {
        StringWriter cli = new StringWriter();
        assertEquals(0, Main.run(new String[] {"--version"}, new PrintWriter(cli, true), new PrintWriter(new StringWriter())));
        String[] r = run("--version");
        assertEquals("0", r[0]);
        assertEquals("stp-iwc 0.1.0", r[2].strip());
        assertEquals(cli.toString().strip(), r[2].strip());
    }

    @Test
    void helpSaysTheMapFormatsTheReadingOptionsAndTheExitCodes() {
        String help = run("--help")[2];
        assertTrue(help.contains("OSM XML, .osm.gz or PBF"), help);
        for (String flag : List.of("--trip-column", "--lat-column", "--lon-column", "--time-column", "--speed-column",
                "--speed-unit", "--time-unit", "--zone", "--follow", "--columns", "--web-ui", "--tp-radius")) {
            assertTrue(help.contains(flag), flag + " in " + help);
        }
        assertTrue(!help.contains("--skip-bad-rows"), "a stream always goes past bad lines");
        assertTrue(help.contains("6 no fix matched"), help);
    }

    @Test
    void variantAllIsRefusedNamingOnlyWhatTheFleetRuns() {
        String[] r = run("--osm", "m.osm", "--fixes", "f.csv", "--out", dir.toString(), "--variant", "all");
        assertEquals("2", r[0]);
        assertEquals("stp-iwc-fleet: --variant: unknown strategy 'all': the fleet runs one per job, choose one of "
                + "S0, GV, AV, iwc, TP, nearest", r[1].strip());
    }

    @Test
    void topicColumnsWithoutAVehicleColumnAreExit2() {
        String[] r = run("--osm", "m.osm", "--kafka-bootstrap", "127.0.0.1:1", "--in-topic", "t", "--out",
                dir.toString(), "--columns", "car,timestamp,latitude,longitude");
        assertEquals("2", r[0]);
        assertTrue(r[1].strip().startsWith("stp-iwc-fleet: --columns:1: no vehicle column"), r[1]);
    }

    @Test
    void aFileWhoseHeaderLacksAColumnIsExit3WithTheReadersLine() throws Exception {
        Path f = Files.write(dir.resolve("f.csv"), List.of("vehicle_id,timestamp,y,x", "v,1420070401,41.7,12.6"));
        String[] r = run("--osm", FleetRuns.MAP.toString(), "--fixes", f.toString(), "--out", dir.resolve("o").toString());
        assertEquals("3", r[0]);
        assertEquals("stp-iwc-fleet: f.csv:1: no latitude column (named latitude or lat; columns found: vehicle_id, "
                + "timestamp, y, x; delimiter ',') (or name it with --lat-column, --lon-column)", r[1].strip());
    }

    @Test
    void everyLineBadIsExit3AfterBadIsWritten() throws Exception {
        Path f = Files.write(dir.resolve("f.csv"), List.of(FixReading.TOPIC_HEADER, "v,1420070401,95,12.6,",
                "", "v,yesterday,41.7,12.6,"));
        Path out = dir.resolve("o");
        String[] r = run("--osm", FleetRuns.MAP.toString(), "--fixes", f.toString(), "--out", out.toString());
        assertEquals("3", r[0], r[1]);
        assertTrue(r[1].strip().endsWith("stp-iwc-fleet: every line was bad: nothing to match"), r[1]);
        assertEquals(List.of("f.csv:2: latitude 95.0 is outside [-90, 90]", "f.csv:3: blank line"),
                FleetRuns.committedLines(out.resolve("bad"), false).stream().sorted().toList().subList(0, 2));
        assertEquals(3, FleetRuns.committedLines(out.resolve("bad"), false).size());
    }

    @Test
    void fixesFarFromTheMapAreExit6WithTheirRowsWritten() throws Exception {
        Path f = Files.write(dir.resolve("f.csv"), List.of(FixReading.TOPIC_HEADER, "v,1420070401,10,10,",
                "v,1420070402,10.00001,10,", "v,1420070403,10.00002,10,"));
        Path out = dir.resolve("o");
        String[] r = run("--osm", FleetRuns.MAP.toString(), "--fixes", f.toString(), "--out", out.toString());
        assertEquals("6", r[0], r[1]);
        assertTrue(r[1].contains("no fix matched a road of"), r[1]);
        assertEquals(3, FleetRuns.committedRows(out).get("v").size());
    }

    @Test
    void anUnknownOptionIsExit2() {
        String[] r = run("--osm", "m.osm", "--fixes", "f.csv", "--out", dir.toString(), "--speed", "3");
        assertEquals("2", r[0]);
        assertTrue(r[1].startsWith("stp-iwc-fleet: Unknown option") && r[1].contains("'--speed'"), r[1]);
        assertEquals(1, r[1].strip().lines().count(), r[1]);
    }

    @Test
    void twoInputsOrNoneIsExit2() {
        String[] r = run("--osm", "m.osm", "--out", dir.toString());
        assertEquals("2", r[0]);
        assertEquals("stp-iwc-fleet: give one input: --fixes FILE, or --kafka-bootstrap and --in-topic", r[1].strip());
    }

    @Test
    void aLagOutOfRangeIsExit2() {
        assertEquals("2", run("--osm", "m.osm", "--fixes", "f.csv", "--out", dir.toString(), "--tp-lag", "5")[0]);
    }

    @Test
    void aParameterARecordRefusesIsExit2InFlags() {
        String[] r = run("--osm", "m.osm", "--fixes", "f.csv", "--out", dir.toString(), "--tp-detour", "0.5");
        assertEquals("2", r[0]);
        assertEquals("stp-iwc-fleet: --tp-max-speed must be > 0 and --tp-detour >= 1, both finite, got 40.0 and 0.5",
                r[1].strip());
    }

    @Test
    void anUnreadableMapIsExit3WithTheReadersLine() throws Exception {
        Path map = Files.writeString(dir.resolve("map.osm"), "this is not XML");
        String[] r = run("--osm", map.toString(), "--fixes", FleetRuns.FLEET.toString(), "--out", dir.resolve("o").toString());
        assertEquals("3", r[0]);
        assertTrue(r[1].contains("map.osm"), r[1]);
        assertTrue(!r[1].contains("\tat "), "no stack trace: " + r[1]);
    }

    @Test
    void aMapOverABudgetIsExit3NamingTheBudgetsFlag() {
        String[] r = run("--osm", "src/test/resources/io/github/stpiwc/osm/andorra.osm.pbf", "--max-map-nodes", "100",
                "--fixes", FleetRuns.FLEET.toString(), "--out", dir.resolve("o").toString());
        assertEquals("3", r[0]);
        String last = r[1].strip().lines().reduce((a, b) -> b).orElse("");
        assertTrue(last.endsWith("past the budget of 100 (or raise it with --max-map-nodes)"), r[1]);
        assertTrue(!r[1].contains("\tat "), "no stack trace: " + r[1]);
        // refused before its job began: the same folder takes the next run as new
        String[] again = run("--osm", FleetRuns.MAP.toString(), "--fixes", FleetRuns.FLEET.toString(), "--out",
                dir.resolve("o").toString());
        assertEquals("0", again[0], again[1]);
    }

    @Test
    void theSummarysBadLinesAreTheFirstFiveAChangedFilesFirst() throws Exception {
        Path bad = Files.createDirectories(dir.resolve("bad/2026-12-18--10"));
        Files.writeString(bad.resolve("part-0-0"), "a.csv:2: no time\na.csv:3: no time\na.csv:4: no time\n");
        Files.writeString(bad.resolve("part-1-0"), "b.csv:2: no time\nb.csv: changed while it was read\nb.csv:9: no time\n");
        Files.writeString(bad.resolve(".part-2-0.inprogress"), "c.csv:2: not committed\n");
        assertEquals(java.util.List.of("b.csv: changed while it was read", "a.csv:2: no time", "a.csv:3: no time",
                "a.csv:4: no time", "b.csv:2: no time"), FleetSummary.firstBadLines(dir.resolve("bad"), 5));
    }

    @Test
    void missingFixesAreExit3() {
        String[] r = run("--osm", FleetRuns.MAP.toString(), "--fixes", dir.resolve("none.csv").toString(), "--out",
                dir.resolve("o").toString());
        assertEquals("3", r[0]);
        assertTrue(r[1].strip().endsWith("none.csv: cannot be read"), r[1]);
    }
}
