package io.github.stpiwc.gpx;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.AccessDeniedException;
import java.nio.file.DirectoryNotEmptyException;
import java.nio.file.DirectoryStream;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.time.Duration;
import java.time.Instant;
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
 * never overwrite each other's GPX files. A staging folder left by a run that was killed before it
 * could clean up (its owner process is gone) is removed by the next run in the same folder.
 */
public final class OutputDirectory implements AutoCloseable {

    private static final DateTimeFormatter STAMP = DateTimeFormatter.ofPattern("yyyy_MM_dd_HH_mm_ss");
    private static final String STAGING_PREFIX = ".staging-";
    /** In each staging folder: the pid and start time of the process that owns it. */
    private static final String OWNER = ".owner";
    /** A staging folder without an owner file is taken as abandoned only when this old. */
    private static final Duration UNOWNED_GRACE = Duration.ofHours(1);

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
        removeAbandonedStaging(dir);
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
            try {
                Files.writeString(staging.resolve(OWNER), ownerOf(ProcessHandle.current()));
            } catch (IOException e) {
                deleteQuietly(staging);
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

    /** A process as an owner file names it: its pid, and its start time where the system tells it. */
    private static String ownerOf(ProcessHandle p) {
        return p.pid() + " " + p.info().startInstant().map(Instant::toString).orElse("-");
    }

    /** Removes the staging folders of runs whose process no longer exists. */
    private static void removeAbandonedStaging(Path dir) {
        try (DirectoryStream<Path> s = Files.newDirectoryStream(dir, STAGING_PREFIX + "*")) {
            for (Path staging : s) {
                if (Files.isDirectory(staging, LinkOption.NOFOLLOW_LINKS) && abandoned(staging)) {
                    deleteQuietly(staging);
                }
            }
        } catch (IOException e) {
            // left for the next run: a folder we cannot list is reported when we write to it
        }
    }

    private static boolean abandoned(Path staging) throws IOException {
        Path owner = staging.resolve(OWNER);
        if (!Files.isRegularFile(owner)) {
            // a run that has just made its folder, or one too old to matter
            return Files.getLastModifiedTime(staging).toInstant().isBefore(Instant.now().minus(UNOWNED_GRACE));
        }
        String[] f = Files.readString(owner).trim().split(" ");
        long pid;
        try {
            pid = Long.parseLong(f[0]);
        } catch (NumberFormatException e) {
            return false;
        }
        // a live process with that pid owns the folder only if it started when the owner did
        return ProcessHandle.of(pid).map(p -> isZombie(pid) || !ownerOf(p).equals(String.join(" ", f)))
                .orElse(true);
    }

    /**
     * Whether a process has ended but is not yet reaped by its parent (Linux): the JDK counts it as
     * alive, and in a container whose first process reaps nothing it stays so.
     */
    private static boolean isZombie(long pid) {
        try {
            String stat = Files.readString(Path.of("/proc", Long.toString(pid), "stat"));
            // "pid (command) state ...": the command may hold spaces and parentheses
            int close = stat.lastIndexOf(')');
            return close > 0 && close + 2 < stat.length() && stat.charAt(close + 2) == 'Z';
        } catch (IOException | RuntimeException e) {
            return false;
        }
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
