package io.github.stpiwc.fleet;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;
import org.apache.flink.api.common.JobExecutionResult;

/** The embedded launcher's last words on a run: its counts, its first bad lines, its exit code. */
final class FleetSummary {

    private FleetSummary() {
    }

    /**
     * Prints the run's line (and the first bad lines) and returns its exit code: 3 when every line was bad
     * or a file changed while it was read, 5 when there was no fix at all, 6 when no fix matched, else 0.
     */
    static int print(JobExecutionResult r, FleetOptions o, double seconds) throws IOException {
        long fixesIn = count(r, FleetJob.FIXES);
        long late = count(r, FleetJob.LATE_FIXES);
        long bad = count(r, FleetJob.BAD_LINES);
        long changed = count(r, FleetJob.CHANGED_FILES);
        long rows = count(r, FleetJob.ROWS);
        long matched = count(r, FleetJob.MATCHED);
        System.err.printf(Locale.ROOT, (FleetProgress.TTY ? "%n" : "")
                        + "%,d fixes in %.1f s (%,.0f fixes/s), %,d matches%s, %,d late%s, %,d bad lines%s%n",
                fixesIn, seconds, fixesIn / seconds, rows,
                o.out() == null ? "" : " in " + Path.of(o.out(), "matches"), late,
                late > 0 && o.out() != null ? " (" + Path.of(o.out(), "late") + ")" : "", bad,
                bad + changed > 0 && o.out() != null ? " (" + Path.of(o.out(), "bad") + ")" : "");
        if (bad + changed > 0 && o.out() != null) {
            firstBadLines(Path.of(o.out(), "bad"), 5).forEach(l -> System.err.println("stp-iwc-fleet: " + l));
        }
        if (changed > 0 || (fixesIn == 0 && bad > 0)) {
            return FleetMain.fail(3, changed > 0
                    ? changed + " file(s) changed while they were read: their matches may miss lines"
                    : "every line was bad: nothing to match");
        }
        if (fixesIn == 0) {
            return FleetMain.fail(5, "no fix in the input: nothing to match");
        }
        if (matched == 0) {
            return FleetMain.fail(6, "no fix matched a road of " + o.osm() + " (outputs written): is it the fleet's map?");
        }
        return 0;
    }

    /**
     * The first {@code n} lines of the committed part files of {@code bad/}, in file order, a changed
     * file's lines first (they say why lines may be missing); read line by line, so that a run with
     * millions of bad lines does not hold them.
     */
    static List<String> firstBadLines(Path bad, int n) throws IOException {
        List<String> changed = new ArrayList<>();
        List<String> other = new ArrayList<>();
        try (Stream<Path> files = Files.walk(bad)) {
            for (Path f : files.filter(Files::isRegularFile)
                    .filter(f -> !f.getFileName().toString().startsWith(".")).sorted().toList()) {
                try (Stream<String> lines = Files.lines(f)) {
                    lines.forEach(l -> {
                        List<String> to = l.contains(": changed while it was read") ? changed : other;
                        if (to.size() < n) {
                            to.add(l);
                        }
                    });
                }
            }
        }
        changed.addAll(other);
        return changed.subList(0, Math.min(n, changed.size()));
    }

    private static long count(JobExecutionResult r, String name) {
        Object v = r.getAccumulatorResult(name);
        return v instanceof Long l ? l : 0;
    }
}
