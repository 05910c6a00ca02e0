package io.github.stpiwc.osm;

import com.google.protobuf.ByteString;
import com.google.protobuf.InvalidProtocolBufferException;
import crosby.binary.Osmformat;
import io.github.stpiwc.InputException;
import io.github.stpiwc.network.Oneway;
import io.github.stpiwc.network.RoadNetworkBuilder;
import io.github.stpiwc.network.TurnRestriction;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * The primitives of one PBF data block, decoded: its nodes (dense or not, their coordinates as the
 * XML conversion writes them), the ways the {@link RoadProfile} keeps, and the car turn restrictions
 * of its relations, held in primitive arrays until {@link #feedTo} hands them to the builder in file
 * order. Decoding is pure and runs on the decoder threads; the framing is {@link PbfFraming}'s.
 */
final class PbfBlock {

    /** PBF coordinates are in nanodegrees; the XML conversion writes 10^-7 degrees. */
    private static final long NANO_PER_E7 = 100;

    private final int block;
    private final long offset;
    private int strings;
    private long relationsSeen;
    private long[] nodeIds = new long[0];
    private double[] lat = new double[0];
    private double[] lon = new double[0];
    private int nodes;
    private long waysSeen;
    private long[] wayIds = new long[16];
    private String[] highway = new String[16];
    private String[] name = new String[16];
    private Oneway[] oneway = new Oneway[16];
    private int[] refStart = new int[17];
    private long[] refs = new long[256];
    private int ways;
    /** The car turn restrictions of the block's relations, and those not expressible. */
    private final List<TurnRestriction> restrictions = new ArrayList<>(0);
    private int restrictionsNotApplied;
    /** Tag values of the block cut to OSM's limit ({@link TagValues}). */
    private long tagValuesCut;

    private void node(long id, double latDeg, double lonDeg) {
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

    private void way(long id, String hw, String wayName, Oneway ow, Osmformat.Way w) {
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

    private PbfBlock(int block, long offset) {
        this.block = block;
        this.offset = offset;
    }

    /** The block's position in the file, from 0. */
    int block() {
        return block;
    }

    /** The byte of the file where the block starts. */
    long offset() {
        return offset;
    }

    /** Entries of the block's string table. */
    int strings() {
        return strings;
    }

    /** Relations in the block, turn restrictions or not. */
    long relationsSeen() {
        return relationsSeen;
    }

    /** Nodes in the block. */
    int nodes() {
        return nodes;
    }

    /** Ways in the block, kept or not. */
    long waysSeen() {
        return waysSeen;
    }

    /** Ways in the block that the profile keeps. */
    int waysKept() {
        return ways;
    }

    /** Values of the tags read in the block that were cut to OSM's 255 characters. */
    long tagValuesCut() {
        return tagValuesCut;
    }

    /** Feeds the block to the builder: its nodes, kept ways and turn restrictions, in block order. */
    void feedTo(RoadNetworkBuilder builder) {
        for (int i = 0; i < nodes; i++) {
            builder.node(nodeIds[i], lat[i], lon[i]);
        }
        long[] wayRefs = new long[64];
        for (int w = 0; w < ways; w++) {
            int from = refStart[w];
            int count = refStart[w + 1] - from;
            if (wayRefs.length < count) {
                wayRefs = new long[Math.max(count, 2 * wayRefs.length)];
            }
            System.arraycopy(refs, from, wayRefs, 0, count);
            builder.way(wayIds[w], highway[w], name[w], oneway[w], wayRefs, count, 0, 0);
        }
        for (TurnRestriction r : restrictions) {
            builder.restriction(r);
        }
        for (int i = 0; i < restrictionsNotApplied; i++) {
            builder.restrictionNotApplied();
        }
    }

    /**
     * Decodes a data block: its nodes, its ways that the profile keeps, its car turn restrictions.
     * A block that alone holds more nodes, ways, relations or strings than the budgets allow is
     * refused before they are decoded.
     *
     * @throws InputException when the block contradicts itself or passes a budget, naming the block
     *                        and its byte offset
     */
    static PbfBlock decode(Path file, RoadProfile profile, LoadOptions budgets, byte[] content, int block,
                           long offset) {
        Osmformat.PrimitiveBlock pb;
        try {
            pb = Osmformat.PrimitiveBlock.parseFrom(content);
        } catch (InvalidProtocolBufferException e) {
            throw PbfFraming.corrupt(file, block, offset, "its data cannot be decoded (" + e.getMessage() + ")");
        }
        int strings = pb.getStringtable().getSCount();
        checkCounts(file, budgets, pb, block, offset);
        long granularity = pb.getGranularity();
        if (granularity <= 0) {
            throw PbfFraming.corrupt(file, block, offset, "granularity " + granularity
                    + " (the nanodegrees of a coordinate unit must be at least 1)");
        }
        String[] table = new String[strings];
        int[] slots = new int[strings];
        for (int i = 0; i < strings; i++) {
            ByteString s = pb.getStringtable().getS(i);
            PbfBudget.stringHolds(file, block, offset, s.size(), budgets.maxStringBytes());
            table[i] = s.toStringUtf8();
            slots[i] = WayTags.slot(table[i]);
        }
        long latOffset = pb.getLatOffset();
        long lonOffset = pb.getLonOffset();
        PbfBlock out = new PbfBlock(block, offset);
        out.strings = strings;
        WayTags tags = new WayTags();
        for (Osmformat.PrimitiveGroup g : pb.getPrimitivegroupList()) {
            if (g.hasDense()) {
                Osmformat.DenseNodes d = g.getDense();
                int n = d.getIdCount();
                if (d.getLatCount() != n || d.getLonCount() != n) {
                    throw PbfFraming.corrupt(file, block, offset, "dense nodes with " + n + " ids, " + d.getLatCount()
                            + " latitudes and " + d.getLonCount() + " longitudes");
                }
                long id = 0;
                long la = 0;
                long lo = 0;
                try {
                    for (int i = 0; i < n; i++) {
                        id += d.getId(i);
                        la = Math.addExact(la, d.getLat(i));
                        lo = Math.addExact(lo, d.getLon(i));
                        out.node(id, degrees(file, nano(file, latOffset, granularity, la, "latitude", id, block, offset),
                                90, "latitude", id, block, offset), degrees(file, nano(file, lonOffset, granularity, lo,
                                "longitude", id, block, offset), 180, "longitude", id, block, offset));
                    }
                } catch (ArithmeticException e) {
                    throw PbfFraming.corrupt(file, block, offset, "the coordinate deltas of its dense nodes overflow "
                            + "64 bits");
                }
            }
            for (Osmformat.Node node : g.getNodesList()) {
                long id = node.getId();
                out.node(id, degrees(file, nano(file, latOffset, granularity, node.getLat(), "latitude", id, block,
                        offset), 90, "latitude", id, block, offset), degrees(file, nano(file, lonOffset, granularity,
                        node.getLon(), "longitude", id, block, offset), 180, "longitude", id, block, offset));
            }
            out.relationsSeen += g.getRelationsCount();
            for (Osmformat.Relation r : g.getRelationsList()) {
                restriction(file, r, table, strings, block, offset, out);
            }
            for (Osmformat.Way w : g.getWaysList()) {
                out.waysSeen++;
                tags.clear();
                int keys = w.getKeysCount();
                if (w.getValsCount() != keys) {
                    throw PbfFraming.corrupt(file, block, offset, "way " + w.getId() + " has " + keys + " keys and "
                            + w.getValsCount() + " values");
                }
                for (int i = 0; i < keys; i++) {
                    int k = w.getKeys(i);
                    int v = w.getVals(i);
                    if (k < 0 || k >= strings || v < 0 || v >= strings) {
                        throw PbfFraming.corrupt(file, block, offset, "way " + w.getId() + " names string " + Math.max(k, v)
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
        out.tagValuesCut += tags.valuesCut();
        return out;
    }

    /** Adds to the block the car turn restriction a relation makes, if any. */
    private static void restriction(Path file, Osmformat.Relation r, String[] table, int strings, int block,
                                    long offset, PbfBlock out) {
        RestrictionTags tags = new RestrictionTags();
        int keys = r.getKeysCount();
        if (r.getValsCount() != keys) {
            throw PbfFraming.corrupt(file, block, offset, "relation " + r.getId() + " has " + keys + " keys and " + r.getValsCount()
                    + " values");
        }
        for (int i = 0; i < keys; i++) {
            int k = r.getKeys(i);
            int v = r.getVals(i);
            if (k < 0 || k >= strings || v < 0 || v >= strings) {
                throw PbfFraming.corrupt(file, block, offset, "relation " + r.getId() + " names string " + Math.max(k, v)
                        + " of a table of " + strings);
            }
            if (RestrictionTags.reads(table[k])) {
                tags.set(table[k], table[v]);
            }
        }
        out.tagValuesCut += tags.valuesCut();
        Boolean only = tags.onlyForCars();
        if (only == null) {
            return;
        }
        int n = r.getMemidsCount();
        if (r.getTypesCount() != n || r.getRolesSidCount() != n) {
            throw PbfFraming.corrupt(file, block, offset, "relation " + r.getId() + " has members of unequal counts");
        }
        RestrictionMembers members = new RestrictionMembers();
        long id = 0;
        for (int i = 0; i < n; i++) {
            id += r.getMemids(i);
            int role = r.getRolesSid(i);
            if (role < 0 || role >= strings) {
                throw PbfFraming.corrupt(file, block, offset, "relation " + r.getId() + " names role " + role + " of a table of "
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

    /** Refuses a block that alone holds more of an element than its budget. */
    private static void checkCounts(Path file, LoadOptions budgets, Osmformat.PrimitiveBlock pb, int block,
                                    long offset) {
        long nodes = 0;
        long ways = 0;
        long relations = 0;
        for (Osmformat.PrimitiveGroup g : pb.getPrimitivegroupList()) {
            nodes += g.getNodesCount() + (g.hasDense() ? g.getDense().getIdCount() : 0);
            ways += g.getWaysCount();
            relations += g.getRelationsCount();
        }
        PbfBudget.blockHolds(file, block, offset, pb.getStringtable().getSCount(), budgets.maxStrings(), "strings",
                InputException.Remedy.MAP_STRINGS);
        PbfBudget.blockHolds(file, block, offset, nodes, budgets.maxNodes(), "nodes", InputException.Remedy.MAP_NODES);
        PbfBudget.blockHolds(file, block, offset, ways, budgets.maxWays(), "ways", InputException.Remedy.MAP_WAYS);
        PbfBudget.blockHolds(file, block, offset, relations, budgets.maxRelations(), "relations",
                InputException.Remedy.MAP_RELATIONS);
    }

    /**
     * A coordinate in nanodegrees: {@code offset + granularity * value}, refused when it overflows
     * 64 bits (which would wrap it back into range).
     */
    private static long nano(Path file, long offset, long granularity, long value, String what, long nodeId,
                             int block, long blockOffset) {
        try {
            return Math.addExact(offset, Math.multiplyExact(granularity, value));
        } catch (ArithmeticException e) {
            throw PbfFraming.corrupt(file, block, blockOffset, "node " + nodeId + " has a " + what + " whose offset + "
                    + "granularity x value overflows 64 bits (" + offset + " + " + granularity + " x " + value + ")");
        }
    }

    /**
     * A coordinate in degrees from nanodegrees, as osmium converts it: truncated to 10^-7 degrees
     * (the precision of OSM and of the XML conversion), then divided, so that it is the same double
     * as the XML's 7-decimal value parsed.
     */
    private static double degrees(Path file, long nano, int limit, String what, long nodeId, int block,
                                  long offset) {
        long e7 = nano / NANO_PER_E7;
        double d = e7 / 1e7;
        if (!(d >= -limit && d <= limit)) {
            throw PbfFraming.corrupt(file, block, offset, "node " + nodeId + " has " + what + " " + d + ", outside [-" + limit + ", "
                    + limit + "]");
        }
        return d;
    }
}
