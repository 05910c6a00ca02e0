package io.github.stpiwc.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** {@code network} prints the figures a user checks a map by. */
class NetworkCommandTest {

    private static final String MAP = "src/test/resources/io/github/stpiwc/network/two_components.osm";

    @Test
    void printsClassesOnewaysBoxAndComponents() {
        CliRun run = CliRun.of("network", "--osm", MAP);
        assertEquals(ExitCodes.OK, run.exitCode(), run.err());
        String out = run.out();
        assertTrue(out.contains("profile car: 6 segments, 8 nodes (3 of 4 ways kept, 0 cut"), out);
        assertTrue(out.contains("bounding box: longitude 9.0000000 to 9.0110000, latitude 45.0000000 to 45.0030000"), out);
        assertTrue(out.contains("oneway segments: 1 (16.7 %)"), out);
        assertTrue(out.contains("connected components: 2; the largest 4 segments (66.7 %), 5 nodes; "
                + "1 islands of fewer than 50 segments (2 segments)"), out);
        assertTrue(out.contains("| primary | 1 | 1 |\n| residential | 3 | 0 |\n| service | 2 | 0 |"), out);
    }

    @Test
    void aMissingMapIsBadInput() {
        CliRun run = CliRun.of("network", "--osm", "no/such/map.osm");
        assertEquals(ExitCodes.BAD_INPUT, run.exitCode(), run.out());
    }

    @Test
    void theTurnRestrictionsOfTheMapAreCounted() {
        CliRun run = CliRun.of("network", "--osm", "src/test/resources/io/github/stpiwc/tp/turns/only_straight_on.osm");
        assertEquals(ExitCodes.OK, run.exitCode(), run.err());
        assertTrue(run.out().contains("turn restrictions for cars: 1 applied (2 turns forbidden), 0 whose roads are "
                + "not in the map, 0 via a way or incomplete"), run.out());
    }
}
