package io.github.stpiwc.osm;

import io.github.stpiwc.InputException;
import java.io.IOException;
import java.io.InputStream;
import java.util.zip.CRC32;
import java.util.zip.DataFormatException;
import java.util.zip.Inflater;

/**
 * The inflated bytes of a gzip file (RFC 1952): its members one after the other, as
 * {@code cat a.gz b.gz} or a parallel compressor makes them, each checked against its CRC-32 and
 * size. Unlike {@link java.util.zip.GZIPInputStream}, which stops silently at bytes after a member
 * that are not another member, such trailing bytes refuse the file ({@link MapRefusal}), naming the
 * byte where they start: a file damaged, or with something appended, is not read as if whole. Data
 * that ends inside a member is an {@link IOException} saying the file is cut short; a corrupt
 * member one saying so.
 */
final class GzipMembers extends InputStream {

    private static final int FHCRC = 2;
    private static final int FEXTRA = 4;
    private static final int FNAME = 8;
    private static final int FCOMMENT = 16;
    private static final int RESERVED = 0xe0;

    private final InputStream in;
    private final Inflater inflater = new Inflater(true);
    private final CRC32 crc = new CRC32();
    private final byte[] buffer = new byte[1 << 16];
    /** The bytes of {@link #buffer} not yet handed on, from {@code position} to {@code limit}. */
    private int position;
    private int limit;
    /** The byte of the file where {@link #buffer} starts. */
    private long bufferOffset;
    /** The bytes the current member has given, for its stated size. */
    private long memberBytes;
    private boolean end;
    private final byte[] one = new byte[1];

    /**
     * Reads a gzip stream positioned at its first member's header.
     *
     * @throws IOException when the header is cut short or is not gzip's
     */
    GzipMembers(InputStream in) throws IOException {
        this.in = in;
        header();
    }

    @Override
    public int read() throws IOException {
        int n = read(one, 0, 1);
        return n <= 0 ? -1 : one[0] & 0xff;
    }

    @Override
    public int read(byte[] b, int off, int len) throws IOException {
        if (len == 0) {
            return 0;
        }
        while (!end) {
            if (inflater.finished()) {
                // the bytes the inflater was given past the member's end are its trailer and what follows
                position = limit - inflater.getRemaining();
                trailer();
                continue;
            }
            if (inflater.needsInput()) {
                if (!fill()) {
                    throw cutShort();
                }
                inflater.setInput(buffer, position, limit - position);
                position = limit;
            }
            int n;
            try {
                n = inflater.inflate(b, off, len);
            } catch (DataFormatException e) {
                throw new IOException("the compressed data is corrupt (" + e.getMessage() + ")", e);
            }
            if (n > 0) {
                crc.update(b, off, n);
                memberBytes += n;
                return n;
            }
            if (inflater.needsDictionary()) {
                throw new IOException("the compressed data is corrupt (it asks for a preset dictionary)");
            }
        }
        return -1;
    }

    @Override
    public void close() throws IOException {
        inflater.end();
        in.close();
    }

    /** Refills the buffer when it is used up; false at the end of the file. */
    private boolean fill() throws IOException {
        if (position < limit) {
            return true;
        }
        bufferOffset += limit;
        position = 0;
        limit = 0;
        int n = in.read(buffer, 0, buffer.length);
        if (n <= 0) {
            return false;
        }
        limit = n;
        return true;
    }

    /** The next byte of the file, -1 at its end. */
    private int next() throws IOException {
        return fill() ? buffer[position++] & 0xff : -1;
    }

    private int nextOrCut() throws IOException {
        int b = next();
        if (b < 0) {
            throw cutShort();
        }
        return b;
    }

    private static IOException cutShort() {
        return new IOException("the compressed data ends early (the file is cut short)");
    }

    private long littleEndian(int bytes) throws IOException {
        long v = 0;
        for (int i = 0; i < bytes; i++) {
            v |= (long) nextOrCut() << (8 * i);
        }
        return v;
    }

    /** Reads a member's header: magic, method, flags and the optional fields they announce. */
    private void header() throws IOException {
        if (nextOrCut() != 0x1f || nextOrCut() != 0x8b) {
            throw new IOException("not gzip data");
        }
        headerAfterMagic();
    }

    /** The rest of a member's header, after its two magic bytes. */
    private void headerAfterMagic() throws IOException {
        int method = nextOrCut();
        int flags = nextOrCut();
        if (method != 8 || (flags & RESERVED) != 0) {
            throw new IOException("a gzip header of method " + method + " and flags " + flags
                    + " (only deflate, without reserved flags, is gzip)");
        }
        littleEndian(6); // modification time, extra flags, operating system
        if ((flags & FEXTRA) != 0) {
            for (long n = littleEndian(2); n > 0; n--) {
                nextOrCut();
            }
        }
        if ((flags & FNAME) != 0) {
            while (nextOrCut() != 0) {
                // the original file name, zero-terminated
            }
        }
        if ((flags & FCOMMENT) != 0) {
            while (nextOrCut() != 0) {
                // a comment, zero-terminated
            }
        }
        if ((flags & FHCRC) != 0) {
            littleEndian(2);
        }
        inflater.reset();
        crc.reset();
        memberBytes = 0;
    }

    /**
     * Reads a member's trailer and checks it; then either the file ends, or another member starts,
     * or the file is refused for the bytes that follow.
     */
    private void trailer() throws IOException {
        long storedCrc = littleEndian(4);
        long storedSize = littleEndian(4);
        if (storedCrc != crc.getValue()) {
            throw new IOException("the compressed data does not match its CRC-32 (the file is damaged)");
        }
        if (storedSize != (memberBytes & 0xffffffffL)) {
            throw new IOException("the compressed data gives " + memberBytes + " bytes, not the " + storedSize
                    + " its trailer states (the file is damaged)");
        }
        long at = bufferOffset + position;
        int b0 = next();
        if (b0 < 0) {
            end = true;
            return;
        }
        int b1 = next();
        if (b0 != 0x1f || b1 != 0x8b) {
            throw new MapRefusal("the gzip data ends at byte " + at + ", and the bytes after it are not gzip: the "
                    + "file is damaged or has something appended (its XML would be read as if whole)",
                    InputException.Remedy.NONE);
        }
        headerAfterMagic();
    }
}
