package io.github.stpiwc.osm;

import java.io.Serializable;

/**
 * The budgets of reading a map: what a PBF file may inflate to and hold before it is refused, in
 * one line naming the block, its byte offset and the budget exceeded, before the work it would
 * take is spent. The budgets are checked on the blob's stated sizes before inflating and on each
 * block's element counts before decoding them.
 *
 * <p>The defaults hold the largest extract a user loads on one machine with room to spare: a
 * country of a few GB, such as Germany's 4.4 GB PBF (estimated from the planet's counts in
 * proportion to the file's size: some 520 million nodes, 60 million ways, 0.7 million relations,
 * 9 GB inflated, as PBF blocks inflate about 2 times: 2.1 on Andorra, 2.6 at most for one block).
 * Loading such a map needs tens of GB of heap anyway; the budgets are there so that a small hostile
 * file (a compression bomb, a block of ten million nodes) is refused at once instead.
 *
 * @param maxBytes     uncompressed bytes of all the file's blocks together [bytes]
 * @param maxNodes     nodes in the file
 * @param maxWays      ways in the file
 * @param maxRelations relations in the file
 * @param maxStrings   entries of the blocks' string tables, all blocks together
 * @param maxInflation how many times its compressed size a block larger than
 *                     {@link #INFLATION_FLOOR_BYTES} may inflate to [1]
 */
public record LoadOptions(long maxBytes, long maxNodes, long maxWays, long maxRelations, long maxStrings,
                          int maxInflation) implements Serializable {

    /** Blocks up to this size are not checked against {@link #maxInflation()}: small blocks compress well [bytes]. */
    public static final int INFLATION_FLOOR_BYTES = 1 << 20;

    public LoadOptions {
        if (maxBytes < 1 || maxNodes < 1 || maxWays < 1 || maxRelations < 1 || maxStrings < 1 || maxInflation < 1) {
            throw new IllegalArgumentException("every budget must be at least 1, got maxBytes " + maxBytes
                    + ", maxNodes " + maxNodes + ", maxWays " + maxWays + ", maxRelations " + maxRelations
                    + ", maxStrings " + maxStrings + ", maxInflation " + maxInflation);
        }
    }

    /**
     * 64 GiB inflated, 1 billion nodes, 200 million ways, 10 million relations, 4 billion strings, a
     * block inflating to at most 20 times its compressed size: about twice a 4.4 GB country extract
     * (Germany) in each budget, and ten times the inflation of real blocks.
     */
    public static LoadOptions defaults() {
        return new LoadOptions(64L << 30, 1_000_000_000L, 200_000_000L, 10_000_000L, 4_000_000_000L, 20);
    }

    /** The same with another budget of uncompressed bytes. */
    public LoadOptions withMaxBytes(long other) {
        return new LoadOptions(other, maxNodes, maxWays, maxRelations, maxStrings, maxInflation);
    }

    /** The same with another budget of nodes. */
    public LoadOptions withMaxNodes(long other) {
        return new LoadOptions(maxBytes, other, maxWays, maxRelations, maxStrings, maxInflation);
    }

    /** The same with another budget of ways. */
    public LoadOptions withMaxWays(long other) {
        return new LoadOptions(maxBytes, maxNodes, other, maxRelations, maxStrings, maxInflation);
    }

    /** The same with another budget of relations. */
    public LoadOptions withMaxRelations(long other) {
        return new LoadOptions(maxBytes, maxNodes, maxWays, other, maxStrings, maxInflation);
    }

    /** The same with another budget of strings. */
    public LoadOptions withMaxStrings(long other) {
        return new LoadOptions(maxBytes, maxNodes, maxWays, maxRelations, other, maxInflation);
    }

    /** The same with another inflation bound. */
    public LoadOptions withMaxInflation(int other) {
        return new LoadOptions(maxBytes, maxNodes, maxWays, maxRelations, maxStrings, other);
    }
}
