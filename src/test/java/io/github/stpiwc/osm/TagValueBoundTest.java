package io.github.stpiwc.osm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.network.RoadEdge;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A tag value longer than OSM's 255 characters (a way whose name is 200 kB) is cut there as it is
 * read, in XML and PBF alike, and the cut is counted on the map's load line.
 */
class TagValueBoundTest {

    private static final String NAME = HostileOsm.longName(200_000);

    private static void cutTo255AndCounted(LoadedNetwork loaded) {
        assertTrue(loaded.network().edges().size() > 0);
        for (RoadEdge e : loaded.network().edges()) {
            // compared by length and prefix: a failure must not print 200 kB
            assertEquals(255, e.name().length(), "the name's length");
            assertTrue(NAME.startsWith(e.name()), "the name's first 255 characters");
        }
        assertTrue(loaded.report().dropped().contains("; 1 tag value cut to OSM's 255 characters"),
                loaded.report().dropped());
    }

    @Test
    void aWayNameOf200KbIsCutTo255CharactersAndCountedInXml(@TempDir Path tmp) throws Exception {
        Path map = tmp.resolve("long_name.osm");
        HostileOsm.xmlRoad(map, NAME);
        cutTo255AndCounted(new OsmReader(RoadProfile.CAR).load(map));
    }

    @Test
    void aWayNameOf200KbIsCutTo255CharactersAndCountedInPbf(@TempDir Path tmp) throws Exception {
        Path map = tmp.resolve("long_name.osm.pbf");
        HostileOsm.pbfRoad(map, NAME);
        cutTo255AndCounted(new OsmReader(RoadProfile.CAR).load(map));
    }

    @Test
    void aValueOf255CharactersIsKeptWholeAndNotCounted(@TempDir Path tmp) throws Exception {
        Path map = tmp.resolve("name_255.osm");
        String name = HostileOsm.longName(255);
        HostileOsm.xmlRoad(map, name);
        LoadedNetwork loaded = new OsmReader(RoadProfile.CAR).load(map);
        assertTrue(name.equals(loaded.network().edges().get(0).name()), "kept whole");
        assertEquals("", loaded.report().dropped());
    }

    @Test
    void theCutCountsCharactersNotUtf16UnitsAndNeverSplitsAPair() {
        // 300 characters outside the basic plane: 600 UTF-16 units
        String clefs = "\uD834\uDD1E".repeat(300);
        String cut = TagValues.bounded(clefs);
        assertEquals(255, cut.codePointCount(0, cut.length()));
        assertEquals("\uD834\uDD1E".repeat(255), cut);
        String mixed = "a" + "\uD834\uDD1E".repeat(200);
        assertEquals(mixed, TagValues.bounded(mixed), "201 characters in 401 units are kept");
    }
}
