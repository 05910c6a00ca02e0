package io.github.stpiwc.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The README's first command: {@code match} with no map or trip runs on the bundled sample. */
class MatchSampleTest {

    @Test
    void matchWithoutInputsRunsOnTheBundledSample(@TempDir Path out) {
        StringWriter o = new StringWriter();
        int exit = Main.run(new String[] {"match", "--out", out.toString(), "--no-gpx"},
                new PrintWriter(o), new PrintWriter(new StringWriter()));
        assertEquals(ExitCodes.OK, exit);
        assertTrue(o.toString().contains("00000051_matlab_it.csv: 984 points"), o.toString());
        assertTrue(o.toString().contains("iwc: 982 points"), o.toString());
    }

    @Test
    void helpGivesUnitsAndDefaults() {
        StringWriter o = new StringWriter();
        assertEquals(ExitCodes.OK, Main.run(new String[] {"match", "--help"}, new PrintWriter(o),
                new PrintWriter(new StringWriter())));
        String help = o.toString();
        assertTrue(help.contains("--max-axis=M") && help.contains("[m] (default: 300"), help);
        assertTrue(help.contains("--grow-if-empty=N") && help.contains("(default: 4)"), help);
    }

    @Test
    void unknownVariantIsAUsageErrorNamingTheChoices() {
        StringWriter e = new StringWriter();
        int exit = Main.run(new String[] {"match", "--variant", "XY", "--no-gpx"}, new PrintWriter(new StringWriter()),
                new PrintWriter(e));
        assertEquals(ExitCodes.USAGE, exit);
        String first = e.toString().lines().findFirst().orElse("");
        assertTrue(first.contains("--variant: unknown strategy 'XY': choose one of S0, GV, AV, iwc, TP, nearest, all"),
                e.toString());
        assertTrue(e.toString().lines().skip(1).allMatch(l -> l.contains("--help")), e.toString());
    }
}
