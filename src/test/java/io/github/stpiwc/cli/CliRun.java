package io.github.stpiwc.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.regex.Pattern;
import java.util.stream.Stream;

/**
 * One in-process run of the command line: its exit code and what it printed.
 *
 * @param exitCode what {@link Main#run} returned
 * @param out      standard output
 * @param err      standard error
 */
record CliRun(int exitCode, String out, String err) {

    static CliRun of(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int code = Main.run(args, new PrintWriter(out), new PrintWriter(err));
        return new CliRun(code, out.toString(), err.toString());
    }

    /**
     * Asserts a failed run: the exit code, exactly one line on stderr of the form
     * {@code stp-iwc: FILE:LOCATION: ...PROBLEM...}, and no stack trace anywhere.
     *
     * @param location {@code "4"} for a line, {@code "4:"} for a line and any column, {@code "4:17"}
     *                 for both exactly, or {@code ""} for none
     */
    CliRun assertFailed(int expectedExitCode, Path file, String location, String problem) {
        String where = location.isEmpty() ? "" : ":" + (location.endsWith(":")
                ? Pattern.quote(location) + "\\d+" : Pattern.quote(location));
        Pattern expected = Pattern.compile("stp-iwc: " + Pattern.quote(file.toString()) + where + ": .*"
                + Pattern.quote(problem) + ".*");
        assertEquals(expectedExitCode, exitCode, err);
        List<String> lines = err.lines().toList();
        assertEquals(1, lines.size(), "one line on stderr, got: " + err);
        assertTrue(expected.matcher(lines.get(0)).matches(), "stderr " + lines.get(0) + " should match " + expected);
        assertFalse(err.contains("\tat ") || out.contains("\tat "), "a stack trace was printed");
        assertFalse(err.contains("Exception"), "an exception name was printed: " + err);
        return this;
    }

    /** Asserts that a folder holds no file at all (hidden staging files included), or does not exist. */
    static void assertNothingIn(Path dir) {
        if (!Files.exists(dir)) {
            return;
        }
        try (Stream<Path> s = Files.walk(dir)) {
            List<Path> left = s.filter(p -> !p.equals(dir)).toList();
            assertEquals(List.of(), left, "a failed run left files in " + dir);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** The folder of the latest run in an output folder. */
    static Path latest(Path out) {
        return out.resolve("latest");
    }

    /** Files directly in a folder whose names end with {@code suffix}. */
    static List<String> filesIn(Path dir, String suffix) {
        try (Stream<Path> s = Files.list(dir)) {
            return s.map(p -> p.getFileName().toString()).filter(n -> n.endsWith(suffix)).sorted().toList();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
