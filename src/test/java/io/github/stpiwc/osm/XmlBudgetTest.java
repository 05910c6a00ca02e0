package io.github.stpiwc.osm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.Fixtures;
import io.github.stpiwc.InputException;
import java.io.OutputStream;
import java.lang.management.ManagementFactory;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.zip.GZIPOutputStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * The budgets of {@link LoadOptions} hold for OSM XML, plain or gzip, as they do for PBF: the bytes
 * as inflated, the nodes, ways, relations and strings, and the bytes of one tag (which the parser
 * would hold whole), each refused in one line naming the file, where (the element's line, or the
 * byte of the XML) and the budget; and gzip that is not one clean stream of members (gzip again
 * inside, bytes after the end, a wrong CRC) is refused saying so.
 */
class XmlBudgetTest {

    private static final Path ONE_ROAD = Fixtures.osm("one_road.osm");

    private static InputException refused(Path map, LoadOptions budgets) {
        InputException e = assertThrows(InputException.class, () -> new OsmReader(RoadProfile.CAR, budgets).load(map));
        assertEquals(1, e.getMessage().lines().count(), e.getMessage());
        assertTrue(e.getMessage().startsWith(map + ":"), e.getMessage());
        return e;
    }

    @Test
    void aGzipOfOneAttributeOf768MibIsRefusedByTheBudgetOfAStringWithinAFewMegabytes(@TempDir Path tmp)
            throws Exception {
        Path bomb = tmp.resolve("bomb.osm.gz");
        HostileOsm.gzipBomb(bomb, 768);
        assertTrue(Files.size(bomb) < 1_000_000, "under 1 MB: " + Files.size(bomb));
        var threads = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        long before = threads.getThreadAllocatedBytes(Thread.currentThread().getId());
        long start = System.nanoTime();
        InputException e = refused(bomb, LoadOptions.defaults());
        double seconds = (System.nanoTime() - start) / 1e9;
        long allocated = threads.getThreadAllocatedBytes(Thread.currentThread().getId()) - before;
        assertEquals(bomb + ": map refused: the tag <node> at byte 61 of its XML holds more than 1048576 bytes, its "
                + "attributes included, past the budget of bytes for one string (OSM allows 255 characters a value) "
                + "(or raise the budget: LoadOptions.withMaxStringBytes)", e.getMessage());
        assertEquals(InputException.Remedy.MAP_STRING_BYTES, e.remedy());
        assertTrue(seconds < 5, seconds + " s");
        assertTrue(allocated < 32L << 20, allocated + " bytes allocated");
    }

    @Test
    void aTagPastTheBudgetOfAStringIsRefusedInPlainXmlNamingItsByte(@TempDir Path tmp) throws Exception {
        Path map = tmp.resolve("long_name.osm");
        HostileOsm.xmlRoad(map, HostileOsm.longName(5000));
        InputException e = refused(map, LoadOptions.defaults().withMaxStringBytes(4096));
        long at = Files.readString(map).indexOf("<tag k=\"name\"");
        assertEquals("map refused: the tag <tag> at byte " + at + " of its XML holds more than 4096 bytes, its "
                + "attributes included, past the budget of bytes for one string (OSM allows 255 characters a value)",
                e.problem());
        // at the default budget the value is read, and cut to OSM's 255 characters
        assertEquals(255, new OsmReader(RoadProfile.CAR).read(map).edges().get(0).name().length());
    }

    @Test
    void aCommentPastTheBudgetOfAStringIsRefusedThoughItHoldsQuotesAndAngleBrackets(@TempDir Path tmp)
            throws Exception {
        Path map = tmp.resolve("comment.osm");
        Files.writeString(map, Files.readString(ONE_ROAD).replace("<way id=\"10\">",
                "<!-- it's \"a\" <comment> -->\n  <!--" + "<'\"".repeat(2000) + "-->\n  <way id=\"10\">"));
        assertEquals(2, new OsmReader(RoadProfile.CAR, LoadOptions.defaults().withMaxStringBytes(7000)).read(map)
                .edges().size());
        InputException e = refused(map, LoadOptions.defaults().withMaxStringBytes(5000));
        assertTrue(e.problem().startsWith("map refused: a comment at byte " + Files.readString(map).indexOf("<!--<")
                + " of its XML holds more than 5000 bytes, past"), e.getMessage());
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', textBlock = """
            nodes     | bad-input/osm/one_road.osm      | 5  | the node here brings it to 3 nodes, past the budget of 2
            ways      | bad-input/osm/duplicate_way.osm | 18 | the way here brings it to 3 ways, past the budget of 2
            strings   | bad-input/osm/one_road.osm      | 10 | the tag here brings it to 2 strings (tag keys and values), past the budget of 1
            """)
    void anXmlMapPastItsBudgetOfElementsIsRefusedAtTheElement(String what, String map, long line, String problem) {
        Path file = Path.of("src/test/resources", map);
        LoadOptions d = LoadOptions.defaults();
        LoadOptions budgets = switch (what) {
            case "nodes" -> d.withMaxNodes(2);
            case "ways" -> d.withMaxWays(2);
            default -> d.withMaxStrings(1);
        };
        InputException e = refused(file, budgets);
        assertEquals(line, e.line(), e.getMessage());
        assertEquals("map refused: " + problem, e.problem());
    }

    @Test
    void anXmlMapPastItsBudgetOfRelationsIsRefusedAtTheRelation(@TempDir Path tmp) throws Exception {
        Path two = tmp.resolve("two_relations.osm");
        String xml = Files.readString(Path.of("src/test/resources/io/github/stpiwc/tp/turns/no_left_turn.osm"));
        int at = xml.indexOf("  <relation");
        String relation = xml.substring(at, xml.indexOf("</relation>") + "</relation>".length() + 1);
        Files.writeString(two, xml.substring(0, at) + relation + relation.replace("id=\"9\"", "id=\"10\"")
                + xml.substring(at + relation.length()));
        InputException e = refused(two, LoadOptions.defaults().withMaxRelations(1));
        assertEquals("map refused: the relation here brings it to 2 relations, past the budget of 1", e.problem());
        assertEquals(InputException.Remedy.MAP_RELATIONS, e.remedy());
    }

    @Test
    void aGzipMapPastItsBudgetOfBytesIsRefusedCountingTheInflatedBytes(@TempDir Path tmp) throws Exception {
        Path map = tmp.resolve("one_road.osm.gz");
        HostileOsm.gzip(ONE_ROAD, map);
        long inflated = Files.size(ONE_ROAD);
        long budget = (Files.size(map) + inflated) / 2;
        InputException e = refused(map, LoadOptions.defaults().withMaxBytes(budget));
        assertEquals("map refused: its XML passes the budget of " + budget + " uncompressed bytes", e.problem());
        assertEquals(InputException.Remedy.MAP_BYTES, e.remedy());
        assertEquals(2, new OsmReader(RoadProfile.CAR, LoadOptions.defaults().withMaxBytes(inflated)).read(map)
                .edges().size());
    }

    @Test
    void aPlainXmlMapPastItsBudgetOfBytesIsRefused() {
        InputException e = refused(ONE_ROAD, LoadOptions.defaults().withMaxBytes(100));
        assertEquals("map refused: its XML passes the budget of 100 uncompressed bytes", e.problem());
    }

    @Test
    void aPbfStringPastTheBudgetOfAStringIsRefusedNamingTheBlock(@TempDir Path tmp) throws Exception {
        Path map = tmp.resolve("long_name.osm.pbf");
        HostileOsm.pbfRoad(map, HostileOsm.longName(5000));
        InputException e = refused(map, LoadOptions.defaults().withMaxStringBytes(4096));
        assertEquals(map + ": map refused: block 1 at byte 57 holds a string of 5000 bytes, past the budget of 4096 "
                + "bytes for one string (OSM allows 255 characters a value) (or raise the budget: "
                + "LoadOptions.withMaxStringBytes)", e.getMessage());
    }

    @Test
    void aMapGzippedTwiceIsSaidToBeSoNotNotUtf8(@TempDir Path tmp) throws Exception {
        Path twice = tmp.resolve("map.osm.gz.gz");
        Path once = tmp.resolve("map.osm.gz");
        HostileOsm.gzip(ONE_ROAD, once);
        HostileOsm.gzip(once, twice);
        InputException e = refused(twice, LoadOptions.defaults());
        assertEquals(twice + ": gzip-compressed twice: what it inflates to is gzip again (decompress it once: gunzip -c "
                + "map.osm.gz.gz > map.osm.gz)", e.getMessage());
    }

    @Test
    void aGzippedPbfIsSaidToBeSo(@TempDir Path tmp) throws Exception {
        Path pbf = tmp.resolve("map.osm.pbf.gz");
        HostileOsm.gzip(Fixtures.osm("one_road.osm.pbf"), pbf);
        InputException e = refused(pbf, LoadOptions.defaults());
        assertTrue(e.problem().startsWith("a gzip-compressed PBF file"), e.getMessage());
    }

    @Test
    void bytesAfterTheLastGzipMemberAreRefusedNamingWhereTheyStart(@TempDir Path tmp) throws Exception {
        Path map = tmp.resolve("garbage.osm.gz");
        HostileOsm.gzip(ONE_ROAD, map);
        long end = Files.size(map);
        Files.write(map, "garbage".getBytes(), java.nio.file.StandardOpenOption.APPEND);
        InputException e = refused(map, LoadOptions.defaults());
        assertEquals(map + ": the gzip data ends at byte " + end + ", and the bytes after it are not gzip: the file is "
                + "damaged or has something appended (its XML would be read as if whole)", e.getMessage());
    }

    @Test
    void gzipMembersOneAfterTheOtherAreReadAsOneFile(@TempDir Path tmp) throws Exception {
        String xml = Files.readString(ONE_ROAD);
        int cut = xml.indexOf("<way");
        Path map = tmp.resolve("members.osm.gz");
        try (OutputStream out = Files.newOutputStream(map)) {
            for (String part : new String[] {xml.substring(0, cut), xml.substring(cut)}) {
                GZIPOutputStream gz = new GZIPOutputStream(out) {
                    @Override
                    public void close() throws java.io.IOException {
                        finish();
                    }
                };
                gz.write(part.getBytes());
                gz.close();
            }
        }
        assertEquals(2, new OsmReader(RoadProfile.CAR).read(map).edges().size());
    }

    @Test
    void aGzipMemberWhoseCrcDoesNotMatchIsRefused(@TempDir Path tmp) throws Exception {
        Path map = tmp.resolve("crc.osm.gz");
        HostileOsm.gzip(ONE_ROAD, map);
        byte[] b = Files.readAllBytes(map);
        b[b.length - 8] ^= 1;
        Files.write(map, b);
        InputException e = refused(map, LoadOptions.defaults());
        assertTrue(e.problem().contains("corrupt or truncated gzip data: the compressed data does not match its CRC-32"),
                e.getMessage());
    }
}
