package io.github.stpiwc.fleet;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Instant;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** A fleet line becomes a fix, or one line naming the source, the line and the problem. */
class FixCsvTest {

    @Test
    void aLineWithAllColumnsIsAFix() {
        FixInput in = FixCsv.parse("v7,2015-01-01T00:00:01.500Z,41.5,12.25,3.5", "fleet.csv", 2, 99);
        assertEquals(new FleetFix("v7", Instant.parse("2015-01-01T00:00:01.500Z").toEpochMilli(), 41.5, 12.25, 3.5, 99),
                in.fix());
    }

    @Test
    void speedMayBeMissingOrEmptyAndTimesEpochSecondsOrWithoutOffset() {
        assertTrue(Double.isNaN(FixCsv.parse("v,1420070401,41.5,12.25", "f", 1, 0).fix().speedMps()));
        assertEquals(1420070401000L, FixCsv.parse("v,1420070401,41.5,12.25,", "f", 1, 0).fix().timeMs());
        assertEquals(1420070401000L, FixCsv.parse("v,2015-01-01T00:00:01,41.5,12.25,", "f", 1, 0).fix().timeMs());
        assertEquals(1420070401000L, FixCsv.parse("v,2015-01-01T01:00:01+01:00,41.5,12.25", "f", 1, 0).fix().timeMs());
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
        "v1,2015-01-01T00:00:01Z,41.5                 | fleet.csv:17: 3 fields, need vehicle_id,timestamp,latitude,longitude[,speed]",
        "v1,yesterday,41.5,12.2                       | fleet.csv:17: timestamp 'yesterday' is neither ISO-8601 nor epoch seconds",
        "v1,2015-01-01T00:00:01Z,91,12.2              | fleet.csv:17: latitude '91' is not a number in [-90, 90]",
        "v1,2015-01-01T00:00:01Z,41.5,NaN             | fleet.csv:17: longitude 'NaN' is not a number in [-180, 180]",
        "v1,2015-01-01T00:00:01Z,41.5,12.2,fast       | fleet.csv:17: speed 'fast' is not a number >= 0 [m/s]",
        "' ,2015-01-01T00:00:01Z,41.5,12.2'           | fleet.csv:17: empty vehicle_id"})
    void aBadLineIsItsReasonWithFileAndLine(String line, String reason) {
        FixInput in = FixCsv.parse(line, "fleet.csv", 17, 0);
        assertEquals(reason, in.error());
        assertTrue(!in.isFix());
    }

    @Test
    void theHeaderAndBlankLinesHoldNoFix() {
        assertTrue(FixCsv.isHeaderOrBlank(FixCsv.HEADER));
        assertTrue(FixCsv.isHeaderOrBlank("  "));
    }
}
