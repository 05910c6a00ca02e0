package io.github.stpiwc.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.stpiwc.Fixtures;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * {@code match} on a broken trip: exit code, one line naming file, line (and column for GPX) and
 * problem, no stack trace, and nothing left in the output folder.
 */
class BadTripCliTest {

    @TempDir
    Path tmp;

    @ParameterizedTest(name = "{0} -> exit {1} at ''{2}'': {3}")
    @CsvSource(delimiter = '|', textBlock = """
            empty.csv                            | 3 | 1  | empty file
            no_latitude_column.csv               | 3 | 1  | no latitude column (named latitude or lat; columns found: timestamp, lat_deg
            no_longitude_column.csv              | 3 | 1  | no longitude column (named longitude or lon or lng or long; columns found: timestamp
            text_in_latitude.csv                 | 3 | 4  | latitude 'north' is not a number (or use --skip-bad-rows)
            text_in_last_row_without_newline.csv | 3 | 5  | longitude '12.60x' is not a number
            latitude_out_of_range.csv            | 3 | 3  | latitude 91.5 is outside [-90, 90]
            longitude_out_of_range.csv           | 3 | 3  | longitude -180.5 is outside [-180, 180]
            nan_latitude.csv                     | 3 | 3  | latitude is 'NaN', not a finite number
            infinite_longitude.csv               | 3 | 3  | longitude is 'Infinity', not a finite number
            unparseable_timestamp.csv            | 3 | 3  | unreadable timestamp '2015-13-45T99:00:00Z'
            timestamp_out_of_range.csv           | 3 | 3  | unreadable timestamp '266333333333333310000000000000'
            latin1_encoding.csv                  | 3 | 3  | not UTF-8 text
            utf8_then_latin1.csv                 | 3 | 5  | not UTF-8 text
            quote_inside_quoted_field.csv        | 3 | 3  | malformed CSV: a quoted field goes on after its closing quote
            html_error_page.csv                  | 3 | 1  | an HTML page, not a trip (CSV or GPX)
            header_only.csv                      | 5 |    | 0 points: nothing to match
            one_point.csv                        | 5 |    | 1 point: nothing to match
            two_points.csv                       | 5 |    | 2 points: nothing to match
            empty.gpx                            | 3 | 1  | empty file
            trkpt_without_lat.gpx                | 3 | 5: | <trkpt> without lat
            trkpt_without_lon.gpx                | 3 | 5: | <trkpt> without lon
            text_in_lat.gpx                      | 3 | 6: | <trkpt> lat 'north' is not a number (or use --skip-bad-rows)
            lat_out_of_range.gpx                 | 3 | 5: | <trkpt> lat -90.5 is outside [-90, 90]
            lon_out_of_range.gpx                 | 3 | 5: | <trkpt> lon 181.0 is outside [-180, 180]
            nan_lat.gpx                          | 3 | 5: | <trkpt> lat is 'NaN', not a finite number
            infinite_lon.gpx                     | 3 | 5: | <trkpt> lon is '-Infinity', not a finite number
            unparseable_time.gpx                 | 3 | 5: | unreadable timestamp 'yesterday noon'
            latin1_undeclared.gpx                | 3 | 3: | not UTF-8 text
            billion_laughs.gpx                   | 3 | 2: | DOCTYPE declarations are refused
            no_trkpt.gpx                         | 5 |    | 0 points: nothing to match
            one_point.gpx                        | 5 |    | 1 point: nothing to match
            two_points.gpx                       | 5 |    | 2 points: nothing to match
            """)
    void failsWithOneLineAndLeavesNoFile(String fixture, int exitCode, String location, String problem) {
        Path trip = Fixtures.trip(fixture);
        Path out = tmp.resolve("out");
        CliRun.of("match", "--osm", Fixtures.SAMPLE_OSM.toString(), "--trip", trip.toString(), "--out", out.toString())
                .assertFailed(exitCode, trip, location == null ? "" : location, problem);
        CliRun.assertNothingIn(out);
    }

    @Test
    void aTripOfOneOrTwoPointsPointsToTheStrategiesThatMatchIt() {
        for (String fixture : List.of("two_points.csv", "one_point.gpx")) {
            Path trip = Fixtures.trip(fixture);
            String points = fixture.startsWith("two") ? "2 points" : "1 point";
            CliRun.of("match", "--osm", Fixtures.SAMPLE_OSM.toString(), "--trip", trip.toString(), "--out",
                            tmp.resolve("out").toString())
                    .assertFailed(ExitCodes.NOTHING_TO_MATCH, trip, "", points + ": nothing to match (STP-IWC needs at "
                            + "least 3: the window of two fixes matches the third); TP and nearest match "
                            + (points.startsWith("2") ? "them: ask for them alone (--variant TP,nearest)"
                            : "it: ask for them alone (--variant TP,nearest)"));
            CliRun tp = CliRun.of("match", "--osm", Fixtures.SAMPLE_OSM.toString(), "--trip", trip.toString(),
                    "--variant", "TP,nearest", "--out", tmp.resolve("tp").toString());
            assertEquals(ExitCodes.OK, tp.exitCode(), tp.err());
        }
        CliRun.assertNothingIn(tmp.resolve("out"));
    }
}
