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

    /** A longitude of the antimeridian fixtures moved 166 degrees west, onto the same side of 14 degrees east. */
    private static String movedOff(String lon) {
        double v = Double.parseDouble(lon);
        return String.format(java.util.Locale.ROOT, "%.7f", v > 0 ? v - 166 : v + 360 - 166);
    }

    @Test
    void aTripAcrossTheAntimeridianIsMatchedAsTheSameTripMovedOffIt(@TempDir Path tmp) throws Exception {
        Path map = Fixtures.osm("antimeridian.osm");
        Path trip = Fixtures.trip("antimeridian_trip.csv");
        Path out = tmp.resolve("across");
        CliRun run = CliRun.of("match", "--osm", map.toString(), "--trip", trip.toString(), "--variant", "all",
                "--no-gpx", "--out", out.toString());
        assertEquals(ExitCodes.OK, run.exitCode(), run.err());
        assertEquals("", run.err(), "no fix is outside the map");
        for (String v : List.of("S0", "GV", "AV", "iwc")) {
            assertTrue(run.out().contains(v + ":" + " ".repeat(4 - v.length()) + "41 points, 41 matched, 0 unmatched"),
                    run.out());
        }
        assertTrue(run.out().contains("TP:  43 points, 43 matched, 0 unmatched, 0 restarts, route 0.43 km in 1 part"),
                run.out());
        List<String> route = Files.readAllLines(CliRun.latest(out).resolve("route.csv"));
        assertEquals(List.of("variant,part,seq,way_id,segment_index,source_node,target_node,length_m",
                "TP,1,1,10,0,1,2,106.45", "TP,1,2,10,1,2,3,212.90", "TP,1,3,10,2,3,4,106.45"), route);

        // the same map and trip moved to 14 degrees east give the same matches
        Path movedMap = tmp.resolve("moved.osm");
        java.util.regex.Matcher m = java.util.regex.Pattern.compile("lon=\"([-0-9.]+)\"").matcher(Files.readString(map));
        StringBuilder sb = new StringBuilder();
        while (m.find()) {
            m.appendReplacement(sb, "lon=\"" + movedOff(m.group(1)) + "\"");
        }
        m.appendTail(sb);
        Files.writeString(movedMap, sb.toString());
        Path movedTrip = tmp.resolve("moved.csv");
        List<String> fixes = Files.readAllLines(trip);
        StringBuilder t = new StringBuilder(fixes.get(0)).append('\n');
        for (String line : fixes.subList(1, fixes.size())) {
            String[] f = line.split(",");
            t.append(f[0]).append(',').append(f[1]).append(',').append(movedOff(f[2])).append(',').append(f[3]).append('\n');
        }
        Files.writeString(movedTrip, t.toString());
        Path movedOut = tmp.resolve("moved");
        CliRun moved = CliRun.of("match", "--osm", movedMap.toString(), "--trip", movedTrip.toString(), "--variant",
                "all", "--no-gpx", "--out", movedOut.toString());
        assertEquals(ExitCodes.OK, moved.exitCode(), moved.err());
        assertEquals(route, Files.readAllLines(CliRun.latest(movedOut).resolve("route.csv")));
        List<String> across = Files.readAllLines(CliRun.latest(out).resolve("matches.csv"));
        List<String> off = Files.readAllLines(CliRun.latest(movedOut).resolve("matches.csv"));
        assertEquals(off.size(), across.size());
        for (int i = 1; i < across.size(); i++) {
            // variant, candidates, way, segment, nodes, status and distances alike; the longitudes apart
            String[] a = across.get(i).split(",", -1);
            String[] b = off.get(i).split(",", -1);
            for (int c : new int[] {0, 4, 5, 6, 7, 8, 9, 11, 15, 18}) {
                assertEquals(b[c], a[c], "column " + c + " of row " + i + ": " + across.get(i));
            }
            if (!a[17].isEmpty()) {
                double lon = Double.parseDouble(a[17]);
                assertTrue(lon >= -180 && lon < 180, "snapped longitude in [-180, 180): " + across.get(i));
            }
        }
    }
}
