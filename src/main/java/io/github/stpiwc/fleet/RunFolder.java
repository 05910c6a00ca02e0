package io.github.stpiwc.fleet;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Optional;
import java.util.Properties;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

/**
 * The output folder of one fleet run ({@code --out}) and what it says about earlier runs: a small
 * record of the run's options and state ({@value #RECORD}), its committed part files in
 * {@code matches/}, {@code late/} and {@code bad/}, and the folder of its retained checkpoints
 * (by default {@code OUT/.checkpoints}, Flink's {@code JOB_ID/chk-N/_metadata} below it).
 *
 * <p>A folder is used by one run only: a second run of the same options continues it
 * ({@code --resume}, from its latest completed checkpoint), another run starts over only when asked
 * ({@code --overwrite}); otherwise the folder is refused, so that a run never commits beside an
 * earlier run's rows.
 */
final class RunFolder {

    /** The record of the run that uses the folder: its options, its command, running or finished. */
    static final String RECORD = ".stp-iwc-fleet-run";
    /** The folders of committed output. */
    static final List<String> OUTPUTS = List.of("matches", "late", "bad");

    private static final Pattern CHECKPOINT = Pattern.compile("chk-(\\d+)");

    private final Path out;
    private final Path checkpoints;

    /** What to do with the folder, as the user asked. */
    enum Mode {
        /** a new run: refuse a folder that holds one */
        NEW,
        /** continue the stopped run of the same options */
        RESUME,
        /** remove the folder's run and start over */
        OVERWRITE
    }

    /** A folder refused for this run, with the one line that says why and what to do. */
    static final class Refused extends Exception {
        private static final long serialVersionUID = 1L;

        Refused(String message) {
            super(message);
        }
    }

    /**
     * @param out         the run's output folder
     * @param checkpoints the folder of its checkpoints; {@code null} for {@code OUT/.checkpoints}
     */
    RunFolder(Path out, Path checkpoints) {
        this.out = out.toAbsolutePath().normalize();
        this.checkpoints = checkpoints == null ? this.out.resolve(".checkpoints") : checkpoints.toAbsolutePath().normalize();
    }

    Path out() {
        return out;
    }

    /** The folder Flink writes checkpoints to (its {@code execution.checkpointing.dir}). */
    Path checkpoints() {
        return checkpoints;
    }

    /** Whether {@link #prepare} wrote the record of a new run rather than of one it continues. */
    private boolean recordMade;

    /**
     * Checks the folder against this run and readies it: on {@link Mode#OVERWRITE} the old run's output,
     * record and checkpoints are removed; the record is then written as running.
     *
     * @param options the run's options, as a text equal for equal runs
     * @param command the command line, shown again in the resume hint
     * @return the checkpoint to restore from ({@code chk-N} folder), empty to start from the input's start
     * @throws Refused when the folder holds another run, a finished one, or a stopped one not resumed
     */
    Optional<Path> prepare(String options, String command, Mode mode) throws Refused, IOException {
        Properties record = record();
        recordMade = record == null || mode == Mode.OVERWRITE;
        Optional<Path> restore = Optional.empty();
        if (mode == Mode.OVERWRITE) {
            clear();
        } else if (record == null) {
            if (holdsOutput()) {
                throw new Refused(out + " holds the output of another run (" + String.join("/, ", present())
                        + "/) and no record of it: give another --out, or --overwrite to remove it");
            }
        } else if ("finished".equals(record.getProperty("state"))) {
            throw new Refused(out + " holds a finished run (" + committedSummary() + "): give another --out, or"
                    + " --overwrite to start over");
        } else if (!options.equals(record.getProperty("options"))) {
            throw new Refused(out + " holds a stopped run of other options" + (mode == Mode.RESUME ? ", it cannot be"
                    + " resumed with these" : "") + ": " + differences(record.getProperty("options", ""), options)
                    + "; give another --out, or --overwrite to start over");
        } else if (mode == Mode.NEW) {
            throw new Refused(out + " holds a stopped run of these options (" + committedSummary() + "): add --resume"
                    + " to continue it from its last checkpoint, or --overwrite to start over");
        } else {
            restore = latestCheckpoint();
            if (restore.isEmpty()) {
                // no checkpoint completed, so nothing was committed: whatever is there is in progress
                clearOutputs();
            }
        }
        Files.createDirectories(out);
        write(options, command, "running");
        return restore;
    }

    /**
     * The run stopped before its job began (an input refused up front): a record this run made is
     * taken back, so that the folder is as a new run finds it; a stopped run it was to resume stays.
     */
    void abandon() throws IOException {
        if (recordMade) {
            Files.deleteIfExists(out.resolve(RECORD));
        }
    }

    /**
     * Marks the run finished and tidies the folder: the in-progress part files a killed attempt left
     * (never committed, hidden) and the checkpoints, which nothing resumes any more.
     */
    void finish(String options, String command) throws IOException {
        for (String o : OUTPUTS) {
            try (Stream<Path> files = walk(out.resolve(o))) {
                for (Path f : files.filter(RunFolder::inProgress).toList()) {
                    Files.deleteIfExists(f);
                }
            }
        }
        delete(checkpoints);
        write(options, command, "finished");
    }

    /**
     * The latest completed checkpoint under the checkpoint folder: the {@code chk-N} with a
     * {@code _metadata} file and the highest N, of the job folder written last.
     */
    Optional<Path> latestCheckpoint() throws IOException {
        // read while a running job writes and removes checkpoints: a folder gone meanwhile is passed over
        Path best = null;
        long bestJob = Long.MIN_VALUE;
        long bestN = -1;
        for (Path job : list(checkpoints)) {
            for (Path chk : list(job)) {
                long n = checkpointNumber(chk);
                long t = modified(job);
                if (n >= 0 && Files.isRegularFile(chk.resolve("_metadata"))
                        && (t > bestJob || t == bestJob && n > bestN)) {
                    best = chk;
                    bestJob = t;
                    bestN = n;
                }
            }
        }
        return Optional.ofNullable(best);
    }

    private static List<Path> list(Path dir) {
        try (Stream<Path> s = Files.list(dir)) {
            return s.filter(Files::isDirectory).toList();
        } catch (IOException | UncheckedIOException e) {
            return List.of();
        }
    }

    /** The committed rows and part files of {@code matches/}, as "N rows in F files". */
    String committedSummary() throws IOException {
        long[] rf = committed();
        return String.format(java.util.Locale.ROOT, "%,d rows committed in %,d files of %s", rf[0], rf[1],
                out.resolve("matches"));
    }

    /** The committed rows (header lines left out) and part files of {@code matches/}. */
    long[] committed() throws IOException {
        long rows = 0;
        long files = 0;
        try (Stream<Path> all = walk(out.resolve("matches"))) {
            for (Path f : all.filter(Files::isRegularFile).filter(f -> !f.getFileName().toString().startsWith("."))
                    .toList()) {
                try (Stream<String> lines = Files.lines(f, StandardCharsets.UTF_8)) {
                    rows += Math.max(0, lines.count() - 1);
                }
                files++;
            }
        }
        return new long[] {rows, files};
    }

    private boolean holdsOutput() {
        return !present().isEmpty();
    }

    private List<String> present() {
        List<String> p = new ArrayList<>();
        for (String o : OUTPUTS) {
            if (Files.exists(out.resolve(o))) {
                p.add(o);
            }
        }
        if (Files.exists(checkpoints)) {
            p.add(out.relativize(checkpoints).toString());
        }
        return p;
    }

    private Properties record() throws IOException {
        Path f = out.resolve(RECORD);
        if (!Files.isRegularFile(f)) {
            return null;
        }
        Properties p = new Properties();
        try (var r = Files.newBufferedReader(f, StandardCharsets.UTF_8)) {
            p.load(r);
        }
        return p;
    }

    private void write(String options, String command, String state) throws IOException {
        Properties p = new Properties();
        p.setProperty("options", options);
        p.setProperty("command", command);
        p.setProperty("state", state);
        Path tmp = out.resolve(RECORD + ".tmp");
        try (var w = Files.newBufferedWriter(tmp, StandardCharsets.UTF_8)) {
            p.store(w, "the stp-iwc-fleet run of this folder (--resume continues it, --overwrite starts over)");
        }
        Files.move(tmp, out.resolve(RECORD), java.nio.file.StandardCopyOption.REPLACE_EXISTING,
                java.nio.file.StandardCopyOption.ATOMIC_MOVE);
    }

    private void clear() throws IOException {
        clearOutputs();
        delete(checkpoints);
        Files.deleteIfExists(out.resolve(RECORD));
    }

    private void clearOutputs() throws IOException {
        for (String o : OUTPUTS) {
            delete(out.resolve(o));
        }
    }

    /** The first option that differs between two runs' option texts, as "was X, now Y". */
    static String differences(String was, String now) {
        int i = 0;
        while (i < was.length() && i < now.length() && was.charAt(i) == now.charAt(i)) {
            i++;
        }
        int from = Math.max(was.lastIndexOf(' ', i), was.lastIndexOf('(', i)) + 1;
        from = Math.min(from, Math.min(was.length(), now.length()));
        return "was " + field(was, from) + ", now " + field(now, from);
    }

    private static String field(String s, int from) {
        int end = from;
        while (end < s.length() && ",)".indexOf(s.charAt(end)) < 0) {
            end++;
        }
        return s.substring(from, end).strip();
    }

    private static boolean inProgress(Path f) {
        String n = f.getFileName().toString();
        return n.startsWith(".") && n.contains(".inprogress");
    }

    private static long checkpointNumber(Path chk) {
        Matcher m = CHECKPOINT.matcher(chk.getFileName().toString());
        return m.matches() ? Long.parseLong(m.group(1)) : -1;
    }

    private static long modified(Path p) {
        try {
            return Files.getLastModifiedTime(p).toMillis();
        } catch (IOException e) {
            return 0;
        }
    }

    private static Stream<Path> walk(Path dir) throws IOException {
        return Files.isDirectory(dir) ? Files.walk(dir) : Stream.empty();
    }

    private static void delete(Path dir) throws IOException {
        if (!Files.exists(dir)) {
            return;
        }
        try (Stream<Path> all = Files.walk(dir)) {
            for (Path p : all.sorted(Comparator.reverseOrder()).toList()) {
                try {
                    Files.deleteIfExists(p);
                } catch (IOException e) {
                    throw new UncheckedIOException(e);
                }
            }
        } catch (UncheckedIOException e) {
            throw e.getCause();
        }
    }
}
