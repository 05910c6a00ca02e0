package io.github.stpiwc.osm;

import io.github.stpiwc.InputException;
import java.io.FilterInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;

/**
 * The bytes of a map's XML on their way to the parser (inflated, for gzip), within two budgets of
 * its {@link LoadOptions}: the bytes in all ({@link LoadOptions#maxBytes()}) and the bytes of one
 * piece of markup the parser holds whole ({@link LoadOptions#maxStringBytes()}): a tag with its
 * attributes, a comment, a processing instruction, a CDATA section or a declaration. The SAX parser
 * reads a tag's attributes whole into the heap before it hands the element on, so that a gzip of
 * 780 kB holding one attribute of 768 MiB would exhaust any heap; here it is refused once the tag
 * passes the budget, naming the byte of the XML (as inflated) where it starts: the parser reads
 * ahead of the line it reports, and counting lines here would double the cost of a byte. Text
 * between tags, which the parser hands on in pieces, is not bounded but by the bytes in all.
 *
 * <p>The markup is followed byte by byte (UTF-8 and the encodings an OSM file uses keep {@code <},
 * {@code >} and quotes as single bytes): a tag ends at the first {@code >} outside quotes, a
 * comment at {@code -->}, a CDATA section at {@code ]]>}, a processing instruction at {@code ?>}.
 */
final class XmlGuard extends FilterInputStream {

    private static final int TEXT = 0;
    /** After {@code <}: what kind of markup it opens is told by the next bytes. */
    private static final int OPEN = 1;
    /** After {@code <!}. */
    private static final int BANG = 2;
    /** After {@code <!-}. */
    private static final int BANG_DASH = 3;
    private static final int TAG = 4;
    private static final int DOUBLE_QUOTED = 5;
    private static final int SINGLE_QUOTED = 6;
    private static final int COMMENT = 7;
    private static final int CDATA = 8;
    private static final int PI = 9;
    /** Bytes of the name of a tag kept for the message. */
    private static final int NAME_BYTES = 32;

    private final long maxBytes;
    private final int maxMarkupBytes;
    private long bytes;
    private int state = TEXT;
    /** The offset in the stream of the markup being read, its first {@code <}. */
    private long markupStart;
    /** The last two bytes of a comment, CDATA section or processing instruction, for its end. */
    private int last2;
    private final byte[] name = new byte[NAME_BYTES];
    private int nameLength;
    private boolean naming;
    private int kind;
    private final byte[] one = new byte[1];

    XmlGuard(InputStream in, LoadOptions budgets) {
        super(in);
        this.maxBytes = budgets.maxBytes();
        this.maxMarkupBytes = budgets.maxStringBytes();
    }

    @Override
    public int read() throws IOException {
        int n = read(one, 0, 1);
        return n <= 0 ? -1 : one[0] & 0xff;
    }

    @Override
    public int read(byte[] b, int off, int len) throws IOException {
        int n = super.read(b, off, len);
        if (n > 0) {
            bytes += n;
            scan(b, off, off + n);
            if (bytes > maxBytes) {
                throw new MapRefusal("map refused: its XML passes the budget of " + maxBytes + " uncompressed bytes",
                        InputException.Remedy.MAP_BYTES);
            }
        }
        return n;
    }

    @Override
    public long skip(long n) throws IOException {
        // every byte is looked at: skipping reads
        byte[] buffer = new byte[(int) Math.min(8192, Math.max(1, n))];
        long left = n;
        while (left > 0) {
            int k = read(buffer, 0, (int) Math.min(buffer.length, left));
            if (k < 0) {
                break;
            }
            left -= k;
        }
        return n - left;
    }

    @Override
    public boolean markSupported() {
        return false;
    }

    /** Does not close the stream: the parser closes what it reads at its end, and the reader reads on. */
    @Override
    public void close() {
        // the reader closes the file
    }

    /**
     * Follows the markup through bytes {@code from .. to - 1} of {@code b}: one tight loop per state,
     * each looking for the few bytes that end it, so that the bytes cost little more than being
     * read. The length of a piece of markup is checked where it ends and at the end of each read.
     */
    private void scan(byte[] b, int from, int to) throws MapRefusal {
        // b[to - 1] is the stream's byte bytes - 1: offsets of markup are in the stream
        long base = bytes - to;
        int s = state;
        int i = from;
        while (i < to) {
            switch (s) {
                case TEXT -> {
                    while (i < to) {
                        byte c = b[i++];
                        if (c == '<') {
                            s = OPEN;
                            markupStart = base + i - 1;
                            nameLength = 0;
                            naming = true;
                            kind = TAG;
                            break;
                        }
                    }
                }
                case OPEN -> {
                    byte c = b[i++];
                    if (c == '!') {
                        s = BANG;
                        naming = false;
                    } else if (c == '?') {
                        s = PI;
                        kind = PI;
                        naming = false;
                        last2 = 0;
                    } else {
                        s = TAG;
                        name(c);
                        if (c == '>') {
                            s = TEXT;
                        }
                    }
                }
                case BANG -> {
                    byte c = b[i++];
                    s = c == '-' ? BANG_DASH : c == '[' ? CDATA : TAG;
                    kind = s == CDATA ? CDATA : s == TAG ? BANG : kind;
                    last2 = 0;
                    if (c == '>') {
                        s = TEXT;
                    }
                }
                case BANG_DASH -> {
                    byte c = b[i++];
                    s = c == '-' ? COMMENT : TAG;
                    kind = s == COMMENT ? COMMENT : BANG;
                    last2 = 0;
                    if (c == '>') {
                        s = TEXT;
                    }
                }
                case TAG -> {
                    while (naming && i < to) {
                        byte c = b[i];
                        name(c);
                        if (naming) {
                            i++;
                        }
                    }
                    while (i < to) {
                        byte c = b[i++];
                        if (c == '"') {
                            s = DOUBLE_QUOTED;
                            break;
                        }
                        if (c == '\'') {
                            s = SINGLE_QUOTED;
                            break;
                        }
                        if (c == '>') {
                            s = TEXT;
                            ended(base + i);
                            break;
                        }
                    }
                }
                case DOUBLE_QUOTED, SINGLE_QUOTED -> {
                    byte quote = s == DOUBLE_QUOTED ? (byte) '"' : (byte) '\'';
                    while (i < to) {
                        byte c = b[i++];
                        if (c == quote) {
                            s = TAG;
                            break;
                        }
                    }
                }
                default -> {
                    // a comment, CDATA section or processing instruction: until its end, the last two bytes kept
                    int l2 = last2;
                    while (i < to) {
                        int c = b[i++] & 0xff;
                        if (c == '>' && (s == COMMENT ? l2 == ('-' << 8 | '-') : s == CDATA ? l2 == (']' << 8 | ']')
                                : (l2 & 0xff) == '?')) {
                            s = TEXT;
                            ended(base + i);
                            break;
                        }
                        l2 = (l2 << 8 | c) & 0xffff;
                    }
                    last2 = l2;
                }
            }
        }
        state = s;
        if (s != TEXT) {
            ended(base + to);
        }
    }

    /** Refuses the markup being read when it holds more than its budget by stream offset {@code at}. */
    private void ended(long at) throws MapRefusal {
        if (at - markupStart > maxMarkupBytes) {
            throw refused();
        }
    }

    /** Keeps a byte of a tag's name, up to the first that ends it. */
    private void name(int c) {
        if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '>' || c == '"' || c == '\'' || c == '/'
                && nameLength > 0) {
            naming = false;
        } else if (nameLength < NAME_BYTES) {
            name[nameLength++] = (byte) c;
        }
    }

    private MapRefusal refused() {
        String what = switch (kind) {
            case TAG -> "the tag <" + new String(name, 0, nameLength, StandardCharsets.UTF_8) + ">";
            case COMMENT -> "a comment";
            case CDATA -> "a CDATA section";
            case PI -> "a processing instruction";
            default -> "a declaration";
        };
        return new MapRefusal("map refused: " + what + " at byte " + markupStart + " of its XML holds more than "
                + maxMarkupBytes + " bytes" + (kind == TAG ? ", its attributes included" : "") + ", past the budget of "
                + "bytes for one string (OSM allows 255 characters a value)", InputException.Remedy.MAP_STRING_BYTES);
    }
}
