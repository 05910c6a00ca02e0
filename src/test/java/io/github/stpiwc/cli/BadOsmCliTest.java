package io.github.stpiwc.cli;

import io.github.stpiwc.Fixtures;
import java.nio.file.Path;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * {@code match} on a broken or hostile map: exit code 3, one line naming file, line and column and
 * problem, no stack trace, and nothing left in the output folder.
 */
class BadOsmCliTest {

    @TempDir
    Path tmp;

    @ParameterizedTest(name = "{0} at ''{1}'': {2}")
    @CsvSource(delimiter = '|', textBlock = """
            empty.osm                 | 1    | empty file
            not_xml.osm               | 1:1  | not XML
            truncated.osm             | 8:   | truncated XML: the file ends inside an element
            node_without_lat.osm      | 6:   | <node> without lat
            node_without_lon.osm      | 6:   | <node> without lon
            way_nodes_all_missing.osm | 6:   | no road segment for profile 'car': 1 ways seen, 1 kept by the profile
            no_car_road.osm           |      | no road segment for profile 'car': 3 ways seen, 0 kept by the profile
            xxe.osm                   | 2:   | DOCTYPE declarations are refused
            billion_laughs.osm        | 2:   | DOCTYPE declarations are refused
            not_gzip.osm.gz           |      | named .gz but not gzip-compressed
            truncated.osm.gz          | 3    | corrupt or truncated gzip data
            truncated.osm.pbf         |      | truncated PBF: block 1 at byte 73 ends in its data
            corrupt.osm.pbf           |      | corrupt PBF: block 1 at byte 73: its zlib data is corrupt
            """)
    void failsWithOneLineAndLeavesNoFile(String fixture, String location, String problem) {
        Path map = Fixtures.osm(fixture);
        Path out = tmp.resolve("out");
        CliRun.of("match", "--osm", map.toString(), "--trip", Fixtures.SAMPLE_TRIP.toString(), "--out", out.toString())
                .assertFailed(ExitCodes.BAD_INPUT, map, location == null ? "" : location, problem);
        CliRun.assertNothingIn(out);
    }
}
