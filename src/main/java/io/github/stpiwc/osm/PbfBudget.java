package io.github.stpiwc.osm;

import crosby.binary.Fileformat;
import io.github.stpiwc.InputException;
import java.nio.file.Path;
import java.util.Locale;

/**
 * What a PBF file has spent of its {@link LoadOptions} so far, in file order: the bytes its blobs
 * state they inflate to, checked before inflating, and its nodes, ways, relations and strings,
 * checked as each block is fed. Past a budget the file is refused in one line naming the block,
 * its byte offset, the budget and how to raise it. Used by the reading thread only.
 */
final class PbfBudget {

    private final Path file;
    private final LoadOptions options;
    private long bytes;
    private long nodes;
    private long ways;
    private long relations;
    private long strings;

    PbfBudget(Path file, LoadOptions options) {
        this.file = file;
        this.options = options;
    }

    /**
     * Charges a block's stated uncompressed size, before it is inflated.
     *
     * @throws InputException when the total passes {@link LoadOptions#maxBytes()}, or the block
     *                        states more than {@link LoadOptions#maxInflation()} times its
     *                        compressed size
     */
    void inflating(PbfFraming.Frame frame, Fileformat.Blob blob) {
        int stated = PbfFraming.statedBytes(file, frame, blob);
        long stored = PbfFraming.storedBytes(blob);
        if (stated > LoadOptions.INFLATION_FLOOR_BYTES && stated > options.maxInflation() * stored) {
            throw new InputException(file, 0, 0, String.format(Locale.ROOT, "map refused: block %d at byte %d "
                    + "states %d bytes inflated from %d compressed, %.0f times (real blocks inflate about 2 times; "
                    + "the bound is %d): a compression bomb?", frame.number(), frame.offset(), stated, stored,
                    (double) stated / stored, options.maxInflation()), InputException.Remedy.MAP_INFLATION);
        }
        bytes += stated;
        check(frame.number(), frame.offset(), bytes, options.maxBytes(), "uncompressed bytes", InputException.Remedy.MAP_BYTES);
    }

    /**
     * Charges a decoded block's elements.
     *
     * @throws InputException when a total passes its budget
     */
    void decoded(PbfBlock b) {
        nodes += b.nodes();
        ways += b.waysSeen();
        relations += b.relationsSeen();
        strings += b.strings();
        check(b.block(), b.offset(), nodes, options.maxNodes(), "nodes", InputException.Remedy.MAP_NODES);
        check(b.block(), b.offset(), ways, options.maxWays(), "ways", InputException.Remedy.MAP_WAYS);
        check(b.block(), b.offset(), relations, options.maxRelations(), "relations", InputException.Remedy.MAP_RELATIONS);
        check(b.block(), b.offset(), strings, options.maxStrings(), "strings", InputException.Remedy.MAP_STRINGS);
    }

    /**
     * Refuses a block that alone holds more of something than its budget, before decoding it
     * (thread-safe: decoder threads call it).
     */
    static void blockHolds(Path file, int block, long offset, long count, long budget, String what,
                           InputException.Remedy remedy) {
        if (count > budget) {
            throw over(file, block, offset, count, budget, what, remedy);
        }
    }

    /** Refuses a string-table entry longer than the budget of one string (thread-safe: decoder threads call it). */
    static void stringHolds(Path file, int block, long offset, int bytes, int budget) {
        if (bytes > budget) {
            throw new InputException(file, 0, 0, "map refused: block " + block + " at byte " + offset + " holds a string "
                    + "of " + bytes + " bytes, past the budget of " + budget + " bytes for one string (OSM allows 255 "
                    + "characters a value)", InputException.Remedy.MAP_STRING_BYTES);
        }
    }

    private void check(int block, long offset, long total, long budget, String what, InputException.Remedy remedy) {
        if (total > budget) {
            throw over(file, block, offset, total, budget, what, remedy);
        }
    }

    private static InputException over(Path file, int block, long offset, long total, long budget, String what,
                                       InputException.Remedy remedy) {
        return new InputException(file, 0, 0, "map refused: block " + block + " at byte " + offset
                + " brings it to " + total + " " + what + ", past the budget of " + budget, remedy);
    }
}
