package io.github.stpiwc.osm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.network.Oneway;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.network.RoadNode;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.zip.GZIPOutputStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The road graph of spec section 2, read from a hand-made extract and a real one. */
class OsmReaderTest {

    /** A node element as the bundled extracts write it: id first, then lat and lon. */
    private static final Pattern NODE = Pattern.compile("<node id=\"(-?\\d+)\"[^>]*? lat=\"([^\"]+)\" lon=\"([^\"]+)\"");

    private static final Path TAGS = Path.of("src/test/resources/io/github/stpiwc/osm/tags.osm");

    private static RoadEdge way(RoadNetwork n, long wayId) {
        return n.edges().stream().filter(e -> e.wayId() == wayId).findFirst().orElseThrow();
    }

    private static List<RoadEdge> ways(RoadNetwork n, long wayId) {
        return n.edges().stream().filter(e -> e.wayId() == wayId).toList();
    }

    @Test
    void carProfileKeepsMotorRoadsOnly() {
        RoadNetwork n = new OsmReader(RoadProfile.CAR).read(TAGS);
        assertTrue(ways(n, 200).isEmpty(), "footway");
        assertTrue(ways(n, 201).isEmpty(), "area=yes");
        assertTrue(ways(n, 400).isEmpty(), "not a highway");
        assertEquals(2, ways(n, 100).size());
    }

    @Test
    void allProfileKeepsEveryHighway() {
        RoadNetwork n = new OsmReader(RoadProfile.ALL).read(TAGS);
        assertEquals(1, ways(n, 200).size());
        assertEquals(1, ways(n, 201).size());
        assertTrue(ways(n, 400).isEmpty());
    }

    @Test
    void onewayTagsAndImpliedOneways() {
        RoadNetwork n = new OsmReader(RoadProfile.CAR).read(TAGS);
        assertEquals(Oneway.NO, way(n, 100).oneway());
        assertEquals(Oneway.FORWARD, way(n, 101).oneway());
        assertEquals(Oneway.BACKWARD, way(n, 102).oneway());
        assertEquals(5, way(n, 102).drivingSource().osmId());
        assertEquals(Oneway.FORWARD, way(n, 103).oneway(), "junction=roundabout");
        assertEquals(Oneway.FORWARD, way(n, 104).oneway(), "highway=motorway");
        assertEquals(Oneway.NO, way(n, 105).oneway(), "an explicit oneway=no wins");
    }

    @Test
    void wayIsCutAtAMissingNodeAndSplitAtARepeatedOne() {
        OsmReader reader = new OsmReader(RoadProfile.CAR);
        LoadedNetwork loaded = reader.load(TAGS);
        RoadNetwork n = loaded.network();
        // 1-999 and 999-2 are cut, 2-2 is no segment, 2-4 stays with its index in the way
        List<RoadEdge> w = ways(n, 300);
        assertEquals(1, w.size());
        assertEquals(3, w.get(0).segmentIndex());
        assertEquals(1, loaded.report().waysCut());
        assertFalse(n.graph().edgeSet().stream().anyMatch(e -> e.first() == e.second()));
    }

    @Test
    void graphIsAMultigraphOfTheSegments() {
        RoadNetwork n = new OsmReader(RoadProfile.CAR).read(TAGS);
        assertEquals(n.edges().size(), n.graph().edgeSet().size());
        assertEquals(6, n.graph().vertexSet().size());
        assertEquals("Via Roma", way(n, 100).name());
    }

    @Test
    void everyVertexHasTheCoordinatesItsNodeHasInTheFile() throws Exception {
        Path map = Path.of("data/kubicka/00000006/map.osm");
        Map<Long, double[]> written = new HashMap<>();
        Matcher m = NODE.matcher(Files.readString(map));
        while (m.find()) {
            written.put(Long.parseLong(m.group(1)),
                    new double[] {Double.parseDouble(m.group(2)), Double.parseDouble(m.group(3))});
        }
        RoadNetwork n = new OsmReader(RoadProfile.CAR).read(map);
        assertTrue(n.nodes().size() > 1000, "a real extract");
        for (RoadNode v : n.nodes()) {
            double[] ll = written.get(v.osmId());
            assertEquals(ll[0], v.latDeg(), 0, "lat of node " + v.osmId());
            assertEquals(ll[1], v.lonDeg(), 0, "lon of node " + v.osmId());
        }
    }

    @Test
    void theMultigraphJoinsEverySegmentsOwnEnds() {
        RoadNetwork n = new OsmReader(RoadProfile.CAR).read(Path.of("data/kubicka/00000006/map.osm"));
        assertEquals(n.nodes().size(), n.graph().vertexSet().size());
        assertEquals(n.edges().size(), n.graph().edgeSet().size());
        for (int i = 0; i < n.edges().size(); i++) {
            RoadEdge e = n.edges().get(i);
            assertEquals(i, e.index());
            assertSame(e.first(), n.graph().getEdgeSource(e));
            assertSame(e.second(), n.graph().getEdgeTarget(e));
            assertSame(e.first(), n.nodes().get(e.first().index()));
        }
    }

    @Test
    void gzipCompressedExtractReadsTheSame(@TempDir Path tmp) throws Exception {
        Path gz = tmp.resolve("tags.osm.gz");
        try (OutputStream out = new GZIPOutputStream(Files.newOutputStream(gz))) {
            Files.copy(TAGS, out);
        }
        assertEquals(new OsmReader(RoadProfile.CAR).read(TAGS).edges().size(),
                new OsmReader(RoadProfile.CAR).read(gz).edges().size());
    }
}
