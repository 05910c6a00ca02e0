package io.github.stpiwc.cli;

import io.github.stpiwc.InputException;
import io.github.stpiwc.api.MapMatching;
import io.github.stpiwc.flags.Remedies;
import io.github.stpiwc.trajectory.Trajectory;
import io.github.stpiwc.trajectory.TripOptions;
import io.github.stpiwc.trajectory.TripReader;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Collectors;

/**
 * The trip files of a {@code match} run: {@code --trip} (a file, a folder, or {@code -}) or the
 * tracks of {@code --dataset}. An entry of a folder that is not a regular file (a named pipe, which
 * reading would wait on forever) is never opened and is said on stderr; a file that cannot be read
 * stops the run, or with {@code --skip-bad-trips} is said on stderr and skipped, the others matched,
 * the files skipped listed at the end and the run's exit code 3.
 */
final class TripFiles {

    /** The most files the closing line names; it counts the rest. */
    private static final int NAMED = 10;

    private final Path trip;
    private final boolean dataset;
    private final boolean skipBad;
    private final TripOptions options;
    private final PrintWriter err;
    /** The files skipped as unreadable, with why. */
    private final List<InputException> skipped = new ArrayList<>();
    private int read;

    TripFiles(Path trip, Path dataset, boolean skipBad, TripOptions options, PrintWriter err) {
        this.trip = dataset != null ? dataset : trip;
        this.dataset = dataset != null;
        this.skipBad = skipBad;
        this.options = options;
        this.err = err;
    }

    /** The trips of {@code --trip}. */
    List<Trajectory> trips() {
        if (trip.toString().equals("-")) {
            return MapMatching.readTrips(System.in, "-", options);
        }
        if (!Files.isDirectory(trip)) {
            return MapMatching.readTrips(trip, options);
        }
        TripReader.Folder folder;
        try {
            folder = MapMatching.readTripFolder(trip, options, skipBad);
        } catch (InputException e) {
            throw withSkipHint(e);
        }
        for (TripReader.Skipped s : folder.skipped()) {
            if (s.error() == null) {
                MatchCommand.say(err, "stp-iwc: warning: " + s.file() + " skipped: " + s.why());
            } else {
                skip(s.error());
            }
        }
        read = folder.trips().size();
        return folder.trips();
    }

    /** The trips of a dataset's track file, or none when it is skipped. */
    List<Trajectory> ofTrack(Path file) {
        try {
            List<Trajectory> trips = MapMatching.readTrips(file, options);
            read += trips.size();
            return trips;
        } catch (InputException e) {
            if (!skipBad) {
                throw withSkipHint(e);
            }
            skip(e);
            return List.of();
        }
    }

    private void skip(InputException e) {
        skipped.add(e);
        MatchCommand.say(err, "stp-iwc: warning: skipped " + e.messageWithRemedy(Remedies.inFlags(e.remedy())));
    }

    /** Refuses a run of which every trip file was skipped: nothing is left to match. */
    void refuseWhenNoneRead() {
        if (read == 0 && !skipped.isEmpty()) {
            throw new InputException(trip, 0, 0, "no trip file could be read: " + skipped.size() + " skipped ("
                    + names() + ")");
        }
    }

    /**
     * Says on stderr, after the run, which files were skipped.
     *
     * @return whether any was: the run's exit code is then 3
     */
    boolean tellSkipped(PrintWriter stderr) {
        if (skipped.isEmpty()) {
            return false;
        }
        MatchCommand.say(stderr, "stp-iwc: " + skipped.size() + " trip file" + (skipped.size() == 1 ? "" : "s")
                + " of " + trip + " skipped as unreadable, the others matched (exit code " + ExitCodes.BAD_INPUT + "): "
                + names());
        stderr.flush();
        return true;
    }

    private String names() {
        String named = skipped.stream().limit(NAMED).map(e -> String.valueOf(e.file())).collect(Collectors.joining(", "));
        return skipped.size() > NAMED ? named + " and " + (skipped.size() - NAMED) + " more" : named;
    }

    /** A file of a folder that stops the run, its line saying how to match the folder's other trips. */
    private InputException withSkipHint(InputException e) {
        if (skipBad || e.file() == null || e.file().equals(trip) || (!dataset && !Files.isDirectory(trip))) {
            return e;
        }
        String words = Remedies.inFlags(e.remedy());
        String hint = "--skip-bad-trips to match the other trips of " + trip;
        return new InputException(e.file(), e.line(), e.column(), e.problem() + (words.isEmpty() ? " (or use " + hint
                + ")" : words.substring(0, words.length() - 1) + ", or " + hint + ")"), e);
    }
}
