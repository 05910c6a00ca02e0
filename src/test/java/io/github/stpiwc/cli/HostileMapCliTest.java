package io.github.stpiwc.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.Fixtures;
import io.github.stpiwc.osm.HostileOsm;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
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
}
