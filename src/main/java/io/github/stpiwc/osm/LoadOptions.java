package io.github.stpiwc.osm;

import java.io.Serializable;

/**
 * The budgets of reading a map: what a file, PBF or XML (plain or gzip), may inflate to and hold
 * before it is refused, in one line naming where it passed the budget (for PBF the block and its
 * byte offset, for XML the line), before the work or the heap it would take is spent. For PBF the
 * budgets are checked on the blob's stated sizes before inflating and on each block's element
 * counts before decoding them; for XML on the bytes as the parser reads them (inflated, for gzip)
 * and on each element as it comes.
 *
 * <p>The defaults hold the largest extract a user loads on one machine with room to spare: a
 * country of a few GB, such as Germany's 4.4 GB PBF (estimated from the planet's counts in
 * proportion to the file's size: some 520 million nodes, 60 million ways, 0.7 million relations,
 * 9 GB inflated, as PBF blocks inflate about 2 times: 2.1 on Andorra, 2.6 at most for one block).
 * Loading such a map needs tens of GB of heap anyway; the budgets are there so that a small hostile
 * file (a compression bomb, a block of ten million nodes, a gzip of XML holding one attribute of
 * 768 MiB) is refused at once instead.
 *
 * @param maxBytes       uncompressed bytes of all the file's blocks together, or of its XML (as
 *                       inflated, for gzip) [bytes]
 * @param maxNodes       nodes in the file
 * @param maxWays        ways in the file
 * @param maxRelations   relations in the file
 * @param maxStrings     entries of the PBF blocks' string tables, all blocks together; for XML the
 *                       keys and values of the tags
 * @param maxInflation   how many times its compressed size a PBF block larger than
 *                       {@link #INFLATION_FLOOR_BYTES} may inflate to [1] (a gzip stream states no
 *                       size to check before inflating: {@code maxBytes} bounds it)
 * @param maxStringBytes the bytes of one string: a PBF string-table entry; in XML a tag with its
 *                       attributes, a comment, a processing instruction or a CDATA section (what
 *                       the parser holds whole) [bytes]
 */
public record LoadOptions(long maxBytes, long maxNodes, long maxWays, long maxRelations, long maxStrings,
                          int maxInflation, int maxStringBytes) implements Serializable {

    /** Blocks up to this size are not checked against {@link #maxInflation()}: small blocks compress well [bytes]. */
    public static final int INFLATION_FLOOR_BYTES = 1 << 20;

    /** The default of {@link #maxStringBytes()}: 1 MiB, some 700 times the longest tag of a real map [bytes]. */
    public static final int DEFAULT_MAX_STRING_BYTES = 1 << 20;

    public LoadOptions {
        if (maxBytes < 1 || maxNodes < 1 || maxWays < 1 || maxRelations < 1 || maxStrings < 1 || maxInflation < 1
                || maxStringBytes < 1) {
            throw new IllegalArgumentException("every budget must be at least 1, got maxBytes " + maxBytes
                    + ", maxNodes " + maxNodes + ", maxWays " + maxWays + ", maxRelations " + maxRelations
                    + ", maxStrings " + maxStrings + ", maxInflation " + maxInflation + ", maxStringBytes "
                    + maxStringBytes);
        }
    }

    /** The budgets given, with the default budget of a string's bytes ({@value #DEFAULT_MAX_STRING_BYTES}). */
    public LoadOptions(long maxBytes, long maxNodes, long maxWays, long maxRelations, long maxStrings,
                       int maxInflation) {
        this(maxBytes, maxNodes, maxWays, maxRelations, maxStrings, maxInflation, DEFAULT_MAX_STRING_BYTES);
    }

    /**
     * 64 GiB inflated, 1 billion nodes, 200 million ways, 10 million relations, 4 billion strings, a
     * block inflating to at most 20 times its compressed size, 1 MiB a string: about twice a 4.4 GB
     * country extract (Germany) in each budget, ten times the inflation of real blocks, and some 700
     * times the longest XML tag OSM allows (a node's with a user name of 255 characters, written
     * as entities: about 1.5 kB).
     */
    public static LoadOptions defaults() {
        return new LoadOptions(64L << 30, 1_000_000_000L, 200_000_000L, 10_000_000L, 4_000_000_000L, 20,
                DEFAULT_MAX_STRING_BYTES);
    }

    /** The same with another budget of uncompressed bytes. */
    public LoadOptions withMaxBytes(long other) {
        return new LoadOptions(other, maxNodes, maxWays, maxRelations, maxStrings, maxInflation, maxStringBytes);
    }

    /** The same with another budget of nodes. */
    public LoadOptions withMaxNodes(long other) {
        return new LoadOptions(maxBytes, other, maxWays, maxRelations, maxStrings, maxInflation, maxStringBytes);
    }

    /** The same with another budget of ways. */
    public LoadOptions withMaxWays(long other) {
        return new LoadOptions(maxBytes, maxNodes, other, maxRelations, maxStrings, maxInflation, maxStringBytes);
    }

    /** The same with another budget of relations. */
    public LoadOptions withMaxRelations(long other) {
        return new LoadOptions(maxBytes, maxNodes, maxWays, other, maxStrings, maxInflation, maxStringBytes);
    }

    /** The same with another budget of strings. */
    public LoadOptions withMaxStrings(long other) {
        return new LoadOptions(maxBytes, maxNodes, maxWays, maxRelations, other, maxInflation, maxStringBytes);
    }

    /** The same with another inflation bound. */
    public LoadOptions withMaxInflation(int other) {
        return new LoadOptions(maxBytes, maxNodes, maxWays, maxRelations, maxStrings, other, maxStringBytes);
    }

    /** The same with another budget of a string's bytes. */
    public LoadOptions withMaxStringBytes(int other) {
        return new LoadOptions(maxBytes, maxNodes, maxWays, maxRelations, maxStrings, maxInflation, other);
    }
}
