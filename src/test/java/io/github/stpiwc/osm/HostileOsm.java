package io.github.stpiwc.osm;

import com.google.protobuf.ByteString;
import crosby.binary.Osmformat;
import java.io.IOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;

/**
 * Writes the hostile OSM maps of the tests that are too big to keep as fixtures: a road whose name
 * is far longer than OSM allows, in XML and in PBF. The road runs east from (50, 14) for
 * {@link #ROAD_NODES} nodes {@link #STEP_DEG} degrees apart; {@link #tripAlong} writes a trip on it.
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
}
