package io.github.stpiwc.trajectory;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.Fixtures;
import io.github.stpiwc.InputException;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** What the CSV trip reader says about each way a trip file can be broken. */
class CsvTripReaderBadInputTest {

    private static final TripReader STRICT = new TripReader(TripOptions.defaults());
    private static final TripReader SKIPPING = new TripReader(
            new TripOptions(SpeedUnit.MPS, true, TripOptions.defaults().zone()));

    private static InputException refused(String fixture) {
        Path file = Fixtures.trip(fixture);
        InputException e = assertThrows(InputException.class, () -> STRICT.read(file));
        assertEquals(file, e.file());
        assertTrue(e.getMessage().startsWith(file.toString()), e.getMessage());
        return e;
    }

    @ParameterizedTest(name = "{0}: line {1}, {2}")
    @CsvSource(delimiter = '|', textBlock = """
            empty.csv                            | 1 | empty file
            no_latitude_column.csv               | 1 | no latitude column (named latitude or lat; columns found: timestamp, lat_deg
            no_longitude_column.csv              | 1 | no longitude column (named longitude or lon or lng or long; columns found: timestamp
            text_in_latitude.csv                 | 4 | latitude 'north' is not a number
            text_in_last_row_without_newline.csv | 5 | longitude '12.60x' is not a number
            latitude_out_of_range.csv            | 3 | latitude 91.5 is outside [-90, 90]
            longitude_out_of_range.csv           | 3 | longitude -180.5 is outside [-180, 180]
            nan_latitude.csv                     | 3 | latitude is 'NaN', not a finite number
            infinite_longitude.csv               | 3 | longitude is 'Infinity', not a finite number
            unparseable_timestamp.csv            | 3 | unreadable timestamp '2015-13-45T99:00:00Z'
            timestamp_out_of_range.csv           | 3 | unreadable timestamp '266333333333333310000000000000'
            latin1_encoding.csv                  | 3 | not UTF-8 text
            utf8_then_latin1.csv                 | 5 | not UTF-8 text
            """)
    void namesTheLineAndTheProblem(String fixture, long line, String problem) {
        InputException e = refused(fixture);
        assertEquals(line, e.line(), e.getMessage());
        assertTrue(e.problem().contains(problem), e.getMessage());
    }

    @Test
    void headerOnlyIsAnEmptyTripNotAnError() {
        Trajectory t = STRICT.read(Fixtures.trip("header_only.csv"));
        assertEquals(0, t.size());
        assertEquals(0, t.skippedRows());
    }

    @Test
    void skipBadRowsSkipsTheRowAndCountsIt() {
        Trajectory t = SKIPPING.read(Fixtures.trip("text_in_latitude.csv"));
        assertEquals(5, t.size());
        assertEquals(1, t.skippedRows());
        assertEquals(java.util.List.of(2L, 3L, 5L, 6L, 7L), t.fixes().stream().map(GpsFix::line).toList());
    }

    @Test
    void backwardsAndRepeatedTimestampsAreReadAsTheyAre() {
        // ordering is the matcher's business: the reader keeps every row in file order
        Trajectory back = STRICT.read(Fixtures.trip("backwards_timestamps.csv"));
        Trajectory repeated = STRICT.read(Fixtures.trip("repeated_timestamps.csv"));
        assertEquals(10, back.size());
        assertTrue(back.fixes().get(4).secondsTo(back.fixes().get(5)) < 0);
        assertEquals(10, repeated.size());
        assertEquals(0.0, repeated.fixes().get(4).secondsTo(repeated.fixes().get(5)));
    }

    @Test
    void oneAndTwoPointsAreRead() {
        assertEquals(1, STRICT.read(Fixtures.trip("one_point.csv")).size());
        assertEquals(2, STRICT.read(Fixtures.trip("two_points.csv")).size());
    }
}
