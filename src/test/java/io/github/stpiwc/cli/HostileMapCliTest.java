package io.github.stpiwc.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.Fixtures;
import io.github.stpiwc.osm.HostileOsm;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** What {@code match} and {@code network} do with hostile or careless maps, as a user sees it. */
class HostileMapCliTest {

    /** What a failed assertion prints of a run's output: its first 2000 characters. */
    private static String excerpt(String text) {
        return text.length() <= 2000 ? text : text.substring(0, 2000) + "...";
    }

    @Test
    void aWayNameOf200KbIsCutTo255CharactersOnEveryRowAndCountedOnTheMapLine(@TempDir Path tmp) throws Exception {
        Path map = tmp.resolve("long_name.osm");
        HostileOsm.xmlRoad(map, HostileOsm.longName(200_000));
        Path trip = tmp.resolve("trip.csv");
        HostileOsm.tripAlong(trip, 100);
        Path out = tmp.resolve("out");
        CliRun run = CliRun.of("match", "--osm", map.toString(), "--trip", trip.toString(), "--variant", "TP,iwc",
                "--no-gpx", "--out", out.toString());
        assertEquals(ExitCodes.OK, run.exitCode(), run.err());
        assertTrue(run.out().contains("; 1 tag value cut to OSM's 255 characters)"), excerpt(run.out()));
        Path matches = CliRun.latest(out).resolve("matches.csv");
        List<String> rows = Files.readAllLines(matches);
        assertTrue(rows.size() > 190, "100 rows of TP, 98 of iwc: " + rows.size());
        assertTrue(Files.size(matches) < 200_000, "about 400 bytes a row, not 200 kB: " + Files.size(matches));
        assertTrue(rows.get(1).contains("," + HostileOsm.longName(255) + ",residential,"),
                "the name cut to 255 characters: " + rows.get(1).length() + " characters in the row");

        CliRun network = CliRun.of("network", "--osm", map.toString());
        assertEquals(ExitCodes.OK, network.exitCode(), network.err());
        assertTrue(network.out().lines().findFirst().orElseThrow()
                .endsWith("; 1 tag value cut to OSM's 255 characters)"), excerpt(network.out()));
    }

    @Test
    void aNodeGivenTwiceWithOtherCoordinatesIsBadInputInOneLineAndIdenticalCopiesAreCounted() {
        Path conflicting = Fixtures.osm("duplicate_node_other_coordinates.osm");
        CliRun.of("network", "--osm", conflicting.toString()).assertFailed(ExitCodes.BAD_INPUT, conflicting, "",
                "node 2 is given twice with other coordinates, at 41.714339, 12.574911 and at 42.714339, 12.574911");
        CliRun same = CliRun.of("network", "--osm", Fixtures.osm("duplicate_node_same_coordinates.osm").toString());
        assertEquals(ExitCodes.OK, same.exitCode(), same.err());
        assertTrue(same.out().lines().findFirst().orElseThrow()
                .endsWith("; 2 duplicate node ids (same coordinates, read once))"), same.out());
        CliRun ways = CliRun.of("network", "--osm", Fixtures.osm("duplicate_way.osm").toString());
        assertTrue(ways.out().lines().findFirst().orElseThrow()
                .endsWith("; 2 duplicate way ids (the first copy kept))"), ways.out());
    }

    @Test
    void aGzipOfOneAttributeOf768MibIsBadInputInOneLineUnderAHeapOf64Mb(@TempDir Path tmp) throws Exception {
        Path bomb = tmp.resolve("bomb.osm.gz");
        HostileOsm.gzipBomb(bomb, 768);
        Path dir = tmp.resolve("child");
        long start = System.nanoTime();
        Process child = ChildCli.start(dir, 64, "network", "--osm", bomb.toString());
        try {
            assertTrue(child.waitFor(60, TimeUnit.SECONDS), "the child ended within a minute");
        } finally {
            child.destroyForcibly();
        }
        double seconds = (System.nanoTime() - start) / 1e9;
        assertEquals(List.of("stp-iwc: " + bomb + ": map refused: the tag <node> at byte 61 of its XML holds more "
                + "than 1048576 bytes, its attributes included, past the budget of bytes for one string (OSM allows "
                + "255 characters a value) (or raise it with --max-map-string-bytes)"), ChildCli.stderr(dir));
        assertEquals(ExitCodes.BAD_INPUT, child.exitValue());
        assertTrue(seconds < 30, seconds + " s");
    }

    @Test
    void anXmlMapPastABudgetIsBadInputNamingTheBudgetsFlag(@TempDir Path tmp) throws Exception {
        Path map = Fixtures.osm("one_road.osm");
        CliRun.of("network", "--osm", map.toString(), "--max-map-nodes", "2").assertFailed(ExitCodes.BAD_INPUT, map,
                "5:", "map refused: the node here brings it to 3 nodes, past the budget of 2 (or raise it with "
                        + "--max-map-nodes)");
        Path twice = tmp.resolve("twice.osm.gz");
        Path once = tmp.resolve("once.osm.gz");
        HostileOsm.gzip(map, once);
        HostileOsm.gzip(once, twice);
        CliRun.of("network", "--osm", twice.toString()).assertFailed(ExitCodes.BAD_INPUT, twice, "",
                "gzip-compressed twice");
    }
}
