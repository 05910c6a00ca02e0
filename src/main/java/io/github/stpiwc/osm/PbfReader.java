package io.github.stpiwc.osm;

import com.google.protobuf.ByteString;
import com.google.protobuf.InvalidProtocolBufferException;
import crosby.binary.Fileformat;
import crosby.binary.Osmformat;
import io.github.stpiwc.InputException;
import io.github.stpiwc.network.Oneway;
import io.github.stpiwc.network.RoadNetworkBuilder;
import io.github.stpiwc.network.TurnRestriction;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.function.LongSupplier;
import java.util.zip.DataFormatException;
import java.util.zip.Inflater;

/**
 * Reads OSM PBF ({@code .osm.pbf}) into the same {@link RoadNetworkBuilder} calls as the XML
 * reader makes for the file's XML conversion, so both give the same network. The blocks are read
 * in file order on the calling thread, decoded (inflated, parsed, their ways put through the
 * {@link RoadProfile}) on a pool of one thread per core, and fed to the builder in file order.
 *
 * <p>The protobuf messages are those of {@code org.openstreetmap.pbf:osmpbf}, the format's own
 * definition published by the OpenStreetMap project (its only dependency is protobuf-java); the
 * blobs are framed and handed to the pool here. Chosen by measurement, a pass that decodes every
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

    /** Bytes of a file's start that {@link #isPbf} looks at. */
    static final int SIGNATURE_BYTES = 15;
    /** The largest BlobHeader the format allows [bytes]. */
    private static final int MAX_HEADER_BYTES = 64 * 1024;
    /** The largest Blob the format allows [bytes]. */
    private static final int MAX_BLOB_BYTES = 32 * 1024 * 1024;
    /** The features of a PBF file this reader knows; a file that requires another is refused. */
    private static final Set<String> KNOWN_FEATURES = Set.of("OsmSchema-V0.6", "DenseNodes");
    /** PBF coordinates are in nanodegrees; the XML conversion writes 10^-7 degrees. */
    private static final long NANO_PER_E7 = 100;

    private final RoadProfile profile;
    private final Path file;

    PbfReader(RoadProfile profile, Path file) {
        this.profile = profile;
        this.file = file;
    }

    /**
     * Whether a file's first bytes are those of a PBF file: a big-endian BlobHeader length, then
     * that BlobHeader's first field, the type {@code OSMHeader}.
     */
    static boolean isPbf(byte[] head) {
        if (head.length < SIGNATURE_BYTES) {
            return false;
        }
        int length = (head[0] & 0xff) << 24 | (head[1] & 0xff) << 16 | (head[2] & 0xff) << 8 | head[3] & 0xff;
        // field 1 (type), length-delimited, 9 bytes
        return length > 0 && length <= MAX_HEADER_BYTES && head[4] == 0x0a && head[5] == 9
                && "OSMHeader".equals(new String(head, 6, 9, StandardCharsets.US_ASCII));
    }

    /**
     * Reads the network of a PBF stream, positioned at its start.
     *
     * @param in    the stream
     * @param bytes counts the bytes read, for the report
     * @throws InputException when the file is cut short or corrupt (naming the block and its byte
     *                        offset), requires a feature this reader lacks, or holds no road
     */
    LoadedNetwork read(InputStream in, LongSupplier bytes) {
        int threads = Math.max(1, Runtime.getRuntime().availableProcessors());
        ExecutorService pool = Executors.newFixedThreadPool(threads, r -> {
            Thread t = new Thread(r, "pbf-decoder");
            t.setDaemon(true);
            return t;
        });
        RoadNetworkBuilder builder = new RoadNetworkBuilder();
        long[] counts = new long[3]; // nodes seen, ways seen, ways kept
        ArrayDeque<Future<Block>> pending = new ArrayDeque<>();
        try {
            long offset = 0;
            for (int block = 0; ; block++) {
                byte[] size = in.readNBytes(4);
                if (size.length == 0) {
                    break;
                }
                if (size.length < 4) {
                    throw cut(block, offset, "in its length");
                }
                int headerBytes = (size[0] & 0xff) << 24 | (size[1] & 0xff) << 16 | (size[2] & 0xff) << 8
                        | size[3] & 0xff;
                if (headerBytes <= 0 || headerBytes > MAX_HEADER_BYTES) {
                    throw corrupt(block, offset, "a block header of " + headerBytes + " bytes (at most "
                            + MAX_HEADER_BYTES + ")");
                }
                byte[] headerData = in.readNBytes(headerBytes);
                if (headerData.length < headerBytes) {
                    throw cut(block, offset, "in its header");
                }
                Fileformat.BlobHeader header;
                try {
                    header = Fileformat.BlobHeader.parseFrom(headerData);
                } catch (InvalidProtocolBufferException e) {
                    throw corrupt(block, offset, "its header cannot be decoded (" + e.getMessage() + ")");
                }
                int dataBytes = header.getDatasize();
                if (dataBytes < 0 || dataBytes > MAX_BLOB_BYTES) {
                    throw corrupt(block, offset, "a block of " + dataBytes + " bytes (at most " + MAX_BLOB_BYTES
                            + ")");
                }
                byte[] data = in.readNBytes(dataBytes);
                if (data.length < dataBytes) {
                    throw cut(block, offset, "in its data (" + data.length + " of " + dataBytes + " bytes)");
                }
                int number = block;
                long at = offset;
                offset += 4L + headerBytes + dataBytes;
                if (block == 0 && !"OSMHeader".equals(header.getType())) {
                    throw corrupt(block, at, "the first block is '" + header.getType() + "', not OSMHeader");
                }
                switch (header.getType()) {
                    case "OSMHeader" -> checkFeatures(inflate(data, number, at), number, at);
                    case "OSMData" -> {
                        pending.add(pool.submit(() -> decode(inflate(data, number, at), number, at)));
                        if (pending.size() > 2 * threads) {
                            feed(pending.poll(), builder, counts);
                        }
                    }
                    default -> {
                        // a block type this reader does not know: the format says to skip it
                    }
                }
            }
            while (!pending.isEmpty()) {
                feed(pending.poll(), builder, counts);
            }
        } catch (IOException e) {
            throw new InputException(file, 0, 0, "cannot read: " + e.getMessage(), e);
        } finally {
            pool.shutdownNow();
        }
        return OsmReader.finish(file, profile, builder, counts[0], counts[1], counts[2], bytes.getAsLong());
    }

    private InputException cut(int block, long offset, String where) {
        return new InputException(file, 0, 0, "truncated PBF: block " + block + " at byte " + offset + " ends "
                + where + " (the file is cut short)");
    }

    private InputException corrupt(int block, long offset, String problem) {
        return new InputException(file, 0, 0, "corrupt PBF: block " + block + " at byte " + offset + ": " + problem);
    }

    /** Refuses a file whose header block requires a feature this reader does not know. */
    private void checkFeatures(byte[] content, int block, long offset) {
        Osmformat.HeaderBlock header;
        try {
            header = Osmformat.HeaderBlock.parseFrom(content);
        } catch (InvalidProtocolBufferException e) {
            throw corrupt(block, offset, "its header block cannot be decoded (" + e.getMessage() + ")");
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

    /** The uncompressed content of a blob. */
    private byte[] inflate(byte[] blobBytes, int block, long offset) {
        Fileformat.Blob blob;
        try {
            blob = Fileformat.Blob.parseFrom(blobBytes);
        } catch (InvalidProtocolBufferException e) {
            throw corrupt(block, offset, "its blob cannot be decoded (" + e.getMessage() + ")");
        }
        switch (blob.getDataCase()) {
            case RAW -> {
                return blob.getRaw().toByteArray();
            }
            case ZLIB_DATA -> {
                int rawSize = blob.getRawSize();
                if (rawSize < 0 || rawSize > MAX_BLOB_BYTES) {
                    throw corrupt(block, offset, "an uncompressed size of " + rawSize + " bytes");
                }
                byte[] out = new byte[rawSize];
                Inflater inflater = new Inflater();
                try {
                    inflater.setInput(blob.getZlibData().asReadOnlyByteBuffer());
                    int n = 0;
                    while (n < rawSize && !inflater.finished()) {
                        int k = inflater.inflate(out, n, rawSize - n);
                        if (k == 0 && (inflater.needsInput() || inflater.needsDictionary())) {
                            break;
                        }
                        n += k;
                    }
                    if (n != rawSize || !inflater.finished()) {
                        throw corrupt(block, offset, "its zlib data gives " + n + " bytes, not the " + rawSize
                                + " it states");
                    }
                } catch (DataFormatException e) {
                    throw corrupt(block, offset, "its zlib data is corrupt (" + e.getMessage() + ")");
                } finally {
                    inflater.end();
                }
                return out;
            }
            default -> throw corrupt(block, offset, "compression " + blob.getDataCase().name().toLowerCase(Locale.ROOT)
                    + ", which this reader does not read (re-write the file with zlib: osmium cat IN -o OUT.osm.pbf)");
        }
    }

    /** The nodes and the kept ways of one data block, decoded. */
    private static final class Block {
        long[] nodeIds = new long[0];
        double[] lat = new double[0];
        double[] lon = new double[0];
        int nodes;
        long waysSeen;
        long[] wayIds = new long[16];
        String[] highway = new String[16];
        String[] name = new String[16];
        Oneway[] oneway = new Oneway[16];
        int[] refStart = new int[17];
        long[] refs = new long[256];
        int ways;
        /** The car turn restrictions of the block's relations, and those not expressible. */
        final List<TurnRestriction> restrictions = new ArrayList<>(0);
        int restrictionsNotApplied;

        void node(long id, double latDeg, double lonDeg) {
            if (nodes == nodeIds.length) {
                int n = Math.max(64, 2 * nodes);
                nodeIds = Arrays.copyOf(nodeIds, n);
                lat = Arrays.copyOf(lat, n);
                lon = Arrays.copyOf(lon, n);
            }
            nodeIds[nodes] = id;
            lat[nodes] = latDeg;
            lon[nodes] = lonDeg;
            nodes++;
        }

        void way(long id, String hw, String wayName, Oneway ow, Osmformat.Way w) {
            if (ways == wayIds.length) {
                int n = 2 * ways;
                wayIds = Arrays.copyOf(wayIds, n);
                highway = Arrays.copyOf(highway, n);
                name = Arrays.copyOf(name, n);
                oneway = Arrays.copyOf(oneway, n);
                refStart = Arrays.copyOf(refStart, n + 1);
            }
            int from = refStart[ways];
            int count = w.getRefsCount();
            if (from + count > refs.length) {
                refs = Arrays.copyOf(refs, Math.max(from + count, 2 * refs.length));
            }
            long ref = 0;
            for (int i = 0; i < count; i++) {
                ref += w.getRefs(i);
                refs[from + i] = ref;
            }
            wayIds[ways] = id;
            highway[ways] = hw;
            name[ways] = wayName;
            oneway[ways] = ow;
            refStart[++ways] = from + count;
        }
    }

    /** Decodes a data block: its nodes, and its ways that the profile keeps. */
    private Block decode(byte[] content, int block, long offset) {
        Osmformat.PrimitiveBlock pb;
        try {
            pb = Osmformat.PrimitiveBlock.parseFrom(content);
        } catch (InvalidProtocolBufferException e) {
            throw corrupt(block, offset, "its data cannot be decoded (" + e.getMessage() + ")");
        }
        int strings = pb.getStringtable().getSCount();
        String[] table = new String[strings];
        int[] slots = new int[strings];
        for (int i = 0; i < strings; i++) {
            ByteString s = pb.getStringtable().getS(i);
            table[i] = s.toStringUtf8();
            slots[i] = WayTags.slot(table[i]);
        }
        long granularity = pb.getGranularity();
        long latOffset = pb.getLatOffset();
        long lonOffset = pb.getLonOffset();
        Block out = new Block();
        WayTags tags = new WayTags();
        for (Osmformat.PrimitiveGroup g : pb.getPrimitivegroupList()) {
            if (g.hasDense()) {
                Osmformat.DenseNodes d = g.getDense();
                int n = d.getIdCount();
                if (d.getLatCount() != n || d.getLonCount() != n) {
                    throw corrupt(block, offset, "dense nodes with " + n + " ids, " + d.getLatCount()
                            + " latitudes and " + d.getLonCount() + " longitudes");
                }
                long id = 0;
                long la = 0;
                long lo = 0;
                for (int i = 0; i < n; i++) {
                    id += d.getId(i);
                    la += d.getLat(i);
                    lo += d.getLon(i);
                    out.node(id, degrees(latOffset + granularity * la, 90, "latitude", id, block, offset),
                            degrees(lonOffset + granularity * lo, 180, "longitude", id, block, offset));
                }
            }
            for (Osmformat.Node node : g.getNodesList()) {
                out.node(node.getId(), degrees(latOffset + granularity * node.getLat(), 90, "latitude", node.getId(),
                        block, offset), degrees(lonOffset + granularity * node.getLon(), 180, "longitude",
                        node.getId(), block, offset));
            }
            for (Osmformat.Relation r : g.getRelationsList()) {
                restriction(r, table, strings, block, offset, out);
            }
            for (Osmformat.Way w : g.getWaysList()) {
                out.waysSeen++;
                tags.clear();
                int keys = w.getKeysCount();
                if (w.getValsCount() != keys) {
                    throw corrupt(block, offset, "way " + w.getId() + " has " + keys + " keys and "
                            + w.getValsCount() + " values");
                }
                for (int i = 0; i < keys; i++) {
                    int k = w.getKeys(i);
                    int v = w.getVals(i);
                    if (k < 0 || k >= strings || v < 0 || v >= strings) {
                        throw corrupt(block, offset, "way " + w.getId() + " names string " + Math.max(k, v)
                                + " of a table of " + strings);
                    }
                    if (slots[k] >= 0) {
                        tags.set(slots[k], table[v]);
                    }
                }
                Oneway oneway = profile.directions(tags);
                if (oneway != null) {
                    String name = tags.get(WayTags.NAME);
                    out.way(w.getId(), tags.get(WayTags.HIGHWAY), name == null ? "" : name, oneway, w);
                }
            }
        }
        return out;
    }

    /** Adds to the block the car turn restriction a relation makes, if any. */
    private void restriction(Osmformat.Relation r, String[] table, int strings, int block, long offset, Block out) {
        RestrictionTags tags = new RestrictionTags();
        int keys = r.getKeysCount();
        if (r.getValsCount() != keys) {
            throw corrupt(block, offset, "relation " + r.getId() + " has " + keys + " keys and " + r.getValsCount()
                    + " values");
        }
        for (int i = 0; i < keys; i++) {
            int k = r.getKeys(i);
            int v = r.getVals(i);
            if (k < 0 || k >= strings || v < 0 || v >= strings) {
                throw corrupt(block, offset, "relation " + r.getId() + " names string " + Math.max(k, v)
                        + " of a table of " + strings);
            }
            if (RestrictionTags.reads(table[k])) {
                tags.set(table[k], table[v]);
            }
        }
        Boolean only = tags.onlyForCars();
        if (only == null) {
            return;
        }
        int n = r.getMemidsCount();
        if (r.getTypesCount() != n || r.getRolesSidCount() != n) {
            throw corrupt(block, offset, "relation " + r.getId() + " has members of unequal counts");
        }
        RestrictionMembers members = new RestrictionMembers();
        long id = 0;
        for (int i = 0; i < n; i++) {
            id += r.getMemids(i);
            int role = r.getRolesSid(i);
            if (role < 0 || role >= strings) {
                throw corrupt(block, offset, "relation " + r.getId() + " names role " + role + " of a table of "
                        + strings);
            }
            String type = switch (r.getTypes(i)) {
                case NODE -> "node";
                case WAY -> "way";
                case RELATION -> "relation";
            };
            members.add(type, table[role], id);
        }
        members.feed(r.getId(), only, out.restrictions::add, () -> out.restrictionsNotApplied++);
    }

    /**
     * A coordinate in degrees from nanodegrees, as osmium converts it: truncated to 10^-7 degrees
     * (the precision of OSM and of the XML conversion), then divided, so that it is the same double
     * as the XML's 7-decimal value parsed.
     */
    private double degrees(long nano, int limit, String what, long nodeId, int block, long offset) {
        long e7 = nano / NANO_PER_E7;
        double d = e7 / 1e7;
        if (!(d >= -limit && d <= limit)) {
            throw corrupt(block, offset, "node " + nodeId + " has " + what + " " + d + ", outside [-" + limit + ", "
                    + limit + "]");
        }
        return d;
    }

    /** Feeds a decoded block to the builder, in file order. */
    private void feed(Future<Block> next, RoadNetworkBuilder builder, long[] counts) {
        Block b;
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
        for (int i = 0; i < b.nodes; i++) {
            builder.node(b.nodeIds[i], b.lat[i], b.lon[i]);
        }
        long[] refs = new long[64];
        for (int w = 0; w < b.ways; w++) {
            int from = b.refStart[w];
            int count = b.refStart[w + 1] - from;
            if (refs.length < count) {
                refs = new long[Math.max(count, 2 * refs.length)];
            }
            System.arraycopy(b.refs, from, refs, 0, count);
            builder.way(b.wayIds[w], b.highway[w], b.name[w], b.oneway[w], refs, count, 0, 0);
        }
        for (TurnRestriction r : b.restrictions) {
            builder.restriction(r);
        }
        for (int i = 0; i < b.restrictionsNotApplied; i++) {
            builder.restrictionNotApplied();
        }
        counts[0] += b.nodes;
        counts[1] += b.waysSeen;
        counts[2] += b.ways;
    }
}
