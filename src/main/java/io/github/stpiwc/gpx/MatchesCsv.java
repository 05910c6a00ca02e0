package io.github.stpiwc.gpx;

import io.github.stpiwc.matching.MatchResult;
import io.github.stpiwc.matching.MatchedPoint;
import java.io.IOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.format.DateTimeFormatter;
import java.util.Collection;
import java.util.Locale;
import org.apache.commons.csv.CSVFormat;
import org.apache.commons.csv.CSVPrinter;

/**
 * The per-point table of a run, {@code matches.csv} (spec section 10): one row per variant and point
 * it was asked to match, unmatched points with an empty {@code way_id}. This is the contract that
 * evaluation and other tools read.
 */
public final class MatchesCsv {

    /** The columns, in order. */
    public static final String[] HEADER = {"index", "timestamp", "lat", "lon", "variant", "candidates", "way_id",
        "segment_index", "source_node", "target_node", "weight", "d_m", "a_rad", "b_rad", "w_d", "status"};

    private MatchesCsv() {
    }

    /** Writes the rows of every result, variant after variant. */
    public static void write(Path file, Collection<MatchResult> results) throws IOException {
        try (Writer w = Files.newBufferedWriter(file, StandardCharsets.UTF_8);
             CSVPrinter out = new CSVPrinter(w, CSVFormat.DEFAULT.builder().setHeader(HEADER)
                     .setRecordSeparator('\n').get())) {
            for (MatchResult r : results) {
                for (MatchedPoint p : r.points()) {
                    boolean m = p.isMatched();
                    out.printRecord(p.fix().index(), DateTimeFormatter.ISO_INSTANT.format(p.fix().time()),
                            GpxWriter.coordinate(p.fix().latDeg()), GpxWriter.coordinate(p.fix().lonDeg()),
                            p.variant().code(), p.candidates(),
                            m ? p.segment().wayId() : "", m ? p.segment().segmentIndex() : "",
                            m ? p.source().osmId() : "", m ? p.target().osmId() : "",
                            number(p.score()), number(p.distanceM()), number(p.aRad()), number(p.bRad()),
                            number(p.distanceWeight()), p.status().name().toLowerCase(Locale.ROOT));
                }
            }
        }
    }

    private static String number(double v) {
        return Double.isNaN(v) ? "" : String.format(Locale.ROOT, "%.6f", v);
    }
}
