package io.github.stpiwc.osm;

import com.google.protobuf.ByteString;
import crosby.binary.Osmformat;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Arrays;
import java.util.Locale;
import java.util.zip.CRC32;
import java.util.zip.Deflater;
import java.util.zip.GZIPOutputStream;

/**
 * Writes the hostile OSM maps of the tests that are too big to keep as fixtures: a road whose name
 * is far longer than OSM allows, in XML and in PBF, and gzip bombs of XML. The road runs east from
 * (50, 14) for {@link #ROAD_NODES} nodes {@link #STEP_DEG} degrees apart; {@link #tripAlong} writes
 * a trip on it.
 */
public final class HostileOsm {

    /** Nodes of the road. */
    public static final int ROAD_NODES = 11;
    /** Longitude between two nodes of the road [deg]: about 7 m at latitude 50. */
    public static final double STEP_DEG = 0.0001;

    private HostileOsm() {
    }

    /** A name of {@code chars} characters: "Long Street " and then x's. */
    public static String longName(int chars) {
        StringBuilder sb = new StringBuilder(chars).append("Long Street ");
        while (sb.length() < chars) {
            sb.append('x');
        }
        sb.setLength(chars);
        return sb.toString();
    }

    /** An OSM XML map of one residential road named {@code name}. */
    public static void xmlRoad(Path file, String name) throws IOException {
        try (Writer w = Files.newBufferedWriter(file, StandardCharsets.UTF_8)) {
            w.write("<?xml version='1.0' encoding='UTF-8'?>\n<osm version=\"0.6\">\n");
            for (int i = 0; i < ROAD_NODES; i++) {
                w.write(String.format(Locale.ROOT, "  <node id=\"%d\" lat=\"50.0000000\" lon=\"%.7f\"/>%n", i + 1,
                        14 + i * STEP_DEG));
            }
            w.write("  <way id=\"10\">\n");
            for (int i = 0; i < ROAD_NODES; i++) {
                w.write("    <nd ref=\"" + (i + 1) + "\"/>\n");
            }
            w.write("    <tag k=\"highway\" v=\"residential\"/>\n    <tag k=\"name\" v=\"" + name + "\"/>\n");
            w.write("  </way>\n</osm>\n");
        }
    }

    /** The same road as OSM PBF: one block of plain nodes and the way. */
    public static void pbfRoad(Path file, String name) throws IOException {
        Osmformat.StringTable table = Osmformat.StringTable.newBuilder().addS(ByteString.EMPTY)
                .addS(ByteString.copyFromUtf8("highway")).addS(ByteString.copyFromUtf8("residential"))
                .addS(ByteString.copyFromUtf8("name")).addS(ByteString.copyFromUtf8(name)).build();
        Osmformat.PrimitiveGroup.Builder nodes = Osmformat.PrimitiveGroup.newBuilder();
        Osmformat.Way.Builder way = Osmformat.Way.newBuilder().setId(10).addKeys(1).addVals(2).addKeys(3).addVals(4);
        for (int i = 0; i < ROAD_NODES; i++) {
            // granularity 100: units of 10^-7 degrees
            nodes.addNodes(Osmformat.Node.newBuilder().setId(i + 1).setLat(500_000_000L)
                    .setLon(140_000_000L + Math.round(i * STEP_DEG * 1e7)));
            way.addRefs(1);
        }
        Osmformat.PrimitiveBlock block = Osmformat.PrimitiveBlock.newBuilder().setStringtable(table)
                .setGranularity(100).addPrimitivegroup(nodes)
                .addPrimitivegroup(Osmformat.PrimitiveGroup.newBuilder().addWays(way)).build();
        HostilePbf.write(file, List.of(HostilePbf.zlib(block.toByteArray())));
    }

    /** A plain CSV trip of {@code fixes} fixes 1 s apart along the road, 2 m north of it. */
    public static void tripAlong(Path file, int fixes) throws IOException {
        StringBuilder sb = new StringBuilder("timestamp,latitude,longitude\n");
        double span = (ROAD_NODES - 1) * STEP_DEG;
        for (int i = 0; i < fixes; i++) {
            sb.append(String.format(Locale.ROOT, "%d,50.0000180,%.7f%n", 1_700_000_000L + i,
                    14 + span * i / Math.max(1, fixes - 1)));
        }
        Files.writeString(file, sb.toString());
    }

    /**
     * A gzip of OSM XML whose third line is a node with an attribute of {@code mib} MiB of 'a': 768 MiB
     * make 0.8 MB. Written without deflating every MiB: one MiB of 'a' is deflated after a full flush
     * (which resets the compressor, so that the same input gives the same bytes) and its bytes are
     * written {@code mib} times, as deflating each would give them, in a fraction of a second.
     */
    public static void gzipBomb(Path file, int mib) throws IOException {
        byte[] head = ("<?xml version='1.0' encoding='UTF-8'?>\n<osm version=\"0.6\">\n"
                + "  <node id=\"1\" lat=\"50.0\" lon=\"14.0\" user=\"").getBytes(StandardCharsets.UTF_8);
        byte[] tail = "\"/>\n</osm>\n".getBytes(StandardCharsets.UTF_8);
        byte[] chunk = new byte[1 << 20];
        Arrays.fill(chunk, (byte) 'a');
        Deflater deflater = new Deflater(9, true);
        CRC32 crc = new CRC32();
        try (OutputStream out = Files.newOutputStream(file)) {
            out.write(new byte[] {0x1f, (byte) 0x8b, 8, 0, 0, 0, 0, 0, 0, (byte) 0xff});
            out.write(deflate(deflater, head, false));
            crc.update(head);
            byte[] once = deflate(deflater, chunk, false);
            if (!Arrays.equals(once, deflate(deflater, chunk, false))) {
                throw new IllegalStateException("a full flush does not reset this deflater");
            }
            for (int i = 0; i < mib; i++) {
                out.write(once);
                crc.update(chunk);
            }
            out.write(deflate(deflater, tail, true));
            crc.update(tail);
            long size = head.length + (long) mib * chunk.length + tail.length;
            long c = crc.getValue();
            out.write(new byte[] {(byte) c, (byte) (c >>> 8), (byte) (c >>> 16), (byte) (c >>> 24), (byte) size,
                (byte) (size >>> 8), (byte) (size >>> 16), (byte) (size >>> 24)});
        } finally {
            deflater.end();
        }
    }

    /** The bytes a deflater gives for an input: up to a full flush, or to the stream's end when {@code last}. */
    private static byte[] deflate(Deflater deflater, byte[] input, boolean last) {
        deflater.setInput(input);
        if (last) {
            deflater.finish();
        }
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        byte[] buffer = new byte[1 << 16];
        while (true) {
            int n = deflater.deflate(buffer, 0, buffer.length, last ? Deflater.NO_FLUSH : Deflater.FULL_FLUSH);
            out.write(buffer, 0, n);
            if (last ? deflater.finished() : n < buffer.length && deflater.needsInput()) {
                return out.toByteArray();
            }
        }
    }

    /** A file gzip-compressed whole, as {@code gzip} makes it. */
    public static void gzip(Path in, Path out) throws IOException {
        try (OutputStream o = new GZIPOutputStream(Files.newOutputStream(out))) {
            Files.copy(in, o);
        }
    }
}
