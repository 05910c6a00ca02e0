package io.github.stpiwc.trajectory;

import io.github.stpiwc.InputException;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

/** What a folder's entry is when it is not a regular file, as a message says it; found without opening it. */
final class EntryKinds {

    /** The file type bits of a Unix mode, and the types among them. */
    private static final int TYPE = 0170000;
    private static final int FIFO = 0010000;
    private static final int CHARACTER_DEVICE = 0020000;
    private static final int BLOCK_DEVICE = 0060000;
    private static final int SOCKET = 0140000;

    private EntryKinds() {
    }

    /** "a named pipe (FIFO)", "a folder", "a link to nothing (target)", ... */
    static String of(Path p) {
        if (Files.isSymbolicLink(p) && !Files.exists(p)) {
            String target;
            try {
                target = InputException.printable(Files.readSymbolicLink(p).toString());
            } catch (IOException | UnsupportedOperationException e) {
                target = "?";
            }
            return "a link to nothing (" + target + ")";
        }
        if (Files.isDirectory(p)) {
            return "a folder";
        }
        try {
            int mode = (Integer) Files.getAttribute(p, "unix:mode");
            switch (mode & TYPE) {
                case FIFO:
                    return "a named pipe (FIFO)";
                case SOCKET:
                    return "a socket";
                case CHARACTER_DEVICE:
                    return "a character device";
                case BLOCK_DEVICE:
                    return "a block device";
                default:
                    break;
            }
        } catch (IOException | UnsupportedOperationException | IllegalArgumentException | ClassCastException e) {
            // no Unix modes here: said without the type
        }
        return "a special file";
    }
}
