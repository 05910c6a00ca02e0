package io.github.stpiwc.gpx;

import com.fasterxml.jackson.core.JsonEncoding;
import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import io.github.stpiwc.matching.MatchResult;
import io.github.stpiwc.matching.MatchedPoint;
import io.github.stpiwc.matching.Route;
import io.github.stpiwc.matching.SnappedPosition;
import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import io.github.stpiwc.network.RoadNode;
import java.io.BufferedWriter;
import java.io.IOException;
import java.io.OutputStream;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.format.DateTimeFormatter;
import java.util.Collection;
import java.util.Locale;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamWriter;
import org.apache.commons.csv.CSVFormat;
import org.apache.commons.csv.CSVPrinter;

/**
 * The matched route as files people open: {@code route.csv} (the contract other tools read: the
 * driven segments in travel order), {@code route.geojson} (RFC 7946: a LineString per part and a
 * Point per matched fix at its snapped position, coordinates longitude, latitude) and a GPX 1.1
 * track per strategy (the route's vertices, one {@code <trkseg>} per part, and the snapped fixes as
 * a second track; only the latter for a strategy without a path, so that no route is invented).
 */
public final class RouteFiles {

    /** The columns of {@code route.csv}, in order. */
    public static final String[] CSV_HEADER = {"variant", "part", "seq", "way_id", "segment_index", "source_node",
        "target_node", "length_m"};


    private RouteFiles() {
    }

    /** Writes {@code route.csv}: one row per driven segment, source → target as driven. */
    public static void writeCsv(Path file, Collection<Route> routes, RoadNetwork network) throws IOException {
        try (Writer w = Files.newBufferedWriter(file, StandardCharsets.UTF_8);
             CSVPrinter out = new CSVPrinter(w, CSVFormat.DEFAULT.builder().setHeader(CSV_HEADER)
                     .setRecordSeparator('\n').get())) {
            for (Route r : routes) {
                for (Route.Part p : r.parts()) {
                    for (int k = 0; k < p.size(); k++) {
                        RoadEdge e = p.segment(network, k);
                        boolean fwd = p.inWayOrder(k);
                        out.printRecord(r.strategy().code(), p.number(), k + 1, e.wayId(), e.segmentIndex(),
                                (fwd ? e.first() : e.second()).osmId(), (fwd ? e.second() : e.first()).osmId(),
                                metres(Route.lengthM(e)));
                    }
                }
            }
        }
    }

    /**
     * Writes {@code route.geojson}: per route, a LineString feature per part ({@code variant},
     * {@code part}, {@code length_m}, {@code start}, {@code end}, {@code first_point},
     * {@code last_point}), then a Point feature per matched fix at its snapped position.
     */
    public static void writeGeoJson(Path file, Collection<Route> routes, Collection<MatchResult> results,
                                    RoadNetwork network) throws IOException {
        try (OutputStream os = Files.newOutputStream(file);
             JsonGenerator g = new JsonFactory().createGenerator(os, JsonEncoding.UTF8)) {
            g.writeStartObject();
            g.writeStringField("type", "FeatureCollection");
            g.writeArrayFieldStart("features");
            for (Route r : routes) {
                for (Route.Part p : r.parts()) {
                    g.writeStartObject();
                    g.writeStringField("type", "Feature");
                    g.writeObjectFieldStart("properties");
                    g.writeStringField("variant", r.strategy().code());
                    g.writeNumberField("part", p.number());
                    g.writeNumberField("length_m", Math.round(p.lengthM(network) * 100) / 100.0);
                    if (p.start() != null && p.end() != null) {
                        g.writeStringField("start", DateTimeFormatter.ISO_INSTANT.format(p.start()));
                        g.writeStringField("end", DateTimeFormatter.ISO_INSTANT.format(p.end()));
                    }
                    g.writeNumberField("first_point", p.firstPoint());
                    g.writeNumberField("last_point", p.lastPoint());
                    g.writeEndObject();
                    g.writeObjectFieldStart("geometry");
                    g.writeStringField("type", "LineString");
                    g.writeArrayFieldStart("coordinates");
                    for (RoadNode n : p.vertices(network)) {
                        position(g, n.lonDeg(), n.latDeg());
                    }
                    g.writeEndArray();
                    g.writeEndObject();
                    g.writeEndObject();
                }
            }
            for (MatchResult res : results) {
                for (MatchedPoint m : res.points()) {
                    SnappedPosition s = SnappedPosition.of(m);
                    if (s == null) {
                        continue;
                    }
                    g.writeStartObject();
                    g.writeStringField("type", "Feature");
                    g.writeObjectFieldStart("properties");
                    g.writeStringField("variant", res.strategy().code());
                    g.writeNumberField("point", m.fix().index());
                    if (m.fix().hasTime()) {
                        g.writeStringField("time", DateTimeFormatter.ISO_INSTANT.format(m.fix().time()));
                    }
                    g.writeNumberField("way_id", m.segment().wayId());
                    g.writeNumberField("segment_index", m.segment().segmentIndex());
                    g.writeNumberField("offset_m", Math.round(s.offsetM() * 100) / 100.0);
                    g.writeNumberField("d_m", Math.round(m.distanceM() * 100) / 100.0);
                    g.writeEndObject();
                    g.writeObjectFieldStart("geometry");
                    g.writeStringField("type", "Point");
                    g.writeFieldName("coordinates");
                    position(g, s.lonDeg(), s.latDeg());
                    g.writeEndObject();
                    g.writeEndObject();
                }
            }
            g.writeEndArray();
            g.writeEndObject();
        }
    }

    /** An RFC 7946 position: longitude, then latitude. */
    private static void position(JsonGenerator g, double lonDeg, double latDeg) throws IOException {
        g.writeStartArray();
        g.writeNumber(lonDeg);
        g.writeNumber(latDeg);
        g.writeEndArray();
    }

    /**
     * Writes a strategy's GPX 1.1 file: the route's vertices as a track with one segment per part
     * (none when {@code route} is null), then the snapped fixes, with their times, as a second track.
     */
    public static void writeGpx(Path file, Route route, MatchResult result, RoadNetwork network) throws IOException {
        try (Writer out = new BufferedWriter(Files.newBufferedWriter(file, StandardCharsets.UTF_8))) {
            XMLStreamWriter x = GpxWriter.start(out);
            String code = result.strategy().code();
            if (route != null) {
                x.writeStartElement("trk");
                GpxWriter.element(x, "name", code + " route");
                GpxWriter.element(x, "desc", route.parts().size() + " part(s), " + metres(route.lengthM(network)) + " m");
                for (Route.Part p : route.parts()) {
                    x.writeStartElement("trkseg");
                    for (RoadNode n : p.vertices(network)) {
                        x.writeEmptyElement("trkpt");
                        x.writeAttribute("lat", snapped(n.latDeg()));
                        x.writeAttribute("lon", snapped(n.lonDeg()));
                    }
                    x.writeEndElement();
                }
                x.writeEndElement();
                x.writeCharacters("\n");
            }
            x.writeStartElement("trk");
            GpxWriter.element(x, "name", code + " snapped fixes");
            x.writeStartElement("trkseg");
            for (MatchedPoint m : result.points()) {
                SnappedPosition s = SnappedPosition.of(m);
                if (s == null) {
                    continue;
                }
                x.writeStartElement("trkpt");
                x.writeAttribute("lat", snapped(s.latDeg()));
                x.writeAttribute("lon", snapped(s.lonDeg()));
                if (m.fix().hasTime()) {
                    GpxWriter.element(x, "time", DateTimeFormatter.ISO_INSTANT.format(m.fix().time()));
                }
                GpxWriter.element(x, "name", Integer.toString(m.fix().index()));
                x.writeEndElement();
            }
            x.writeEndElement();
            x.writeEndElement();
            x.writeCharacters("\n");
            GpxWriter.end(x);
        } catch (XMLStreamException e) {
            throw new IOException("cannot write " + file + ": " + e.getMessage(), e);
        }
    }

    /** A snapped coordinate: 9 decimals (0.1 mm), so that it still lies on its segment. */
    static String snapped(double deg) {
        return String.format(Locale.ROOT, "%.9f", deg);
    }

    private static String metres(double m) {
        return String.format(Locale.ROOT, "%.2f", m);
    }
}
