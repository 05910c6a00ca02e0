package io.github.stpiwc;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;

/** The message is one line whatever the file held. */
class InputExceptionTest {

    private static final Path FILE = Path.of("trip.csv");

    @Test
    void messageNamesFileLineColumnAndProblem() {
        assertEquals("trip.csv:4:17: bad", new InputException(FILE, 4, 17, "bad").getMessage());
        assertEquals("trip.csv:4: bad", new InputException(FILE, 4, 0, "bad").getMessage());
        assertEquals("trip.csv: bad", new InputException(FILE, 0, 9, "bad").getMessage());
    }

    @Test
    void lineBreaksQuotedFromTheFileAreEscaped() {
        // a quoted CSV field may hold line breaks: found by fuzzing the trip reader
        String value = InputException.excerpt("1\r\n2\u0000");
        InputException e = new InputException(FILE, 3, 0, "unreadable timestamp " + value);
        assertEquals("trip.csv:3: unreadable timestamp '1\\r\\n2\\u0000'", e.getMessage());
        assertEquals(1, e.getMessage().lines().count());
    }

    @Test
    void longValuesAndProblemsAreCut() {
        String value = "9".repeat(100_000);
        assertEquals("'" + "9".repeat(40) + "...'", InputException.excerpt(value));
        String problem = new InputException(FILE, 1, 0, value).problem();
        assertTrue(problem.length() <= 1003, "problem of " + problem.length() + " characters");
    }
}
