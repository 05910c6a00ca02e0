package io.github.stpiwc.cli;

import io.github.stpiwc.InputException;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import picocli.CommandLine;
import picocli.CommandLine.ParameterException;

/**
 * No input is written over: an output file (an HTML report, a JSON or CSV table) that is one of the
 * run's inputs, by any name (a link, a hard link, {@code ./x/../x}), or a trip file of a folder of
 * trips, is a bad command line, told in one line naming both before anything is read.
 */
final class OutputPaths {

    /** An output that is an input: a bad command line whose one line says all (no hint to read the help). */
    static final class OutputIsInput extends ParameterException {
        private static final long serialVersionUID = 1L;

        OutputIsInput(CommandLine commandLine, String message) {
            super(commandLine, message);
        }
    }

    private OutputPaths() {
    }

    /**
     * Refuses an output that is an input, or two outputs that are one file.
     *
     * @param outputs the files the command writes, by flag ({@code null} values: not asked)
     * @param inputs  the files and folders it reads, by flag ({@code null} values and {@code -}: none)
     * @throws OutputIsInput naming both
     */
    static void refuseInputs(CommandLine commandLine, Map<String, Path> outputs, Map<String, Path> inputs) {
        List<Map.Entry<String, Path>> seen = new ArrayList<>();
        for (Map.Entry<String, Path> o : outputs.entrySet()) {
            Path out = o.getValue();
            if (out == null) {
                continue;
            }
            for (Map.Entry<String, Path> i : inputs.entrySet()) {
                Path in = i.getValue();
                if (in == null || in.toString().equals("-")) {
                    continue;
                }
                if (sameFile(out, in)) {
                    throw new OutputIsInput(commandLine, o.getKey() + " " + shown(out) + " is the " + i.getKey()
                            + (Files.isDirectory(in) ? " folder" : " file") + (out.equals(in) ? "" : " " + shown(in)) + ": writing it would overwrite the "
                            + "input; name another file");
                }
                if (Files.isDirectory(in) && readFrom(in, out, i.getKey().equals("--trip") ? 1 : 2)) {
                    throw new OutputIsInput(commandLine, o.getKey() + " " + shown(out) + " is a file the "
                            + i.getKey() + " folder " + shown(in) + " is read from: writing it could overwrite an "
                            + "input; name another file");
                }
            }
            for (Map.Entry<String, Path> before : seen) {
                if (sameFile(out, before.getValue())) {
                    throw new OutputIsInput(commandLine, before.getKey() + " " + shown(before.getValue()) + " and "
                            + o.getKey() + " " + shown(out) + " are one file: name two");
                }
            }
            seen.add(o);
        }
    }

    /** Whether two paths name one file: the same path once normalised, or, both existing, the same file. */
    static boolean sameFile(Path a, Path b) {
        if (a.toAbsolutePath().normalize().equals(b.toAbsolutePath().normalize())) {
            return true;
        }
        try {
            return Files.exists(a) && Files.exists(b) && Files.isSameFile(a, b);
        } catch (IOException | SecurityException e) {
            return false; // cannot tell: reading or writing it says why
        }
    }

    /**
     * Whether an input folder may read a file: a {@code .csv} or {@code .gpx} (a trip, a true route, a
     * peer's table) or an OSM map, at most {@code depth} folders down (a trip folder's files are right
     * in it; a dataset's and a peer's in a folder per track).
     */
    private static boolean readFrom(Path folder, Path file, int depth) {
        String name = file.getFileName() == null ? "" : file.getFileName().toString().toLowerCase(Locale.ROOT);
        if (!name.endsWith(".csv") && !name.endsWith(".gpx") && !name.endsWith(".osm") && !name.endsWith(".osm.gz")
                && !name.endsWith(".pbf")) {
            return false;
        }
        Path parent = file.toAbsolutePath().normalize().getParent();
        for (int d = 0; d < depth && parent != null; d++, parent = parent.getParent()) {
            if (sameFile(parent, folder)) {
                return true;
            }
        }
        return false;
    }

    private static String shown(Path p) {
        return InputException.printable(p.toString());
    }
}
