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
import java.util.Comparator;
import java.util.HashSet;
import java.util.Set;
import java.util.stream.Stream;

/**
 * An output folder that holds one folder per run, each written all or nothing: a run's files go to
 * a hidden staging folder and {@link #commit()} renames it, in one atomic move, to the run's folder
 * {@code <stamp>/}, so a run that fails halfway leaves nothing half-written. Each run claims its own
 * start-time stamp (the thesis's {@code yyyy_MM_dd_HH_mm_ss}): a run that starts in a second another
 * run already claimed takes the next free second. After a commit, the link {@code latest} points to
 * the run's folder (or, where the file system has no symbolic links, {@code latest.txt} names it). A
 * staging folder left by a run that was killed before it could clean up (its owner process is gone)
 * is removed by the next run in the same folder; a run stopped by a signal it can answer (SIGTERM,
 * Ctrl-C) removes its own on the way out.
 */
public final class OutputDirectory implements AutoCloseable {

    private static final DateTimeFormatter STAMP = DateTimeFormatter.ofPattern("yyyy_MM_dd_HH_mm_ss");
    private static final String STAGING_PREFIX = ".staging-";
    /** In each staging folder: the pid and start time of the process that owns it. */
    private static final String OWNER = ".owner";
    /** The link to the latest run's folder. */
    public static final String LATEST = "latest";
    /** A staging folder without an owner file is taken as abandoned only when this old. */
    private static final Duration UNOWNED_GRACE = Duration.ofHours(1);

    private final Path dir;
    private final Path staging;
    private final String stamp;
    private boolean done;
    /** What names the run after its commit: {@code dir/latest}, {@code dir/latest.txt}, or nothing ({@code null}). */
    private Path latest;
    /** Folders of the staging folder made so far (the staging folder itself exists from the start). */
    private final Set<Path> made = new HashSet<>();
    /** Removes the staging folder when the JVM is stopped (SIGTERM, SIGINT) before commit or close. */
    private final Thread onShutdown;
    /** Whether the JVM is stopping: no folder is made in the staging folder any more. Guarded by {@link #made}. */
    private boolean stopping;
    /** How long a stopping JVM goes on removing a staging folder that its writers still write in. */
    private static final Duration REMOVAL = Duration.ofSeconds(2);

    private OutputDirectory(Path dir, Path staging, String stamp) {
        this.dir = dir;
        this.staging = staging;
        this.stamp = stamp;
        this.made.add(staging);
        this.onShutdown = new Thread(this::removeOnStop, "remove " + staging.getFileName());
        Runtime.getRuntime().addShutdownHook(onShutdown);
    }

    /**
     * The JVM is stopping before the run was committed: the staging folder is removed while the run's
     * writers may still be writing in it (they run until the JVM halts), so no folder is made in it
     * any more, and it is removed again until it is gone (a file a writer created meanwhile keeps
     * its folder from being removed).
     */
    private void removeOnStop() {
        synchronized (made) {
            stopping = true;
        }
        long deadline = System.nanoTime() + REMOVAL.toNanos();
        deleteQuietly(staging);
        while (Files.exists(staging, LinkOption.NOFOLLOW_LINKS) && System.nanoTime() < deadline) {
            try {
                Thread.sleep(10);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return;
            }
            deleteQuietly(staging);
        }
    }

    /** The run is over (committed or closed): the JVM's stop no longer concerns its staging folder. */
    private void release() {
        try {
            Runtime.getRuntime().removeShutdownHook(onShutdown);
        } catch (IllegalStateException e) {
            // the JVM is stopping: the hook runs, and finds nothing or the abandoned staging folder
        }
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
            throw new OutputException(notAFolder(dir));
        } catch (IOException e) {
            throw new OutputException(dir + ": cannot create the output folder (" + reason(e) + ")");
        }
        if (!Files.isDirectory(dir)) {
            throw new OutputException(notAFolder(dir));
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

    /**
     * Why a folder could not be made: the folder, or the first of its parents, that is a link to
     * nothing (a dangling link, which {@code mkdir} sees as there) or that exists and is no folder.
     */
    private static String notAFolder(Path dir) {
        for (Path p = dir; p != null; p = p.getParent()) {
            if (Files.isSymbolicLink(p) && !Files.exists(p)) {
                String target;
                try {
                    target = String.valueOf(Files.readSymbolicLink(p));
                } catch (IOException e) {
                    target = "?";
                }
                return p + ": is a link to " + target + ", which does not exist: make that folder, or remove the link";
            }
            if (Files.exists(p) && !Files.isDirectory(p)) {
                return p + ": exists and is not a folder";
            }
        }
        return dir + ": exists and is not a folder";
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
        if (Files.exists(dir.resolve(stamp), LinkOption.NOFOLLOW_LINKS)) {
            return true;
        }
        // the files of a run written before runs had their own folders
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

    /** The folder {@link #commit()} makes of this run: {@code dir/<stamp>}. */
    public Path runFolder() {
        return dir.resolve(stamp);
    }

    /**
     * Where to write a file that {@link #commit()} will put at {@code dir/<stamp>/name}; {@code name}
     * may name a subfolder ({@code trip/file}), which is created.
     */
    public Path stage(String name) {
        if (done) {
            throw new IllegalStateException("already committed or aborted");
        }
        Path p = staging.resolve(name).normalize();
        if (!p.startsWith(staging) || p.equals(staging)) {
            throw new IllegalArgumentException("not a file name inside the run: " + name);
        }
        synchronized (made) {
            if (stopping) {
                throw new OutputException(dir + ": the run is being stopped");
            }
            if (made.add(p.getParent())) {
                try {
                    Files.createDirectories(p.getParent());
                } catch (IOException e) {
                    throw new OutputException(dir + ": cannot write in the output folder (" + reason(e) + ")");
                }
            }
        }
        return p;
    }

    /**
     * Makes a folder of the run ({@code dir/<stamp>/name} once committed) now: a trip's folder, made
     * before its trip is matched, so that a name the file system refuses stops the run before any work.
     *
     * @throws OutputException when it cannot be made
     */
    public Path stageFolder(String name) {
        if (name.isEmpty() || name.equals(".") || name.equals("..") || name.contains("/") || name.contains("\\")) {
            throw new IllegalArgumentException("not a folder name right in the run: " + name);
        }
        return stage(name + "/" + OWNER).getParent();
    }

    /**
     * Renames the staging folder to the run's folder, in one atomic move, and points {@code latest}
     * at it: the output folder holds all of the run's files or none of them.
     */
    public void commit() {
        if (done) {
            throw new IllegalStateException("already committed or aborted");
        }
        try {
            Files.deleteIfExists(staging.resolve(OWNER));
            Files.move(staging, runFolder(), StandardCopyOption.ATOMIC_MOVE);
        } catch (IOException e) {
            throw new OutputException(dir + ": cannot move the output into place (" + reason(e) + ")");
        }
        done = true;
        release();
        latest = pointLatestAtThisRun();
    }

    /**
     * What names this run as the latest since its commit: the link {@code dir/latest}, the file
     * {@code dir/latest.txt} (where links cannot be made, or {@code latest} is not this tool's link), or
     * {@code null} when neither could be written (the run's own folder is in place all the same).
     */
    public Path latest() {
        return latest;
    }

    /** Whether {@code latest} is a link this tool made: to a run's folder beside it, by its stamp. */
    private static boolean ours(Path link) {
        try {
            return Files.isSymbolicLink(link) && LATEST_TEXT.matcher(Files.readSymbolicLink(link).toString()).matches();
        } catch (IOException | UnsupportedOperationException e) {
            return false;
        }
    }

    /** The text of a {@code latest.txt}, and the target of a {@code latest} link: a run's stamp (on one line). */
    private static final java.util.regex.Pattern LATEST_TEXT = java.util.regex.Pattern.compile(
            "\\d{4}(_\\d{2}){5}\\R?");

    /**
     * Points {@code dir/latest} at this run's folder, replacing the link in one move; where links
     * cannot be made, or {@code latest} is something else than this tool's link (the user's own folder,
     * file or link, never replaced), writes the stamp to {@code dir/latest.txt} instead, unless that too is a file
     * of the user's. The run's own folder is already in place either way.
     *
     * @return what names the run, or {@code null} for nothing
     */
    private Path pointLatestAtThisRun() {
        Path link = dir.resolve(LATEST);
        if (!Files.exists(link, LinkOption.NOFOLLOW_LINKS) || ours(link)) {
            Path fresh = dir.resolve(STAGING_PREFIX + stamp + "-latest");
            try {
                Files.deleteIfExists(fresh);
                Files.createSymbolicLink(fresh, Path.of(stamp));
                Files.move(fresh, link, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
                return link;
            } catch (IOException | UnsupportedOperationException e) {
                deleteQuietly(fresh);
            }
        }
        Path text = dir.resolve(LATEST + ".txt");
        try {
            if (Files.exists(text, LinkOption.NOFOLLOW_LINKS) && !(Files.isRegularFile(text, LinkOption.NOFOLLOW_LINKS)
                    && Files.size(text) < 64 && LATEST_TEXT.matcher(Files.readString(text)).matches())) {
                return null; // not one this tool wrote
            }
            AtomicFile.write(text, p -> Files.writeString(p, stamp + "\n"));
            return text;
        } catch (IOException | RuntimeException e) {
            return null; // the run is in place; only the pointer to it is missing, and its stamp was printed
        }
    }

    /** Removes the staging folder and everything in it, unless committed. */
    @Override
    public void close() {
        if (!done) {
            deleteQuietly(staging);
            done = true;
            release();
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
