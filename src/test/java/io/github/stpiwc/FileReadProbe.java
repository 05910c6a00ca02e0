package io.github.stpiwc;

import java.io.FileOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.io.RandomAccessFile;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;

/**
 * A named pipe (FIFO) that records whether anyone opened it for reading. A writer thread blocks on
 * opening the pipe until a reader opens it too; if that reader is the code under test, the probe
 * records the read and serves {@code payload} (content that would show up in the result). After
 * the code under test is done, {@link #wasRead()} releases the writer itself and answers.
 */
public final class FileReadProbe implements AutoCloseable {

    private final Path fifo;
    private final AtomicBoolean readByOthers = new AtomicBoolean();
    private final AtomicBoolean released = new AtomicBoolean();
    private final Thread writer;

    private FileReadProbe(Path fifo, String payload) {
        this.fifo = fifo;
        this.writer = new Thread(() -> {
            try (OutputStream out = new FileOutputStream(fifo.toFile())) {
                if (!released.get()) {
                    readByOthers.set(true);
                    out.write(payload.getBytes(StandardCharsets.UTF_8));
                }
            } catch (IOException e) {
                // the reader went away: nothing more to record
            }
        }, "fifo-probe");
        writer.setDaemon(true);
        writer.start();
    }

    /** Makes a FIFO named {@code name} in {@code dir} (needs {@code mkfifo}, as on any Linux). */
    public static FileReadProbe create(Path dir, String name, String payload) throws IOException, InterruptedException {
        Path fifo = dir.resolve(name);
        Process p = new ProcessBuilder("mkfifo", fifo.toString()).inheritIO().start();
        if (!p.waitFor(10, TimeUnit.SECONDS) || p.exitValue() != 0) {
            throw new IOException("mkfifo " + fifo + " failed");
        }
        return new FileReadProbe(fifo, payload);
    }

    /** The {@code file:} URI of the pipe, to put in a {@code SYSTEM} identifier. */
    public String uri() {
        return fifo.toUri().toString();
    }

    /** Whether the pipe was opened for reading by anyone before this call. */
    public boolean wasRead() throws IOException, InterruptedException {
        released.set(true);
        // opened read-write, a FIFO never blocks: this lets a writer still waiting for a reader go on
        try (RandomAccessFile unblock = new RandomAccessFile(fifo.toFile(), "rw")) {
            writer.join(TimeUnit.SECONDS.toMillis(10));
        }
        return readByOthers.get();
    }

    @Override
    public void close() throws IOException, InterruptedException {
        wasRead();
    }
}
