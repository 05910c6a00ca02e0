package io.github.stpiwc.osm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.google.protobuf.ByteString;
import crosby.binary.Osmformat;
import io.github.stpiwc.Fixtures;
import io.github.stpiwc.InputException;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNode;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A node id given twice refuses the map where the copies' coordinates disagree (which is right
 * cannot be told, and either would move the roads through it) and is read once where they agree;
 * a way id given twice keeps its first copy. Both are counted on the map line.
 */
class DuplicateIdsTest {

    private static final String REFUSAL = "node 2 is given twice with other coordinates, at 41.714339, 12.574911 and "
            + "at 42.714339, 12.574911 (lat, lon): the map is refused, as either may be wrong (keep one copy of the "
            + "node)";

    @Test
    void aNodeGivenTwiceWithOtherCoordinatesRefusesTheMapNamingTheNodeAndBothCoordinates() {
        Path map = Fixtures.osm("duplicate_node_other_coordinates.osm");
        InputException e = assertThrows(InputException.class, () -> new OsmReader(RoadProfile.CAR).load(map));
        assertEquals(map + ": " + REFUSAL, e.getMessage());
    }

    @Test
    void aNodeGivenTwiceInARowWithOtherCoordinatesIsRefusedAtTheLineOfItsSecondCopy() {
        Path map = Fixtures.osm("duplicate_node_next_to_itself.osm");
        InputException e = assertThrows(InputException.class, () -> new OsmReader(RoadProfile.CAR).load(map));
        assertEquals(5, e.line(), e.getMessage());
        assertEquals(REFUSAL, e.problem());
    }

    @Test
    void aPbfNodeGivenTwiceWithOtherCoordinatesInTwoBlocksRefusesTheMap(@TempDir Path tmp) throws Exception {
        Path map = tmp.resolve("duplicate.osm.pbf");
        HostilePbf.write(map, List.of(HostilePbf.zlib(nodes(new long[] {1, 2, 3},
                        417_142_060L, 417_143_390L, 417_122_950L).toByteArray()),
                HostilePbf.zlib(nodes(new long[] {2}, 427_143_390L).toByteArray())));
        InputException e = assertThrows(InputException.class, () -> new OsmReader(RoadProfile.CAR).load(map));
        assertEquals(map + ": " + REFUSAL, e.getMessage());
    }

    /** A block of plain nodes at longitude 12.574911, and the road 1-2-3 when node 1 is among them. */
    private static Osmformat.PrimitiveBlock nodes(long[] ids, long... latE7) {
        Osmformat.PrimitiveGroup.Builder g = Osmformat.PrimitiveGroup.newBuilder();
        for (int i = 0; i < ids.length; i++) {
            g.addNodes(Osmformat.Node.newBuilder().setId(ids[i]).setLat(latE7[i]).setLon(125_749_110L));
        }
        Osmformat.PrimitiveBlock.Builder b = Osmformat.PrimitiveBlock.newBuilder().setGranularity(100)
                .setStringtable(Osmformat.StringTable.newBuilder().addS(ByteString.EMPTY)
                        .addS(ByteString.copyFromUtf8("highway")).addS(ByteString.copyFromUtf8("residential")))
                .addPrimitivegroup(g);
        if (ids[0] == 1) {
            b.addPrimitivegroup(Osmformat.PrimitiveGroup.newBuilder().addWays(Osmformat.Way.newBuilder().setId(10)
                    .addKeys(1).addVals(2).addRefs(1).addRefs(1).addRefs(1)));
        }
        return b.build();
    }

    @Test
    void nodesGivenTwiceAtTheSameCoordinatesAreReadOnceAndCounted() {
        LoadedNetwork loaded = new OsmReader(RoadProfile.CAR).load(Fixtures.osm("duplicate_node_same_coordinates.osm"));
        assertTrue(loaded.report().dropped().endsWith("; 2 duplicate node ids (same coordinates, read once)"),
                loaded.report().dropped());
        assertEquals(2, loaded.network().edges().size());
        assertEquals(3, loaded.network().nodes().size());
        RoadNode two = loaded.network().edges().get(0).second();
        assertEquals(2, two.osmId());
        assertEquals(41.714339, two.latDeg());
    }

    @Test
    void aWayGivenTwiceKeepsItsFirstCopyAndIsCounted() {
        LoadedNetwork loaded = new OsmReader(RoadProfile.CAR).load(Fixtures.osm("duplicate_way.osm"));
        assertTrue(loaded.report().dropped().endsWith("; 2 duplicate way ids (the first copy kept)"),
                loaded.report().dropped());
        List<RoadEdge> edges = loaded.network().edges();
        assertEquals(2, edges.size(), edges.toString());
        assertEquals("way 10 segment 0 (1-2)", edges.get(0).toString());
        assertEquals("First Copy", edges.get(0).name());
        assertEquals("residential", edges.get(0).highway());
        assertEquals("way 11 segment 0 (3-4)", edges.get(1).toString());
    }
}
