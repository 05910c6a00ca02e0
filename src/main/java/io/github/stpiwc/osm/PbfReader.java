package io.github.stpiwc.osm;

import com.google.protobuf.InvalidProtocolBufferException;
import crosby.binary.Osmformat;
import io.github.stpiwc.InputException;
import io.github.stpiwc.network.DuplicateNodeException;
import io.github.stpiwc.network.RoadNetworkBuilder;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.Set;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.function.LongSupplier;

/**
 * Reads OSM PBF ({@code .osm.pbf}) into the same {@link RoadNetworkBuilder} calls as the XML
 * reader makes for the file's XML conversion, so both give the same network. The blocks are read
 * in file order on the calling thread, decoded (inflated, parsed, their ways put through the
 * {@link RoadProfile}) on a pool of one thread per core, and fed to the builder in file order.
 *
 * <p>The protobuf messages are those of {@code org.openstreetmap.pbf:osmpbf}, the format's own
 * definition published by the OpenStreetMap project (its only dependency is protobuf-java); the
 * blobs are framed by {@link PbfFraming}, decoded by {@link PbfBlock} and handed to the pool here. Chosen by measurement, a pass that decodes every
 * node and way of a file and counts them, on 2 cores (best of 3-5 runs): on Andorra (0.6 MB) this
 * 0.029 s, Osmosis's {@code osmosis-pbf2} {@code PbfReader} with 2 workers 0.055 s, Wolt's
 * {@code parallelpbf} 0.133 s; on a 57 MB PBF of 5.3 million nodes and 5.5 million ways this
 * 2.5 s, Osmosis 3.0 s, parallelpbf 4.0 s. Osmosis also brings its core, Guava and commons-io and
 * makes an object per entity; parallelpbf calls back from its threads in no order (the network
 * would depend on scheduling) and has not been released since 2020.
 *
 * <p>Ways may come before their nodes and relations before ways: the builder keeps a way whose
 * nodes are not yet known until the network is built (relations are not read).
 */
final class PbfReader {

    /** The features of a PBF file this reader knows; a file that requires another is refused. */
    private static final Set<String> KNOWN_FEATURES = Set.of("OsmSchema-V0.6", "DenseNodes");

    private final RoadProfile profile;
    private final LoadOptions budgets;
    private final Path file;

    PbfReader(RoadProfile profile, LoadOptions budgets, Path file) {
        this.profile = profile;
        this.budgets = budgets;
        this.file = file;
    }

    /**
     * Reads the network of a PBF stream, positioned at its start.
     *
     * @param in    the stream
     * @param bytes counts the bytes read, for the report
     * @throws InputException when the file is cut short or corrupt (naming the block and its byte
     *                        offset), passes a budget of its {@link LoadOptions}, requires a feature
     *                        this reader lacks, holds more blocks of unknown type than data blocks
     *                        (it lost most of its data), or holds no road
     */
    LoadedNetwork read(InputStream in, LongSupplier bytes) {
        int threads = Math.max(1, Runtime.getRuntime().availableProcessors());
        ExecutorService pool = Executors.newFixedThreadPool(threads, r -> {
            Thread t = new Thread(r, "pbf-decoder");
            t.setDaemon(true);
            return t;
        });
        RoadNetworkBuilder builder = new RoadNetworkBuilder();
        long[] counts = new long[4]; // nodes seen, ways seen, ways kept, tag values cut
        PbfBudget budget = new PbfBudget(file, budgets);
        ArrayDeque<Future<PbfBlock>> pending = new ArrayDeque<>();
        long dataBlocks = 0;
        long unknownBlocks = 0;
        PbfFraming.Frame firstUnknown = null;
        try {
            PbfFraming framing = new PbfFraming(in, file);
            for (PbfFraming.Frame frame = framing.next(); frame != null; frame = framing.next()) {
                PbfFraming.Frame f = frame;
                switch (f.type()) {
                    case "OSMHeader" -> {
                        var blob = PbfFraming.blob(file, f);
                        budget.inflating(f, blob);
                        checkFeatures(PbfFraming.inflate(file, f, blob), f.number(), f.offset());
                    }
                    case "OSMData" -> {
                        dataBlocks++;
                        var blob = PbfFraming.blob(file, f);
                        budget.inflating(f, blob);
                        // the block's place without its bytes, which the parsed blob holds
                        PbfFraming.Frame at = new PbfFraming.Frame(f.number(), f.offset(), f.type(), new byte[0]);
                        pending.add(pool.submit(() -> PbfBlock.decode(file, profile, budgets,
                                PbfFraming.inflate(file, at, blob), at.number(), at.offset())));
                        if (pending.size() > 2 * threads) {
                            feed(pending.poll(), builder, counts, budget);
                        }
                    }
                    default -> {
                        // a block type this reader does not know: the format says to skip it; counted
                        unknownBlocks++;
                        firstUnknown = firstUnknown == null ? f : firstUnknown;
                    }
                }
            }
            while (!pending.isEmpty()) {
                feed(pending.poll(), builder, counts, budget);
            }
            if (unknownBlocks > dataBlocks) {
                throw PbfFraming.corrupt(file, firstUnknown.number(), firstUnknown.offset(), "its type is '"
                        + firstUnknown.type() + "', and " + unknownBlocks + " of the " + (unknownBlocks + dataBlocks)
                        + " blocks after the header are of a type this reader does not know: the map would lose "
                        + "most of its data (is the file corrupt?)");
            }
        } catch (IOException e) {
            throw new InputException(file, 0, 0, "cannot read: " + e.getMessage(), e);
        } finally {
            pool.shutdownNow();
        }
        return OsmReader.finish(file, profile, builder, counts[0], counts[1], counts[2], bytes.getAsLong(),
                unknownBlocks, counts[3]);
    }

    /** Refuses a file whose header block requires a feature this reader does not know. */
    private void checkFeatures(byte[] content, int block, long offset) {
        Osmformat.HeaderBlock header;
        try {
            header = Osmformat.HeaderBlock.parseFrom(content);
        } catch (InvalidProtocolBufferException e) {
            throw PbfFraming.corrupt(file, block, offset, "its header block cannot be decoded (" + e.getMessage() + ")");
        }
        for (String feature : header.getRequiredFeaturesList()) {
            if (!KNOWN_FEATURES.contains(feature)) {
                throw new InputException(file, 0, 0, "the PBF file requires the feature '" + feature + "' (block "
                        + block + " at byte " + offset + "), which this reader does not know"
                        + ("HistoricalInformation".equals(feature) ? ": it is a history file; use a current extract"
                        : ""));
            }
        }
    }

    /** Feeds a decoded block to the builder, in file order. */
    private void feed(Future<PbfBlock> next, RoadNetworkBuilder builder, long[] counts, PbfBudget budget) {
        PbfBlock b;
        try {
            b = next.get();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while reading " + file, e);
        } catch (ExecutionException e) {
            if (e.getCause() instanceof InputException ie) {
                throw ie;
            }
            throw new IllegalStateException("cannot decode " + file + ": " + e.getCause(), e.getCause());
        }
        budget.decoded(b);
        try {
            b.feedTo(builder);
        } catch (DuplicateNodeException e) {
            throw OsmReader.duplicate(file, 0, 0, e);
        }
        counts[0] += b.nodes();
        counts[1] += b.waysSeen();
        counts[2] += b.waysKept();
        counts[3] += b.tagValuesCut();
    }
}
