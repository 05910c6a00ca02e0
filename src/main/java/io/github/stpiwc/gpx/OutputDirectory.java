package io.github.stpiwc.gpx;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.AccessDeniedException;
import java.nio.file.DirectoryNotEmptyException;
import java.nio.file.DirectoryStream;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.time.LocalDateTime;
import java.time.format.DateTimeFormatter;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.stream.Stream;

/**
 * An output folder written all or nothing: files go to a staging folder inside it and are moved
 * into place only by {@link #commit()}, so a run that fails halfway leaves no half-written file.
 * Each run claims its own start-time stamp (the thesis's {@code yyyy_MM_dd_HH_mm_ss} prefix): a run
 * that starts in a second another run already claimed takes the next free second, so two runs
 * never overwrite each other's GPX files.
 */
public final class OutputDirectory implements AutoCloseable {

    private static final DateTimeFormatter STAMP = DateTimeFormatter.ofPattern("yyyy_MM_dd_HH_mm_ss");
    private static final String STAGING_PREFIX = ".staging-";

    private final Path dir;
    private final Path staging;
    private final String stamp;
    private final List<Path> staged = new ArrayList<>();
    private boolean done;

    private OutputDirectory(Path dir, Path staging, String stamp) {
        this.dir = dir;
        this.staging = staging;
        this.stamp = stamp;
    }

    /**
     * Creates the folder if missing, checks that it can be written, and claims a run stamp at or
     * after {@code start}.
     *
     * @throws OutputException when the folder cannot be created or written
     */
    public static OutputDirectory open(Path dir, LocalDateTime start) {
        try {
            Files.createDirectories(dir);
        } catch (FileAlreadyExistsException e) {
            throw new OutputException(dir + ": exists and is not a folder");
        } catch (IOException e) {
            throw new OutputException(dir + ": cannot create the output folder (" + reason(e) + ")");
        }
        if (!Files.isDirectory(dir)) {
            throw new OutputException(dir + ": exists and is not a folder");
        }
        LocalDateTime t = start.withNano(0);
        for (int attempt = 0; attempt < 3600; attempt++, t = t.plusSeconds(1)) {
            String stamp = STAMP.format(t);
            Path staging = dir.resolve(STAGING_PREFIX + stamp);
            try {
                Files.createDirectory(staging);
            } catch (FileAlreadyExistsException e) {
                continue;
            } catch (IOException e) {
                throw new OutputException(dir + ": cannot write in the output folder (" + reason(e) + ")");
            }
            if (stampInUse(dir, stamp)) {
                deleteQuietly(staging);
                continue;
            }
            return new OutputDirectory(dir, staging, stamp);
        }
        throw new OutputException(dir + ": no free run stamp in the hour after " + STAMP.format(start));
    }

    private static boolean stampInUse(Path dir, String stamp) {
        try (DirectoryStream<Path> s = Files.newDirectoryStream(dir, stamp + "_*")) {
            return s.iterator().hasNext();
        } catch (IOException e) {
            throw new OutputException(dir + ": cannot list the output folder (" + reason(e) + ")");
        }
    }

    private static String reason(IOException e) {
        if (e instanceof AccessDeniedException) {
            return "permission denied";
        }
        if (e instanceof DirectoryNotEmptyException) {
            return e.getMessage() + " is a folder that is not empty: move it away";
        }
        if (e instanceof FileSystemException f && f.getReason() != null) {
            return f.getFile() + ": " + f.getReason();
        }
        return String.valueOf(e.getMessage());
    }

    /** The run stamp that prefixes this run's file names. */
    public String stamp() {
        return stamp;
    }

    /** The folder the files land in. */
    public Path dir() {
        return dir;
    }

    /** Where to write a file that {@link #commit()} will move to {@code dir/name}. */
    public Path stage(String name) {
        if (done) {
            throw new IllegalStateException("already committed or aborted");
        }
        Path p = staging.resolve(name);
        staged.add(p);
        return p;
    }

    /**
     * Moves every staged file into place and removes the staging folder. When a move fails, the
     * files already moved are taken back, so the folder holds all of the run's files or none.
     */
    public void commit() {
        if (done) {
            throw new IllegalStateException("already committed or aborted");
        }
        List<Path> moved = new ArrayList<>();
        try {
            for (Path p : staged) {
                Path target = dir.resolve(p.getFileName());
                Files.move(p, target, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
                moved.add(target);
            }
        } catch (IOException e) {
            for (Path target : moved) {
                try {
                    Files.move(target, staging.resolve(target.getFileName()), StandardCopyOption.ATOMIC_MOVE);
                } catch (IOException ignored) {
                    // the staging folder is ours; close() removes what is in it
                }
            }
            throw new OutputException(dir + ": cannot move the output into place (" + reason(e) + ")");
        }
        done = true;
        deleteQuietly(staging);
    }

    /** Removes the staging folder and everything in it, unless committed. */
    @Override
    public void close() {
        if (!done) {
            deleteQuietly(staging);
            done = true;
        }
    }

    private static void deleteQuietly(Path p) {
        if (!Files.exists(p)) {
            return;
        }
        try (Stream<Path> s = Files.walk(p)) {
            s.sorted(Comparator.reverseOrder()).forEach(q -> {
                try {
                    Files.deleteIfExists(q);
                } catch (IOException e) {
                    throw new UncheckedIOException(e);
                }
            });
        } catch (IOException | UncheckedIOException e) {
            // the staging folder is hidden and named for its run; nothing else is touched
        }
    }
}
