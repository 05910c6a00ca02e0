package io.github.stpiwc.report;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import io.github.stpiwc.gpx.AtomicFile;
import io.github.stpiwc.gpx.OutputException;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;

/**
 * A self-contained HTML report of a run: one file, no network needed. The page holds the road
 * network around the trip, the GPS points, one switchable layer a variant (the chosen segment of
 * every matched point), with ground truth the true route, point scores and the evaluation table,
 * and draws them on a canvas with its own small script (pan with the mouse, zoom with the wheel,
 * hover a point for its details). The data is embedded as JSON in
 * {@code <script type="application/json" id="report-data">}, laid out as {@link ReportJson} says.
 */
public final class HtmlReport {

    /** Road segments farther than this outside the trip's bounding box are left out [m]. */
    public static final double DEFAULT_MARGIN_M = 500.0;

    /** The id of the script element holding the data. */
    public static final String DATA_ELEMENT_ID = "report-data";

    private static final String RESOURCES = "/io/github/stpiwc/report/";

    private final double marginM;

    /** A report with the default margin of {@value #DEFAULT_MARGIN_M} m. */
    public HtmlReport() {
        this(DEFAULT_MARGIN_M);
    }

    /** @param marginM the network margin around the trip's bounding box [m], at least 0 */
    public HtmlReport(double marginM) {
        if (!(marginM >= 0)) {
            throw new IllegalArgumentException("margin must be at least 0 m: " + marginM);
        }
        this.marginM = marginM;
    }

    /**
     * Writes the report to {@code file}, atomically.
     *
     * @throws OutputException when the file cannot be written
     */
    public void write(Path file, ReportInput in) {
        AtomicFile.write(file, tmp -> {
            try (Writer w = Files.newBufferedWriter(tmp, StandardCharsets.UTF_8)) {
                render(in, w);
            }
        });
    }

    /** Writes the report's HTML to {@code out}, which is left open. */
    public void render(ReportInput in, Writer out) throws IOException {
        NetworkClip clip = NetworkClip.of(in.network(), in.trip(), in.results().values(), marginM);
        String template = resource("report.html");
        int at = 0;
        while (true) {
            int open = template.indexOf("@@", at);
            if (open < 0) {
                out.write(template, at, template.length() - at);
                return;
            }
            int close = template.indexOf("@@", open + 2);
            if (close < 0) {
                throw new IllegalStateException("report.html: unclosed placeholder at " + open);
            }
            out.write(template, at, open - at);
            placeholder(template.substring(open + 2, close), in, clip, out);
            at = close + 2;
        }
    }

    private void placeholder(String name, ReportInput in, NetworkClip clip, Writer out) throws IOException {
        switch (name) {
            case "TITLE" -> out.write(Html.escape(in.title()));
            case "SUBTITLE" -> out.write(Html.escape(subtitle(in, clip)));
            case "STYLE" -> out.write(resource("report.css"));
            case "SCRIPT" -> out.write(resource("report.js"));
            case "LAYERS" -> out.write(HtmlTables.layers(in, clip.edges().size()));
            case "TABLES" -> {
                if (in.hasTruth()) {
                    out.write(HtmlTables.evaluation(in.evaluation().report().scores()));
                }
                out.write(HtmlTables.summary(in.results()));
            }
            case "DATA" -> data(in, clip, out);
            default -> throw new IllegalStateException("report.html: unknown placeholder @@" + name + "@@");
        }
    }

    private String subtitle(ReportInput in, NetworkClip clip) {
        return String.format(Locale.ROOT, "%s: %,d GPS points; map %s profile, %,d road segments, %,d drawn "
                        + "(within %.0f m of the trip's bounding box)", in.trip().source(), in.trip().size(),
                in.network().profile(), clip.segmentsInMap(), clip.edges().size(), marginM);
    }

    private void data(ReportInput in, NetworkClip clip, Writer out) throws IOException {
        JsonGenerator g = new JsonFactory().createGenerator(out);
        g.disable(JsonGenerator.Feature.AUTO_CLOSE_TARGET);
        g.setCharacterEscapes(new ScriptSafeEscapes());
        ReportJson.write(g, in, clip, marginM);
        g.close();
    }

    private static String resource(String name) {
        try (InputStream s = HtmlReport.class.getResourceAsStream(RESOURCES + name)) {
            if (s == null) {
                throw new IllegalStateException("missing resource " + RESOURCES + name);
            }
            return new String(s.readAllBytes(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
