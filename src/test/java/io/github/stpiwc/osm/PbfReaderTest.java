package io.github.stpiwc.osm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crosby.binary.Fileformat;
import crosby.binary.Osmformat;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.network.RoadNode;
import java.io.ByteArrayOutputStream;
import java.io.DataInputStream;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.zip.GZIPInputStream;
import java.util.zip.Inflater;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/** OSM PBF gives the network its XML conversion gives, whatever its name and the order of its blocks. */
class PbfReaderTest {

    private static final Path DIR = Path.of("src/test/resources/io/github/stpiwc/osm");
    /** Andorra as GraphHopper's tests have it, and its conversion by {@code osmium cat} (gzip-compressed). */
    static final Path ANDORRA_PBF = DIR.resolve("andorra.osm.pbf");
    static final Path ANDORRA_XML = DIR.resolve("andorra.osm.gz");

    /** Every field of a segment, its ends' ids and coordinates included, as one comparable line. */
    private static String describe(RoadEdge e) {
        RoadNode a = e.first();
        RoadNode b = e.second();
        // Double.toString shows every bit that matters: equal strings are equal doubles
        return e.index() + " way " + e.wayId() + "/" + e.segmentIndex() + " " + a.index() + ":" + a.osmId() + "("
                + a.latDeg() + "," + a.lonDeg() + ") " + b.index() + ":" + b.osmId() + "(" + b.latDeg() + ","
                + b.lonDeg() + ") " + e.oneway() + " " + e.highway() + " '" + e.name() + "'";
    }

    private static List<String> segments(RoadNetwork n) {
        return n.edges().stream().map(PbfReaderTest::describe).toList();
    }

    @ParameterizedTest
    @EnumSource(RoadProfile.class)
    void andorraAsPbfAndAsItsXmlConversionGiveTheSameNetwork(RoadProfile profile) throws Exception {
        LoadedNetwork pbf = new OsmReader(profile).load(ANDORRA_PBF);
        LoadedNetwork xml = new OsmReader(profile).load(ANDORRA_XML);
        List<String> fromPbf = segments(pbf.network());
        List<String> fromXml = segments(xml.network());
        assertTrue(fromPbf.size() > 20_000, "Andorra has some 21 000 car segments: " + fromPbf.size());
        for (int i = 0; i < Math.min(fromPbf.size(), fromXml.size()); i++) {
            assertEquals(fromXml.get(i), fromPbf.get(i), "segment " + i);
        }
        assertEquals(fromXml.size(), fromPbf.size());
        assertEquals(xml.network().nodes(), pbf.network().nodes());
        assertEquals(xml.report().nodesSeen(), pbf.report().nodesSeen());
        assertEquals(xml.report().waysSeen(), pbf.report().waysSeen());
        assertEquals(xml.report().waysKept(), pbf.report().waysKept());
        assertEquals(Files.size(ANDORRA_PBF), pbf.report().bytesRead());
    }

    @Test
    void coordinatesOfAnyGranularityAndOffsetAreTruncatedToTenMillionthsAsOsmiumWritesThem() {
        // granularity 1 nanodegree, offsets 123 and -77, positive and negative values whose
        // 10^-7 rounding and truncation differ (42.513120099 is written 42.51312, -0.000001234 -0.0000012)
        RoadNetwork pbf = new OsmReader(RoadProfile.CAR).read(DIR.resolve("granularity.osm.pbf"));
        RoadNetwork xml = new OsmReader(RoadProfile.CAR).read(DIR.resolve("granularity.osm"));
        assertEquals(3, pbf.edges().size());
        assertEquals(segments(xml), segments(pbf));
        assertEquals("Carrer d'\u00c0rreu", pbf.edges().get(0).name());
    }

    @Test
    void aPbfIsRecognisedByItsContentNotItsName(@TempDir Path tmp) throws Exception {
        Path named = Files.copy(ANDORRA_PBF, tmp.resolve("andorra.osm"));
        List<String> expected = segments(new OsmReader(RoadProfile.CAR).read(ANDORRA_PBF));
        assertEquals(expected, segments(new OsmReader(RoadProfile.CAR).read(named)));
        try (InputStream in = Files.newInputStream(ANDORRA_PBF)) {
            assertEquals(expected, segments(new OsmReader(RoadProfile.CAR).load(in, "a stream").network()));
        }
        assertTrue(OsmReader.isPbf(named));
        assertTrue(!OsmReader.isPbf(ANDORRA_XML));
    }

    @Test
    void aPbfWhoseRelationsComeBeforeItsWaysAndWaysBeforeNodesIsReadAnyway(@TempDir Path tmp) throws Exception {
        Path unsorted = tmp.resolve("unsorted.osm.pbf");
        int blocks = reorder(ANDORRA_PBF, unsorted);
        assertTrue(blocks > 3, "Andorra has blocks of nodes, of ways and of relations: " + blocks);
        RoadNetwork sorted = new OsmReader(RoadProfile.CAR).read(ANDORRA_PBF);
        RoadNetwork read = new OsmReader(RoadProfile.CAR).read(unsorted);
        // every way waits for its nodes, so the order of the segments is that of the ways
        assertEquals(sortedByWay(sorted), sortedByWay(read));
    }

    @Test
    void anXmlFileWhoseRelationsComeBeforeItsWaysAndWaysBeforeNodesIsReadAnyway(@TempDir Path tmp) throws Exception {
        // osmium writes each element from a line indented by two spaces to its end
        List<StringBuilder> relations = new ArrayList<>();
        List<StringBuilder> ways = new ArrayList<>();
        List<StringBuilder> nodes = new ArrayList<>();
        StringBuilder head = new StringBuilder();
        StringBuilder current = head;
        try (InputStream in = new GZIPInputStream(Files.newInputStream(ANDORRA_XML))) {
            for (String line : new String(in.readAllBytes(), StandardCharsets.UTF_8).split("\n")) {
                if (line.startsWith("  <node") || line.startsWith("  <way") || line.startsWith("  <relation")) {
                    current = new StringBuilder();
                    (line.startsWith("  <node") ? nodes : line.startsWith("  <way") ? ways : relations).add(current);
                }
                if (!line.startsWith("</osm>")) {
                    current.append(line).append('\n');
                }
            }
        }
        StringBuilder xml = new StringBuilder(head);
        for (List<StringBuilder> kind : List.of(relations, ways, nodes)) {
            kind.forEach(xml::append);
        }
        Path unsorted = Files.writeString(tmp.resolve("unsorted.osm"), xml.append("</osm>\n"));
        assertTrue(relations.size() > 50 && ways.size() > 2000 && nodes.size() > 60_000, unsorted.toString());
        RoadNetwork sorted = new OsmReader(RoadProfile.CAR).read(ANDORRA_XML);
        assertEquals(sortedByWay(sorted), sortedByWay(new OsmReader(RoadProfile.CAR).read(unsorted)));
    }

    /** The segments without their vertex and segment indices, by way id and segment index. */
    private static List<String> sortedByWay(RoadNetwork n) {
        return n.edges().stream()
                .sorted((x, y) -> x.wayId() != y.wayId() ? Long.compare(x.wayId(), y.wayId())
                        : Integer.compare(x.segmentIndex(), y.segmentIndex()))
                .map(e -> e.wayId() + "/" + e.segmentIndex() + " " + e.first().osmId() + "(" + e.first().latDeg()
                        + "," + e.first().lonDeg() + ") " + e.second().osmId() + "(" + e.second().latDeg() + ","
                        + e.second().lonDeg() + ") " + e.oneway() + " " + e.highway() + " " + e.name())
                .toList();
    }

    /**
     * Writes a PBF file's blocks in the order header, relations, ways, nodes (the reverse of the
     * sorted order), each block copied byte for byte.
     *
     * @return the data blocks written
     */
    static int reorder(Path in, Path out) throws Exception {
        List<byte[]> relations = new ArrayList<>();
        List<byte[]> ways = new ArrayList<>();
        List<byte[]> nodes = new ArrayList<>();
        ByteArrayOutputStream result = new ByteArrayOutputStream();
        try (DataInputStream data = new DataInputStream(Files.newInputStream(in))) {
            while (data.available() > 0) {
                int headerBytes = data.readInt();
                byte[] header = data.readNBytes(headerBytes);
                Fileformat.BlobHeader h = Fileformat.BlobHeader.parseFrom(header);
                byte[] blob = data.readNBytes(h.getDatasize());
                ByteArrayOutputStream framed = new ByteArrayOutputStream();
                framed.write(new byte[] {(byte) (headerBytes >>> 24), (byte) (headerBytes >>> 16),
                        (byte) (headerBytes >>> 8), (byte) headerBytes});
                framed.write(header);
                framed.write(blob);
                if ("OSMHeader".equals(h.getType())) {
                    result.write(framed.toByteArray());
                    continue;
                }
                Osmformat.PrimitiveBlock b = Osmformat.PrimitiveBlock.parseFrom(content(blob));
                Osmformat.PrimitiveGroup g = b.getPrimitivegroup(0);
                (g.getRelationsCount() > 0 ? relations : g.getWaysCount() > 0 ? ways : nodes)
                        .add(framed.toByteArray());
            }
        }
        for (List<byte[]> kind : List.of(relations, ways, nodes)) {
            for (byte[] block : kind) {
                result.write(block);
            }
        }
        Files.write(out, result.toByteArray());
        return relations.size() + ways.size() + nodes.size();
    }

    private static byte[] content(byte[] blobBytes) throws Exception {
        Fileformat.Blob blob = Fileformat.Blob.parseFrom(blobBytes);
        if (blob.hasRaw()) {
            return blob.getRaw().toByteArray();
        }
        Inflater inflater = new Inflater();
        inflater.setInput(blob.getZlibData().toByteArray());
        byte[] out = new byte[blob.getRawSize()];
        int n = 0;
        while (n < out.length) {
            n += inflater.inflate(out, n, out.length - n);
        }
        inflater.end();
        return out;
    }
}
