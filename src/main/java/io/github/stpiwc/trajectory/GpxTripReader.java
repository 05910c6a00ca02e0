package io.github.stpiwc.trajectory;

import io.github.stpiwc.InputException;
import io.github.stpiwc.xml.SecureXml;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import org.xml.sax.Attributes;
import org.xml.sax.Locator;
import org.xml.sax.SAXException;
import org.xml.sax.SAXParseException;
import org.xml.sax.helpers.DefaultHandler;

/**
 * Reads a GPX 1.0 or 1.1 file as trips: each track ({@code <trk>}) of track points
 * ({@code <trkpt>}) one trip, in file order, as a CSV's trip column splits a file; a file without
 * a track point reads its routes ({@code <rte>} of {@code <rtept>}), one trip each, or else its
 * waypoints ({@code <wpt>}, {@code gpsbabel}'s default) as one trip in file order, and says so in a
 * warning. A point has {@code lat}, {@code lon}, {@code <time>} (in every point of a trip or in
 * none: a trip without times is matched by TP and nearest-road only) and {@code <speed>} (m/s,
 * GPX 1.0's element or a 1.1 extension of that name) when present.
 */
final class GpxTripReader {

    private final TripOptions options;

    GpxTripReader(TripOptions options) {
        this.options = options;
    }

    /** The points of one track, route, or of the file's waypoints, as read. */
    private static final class Part {
        final String kind;
        String name;
        final List<GpsFix> fixes = new ArrayList<>();
        int skipped;
        final Speeds.Dropped speeds = new Speeds.Dropped();
        int untimed;
        long untimedLine;
        long untimedColumn;

        Part(String kind) {
            this.kind = kind;
        }
    }

    /**
     * Reads the trips of a GPX file: one per track with points, else one per route with points,
     * else one of the waypoints; one empty trip when it has no point at all.
     */
    List<Trajectory> read(Path file, byte[] bytes) {
        if (isBlank(bytes)) {
            throw new InputException(file, 1, 0, "empty file: expected a GPX document with <trkpt> elements");
        }
        List<Part> tracks = new ArrayList<>();
        List<Part> routes = new ArrayList<>();
        Part waypoints = new Part("wpt");
        DefaultHandler handler = new DefaultHandler() {
            private Locator locator;
            private Part part;
            private String pointTag;
            private boolean inPoint;
            private double lat;
            private double lon;
            private long line;
            private long column;
            private String problem;
            private Instant time;
            private double speed;
            private String speedDropped;
            private final StringBuilder text = new StringBuilder();

            @Override
            public void setDocumentLocator(Locator l) {
                locator = l;
            }

            private String local(String qName) {
                int colon = qName.indexOf(':');
                return colon < 0 ? qName : qName.substring(colon + 1);
            }

            @Override
            public void startElement(String uri, String localName, String qName, Attributes a) {
                text.setLength(0);
                String tag = local(qName);
                if (!inPoint && "trk".equals(tag)) {
                    part = new Part("trkpt");
                    tracks.add(part);
                } else if (!inPoint && "rte".equals(tag)) {
                    part = new Part("rtept");
                    routes.add(part);
                }
                if (!inPoint && part == null && "trkpt".equals(tag)) {
                    // a track point outside any <trk>: read as a track of its own
                    part = new Part("trkpt");
                    tracks.add(part);
                }
                boolean point = part != null && tag.equals(part.kind) || "wpt".equals(tag) && part == null;
                if (!inPoint && point) {
                    pointTag = tag;
                    inPoint = true;
                    line = locator.getLineNumber();
                    column = locator.getColumnNumber();
                    problem = null;
                    time = null;
                    speed = Double.NaN;
                    speedDropped = null;
                    lat = coordinate(a.getValue("lat"), "lat", 90);
                    lon = coordinate(a.getValue("lon"), "lon", 180);
                }
            }

            /** Keeps the first problem of the point. */
            private void note(String p) {
                problem = problem == null ? p : problem;
            }

            private double coordinate(String v, String key, double limit) {
                if (v == null) {
                    note("<" + pointTag + "> without " + key);
                    return Double.NaN;
                }
                try {
                    double d = Decimals.parse(v.trim());
                    if (Double.isNaN(d) || Double.isInfinite(d)) {
                        note("<" + pointTag + "> " + key + " is " + InputException.excerpt(v) + ", not a finite number");
                    } else if (!(d >= -limit && d <= limit)) {
                        note("<" + pointTag + "> " + key + " " + d + " is outside [-" + (int) limit + ", " + (int) limit
                                + "]");
                    }
                    return d;
                } catch (Decimals.TooLong e) {
                    note("<" + pointTag + "> " + key + " " + e.getMessage());
                    return Double.NaN;
                } catch (NumberFormatException e) {
                    note("<" + pointTag + "> " + key + " " + InputException.excerpt(v) + " is not a number"
                            + Decimals.hint(v));
                    return Double.NaN;
                }
            }

            @Override
            public void characters(char[] ch, int start, int length) {
                if (inPoint || part != null) {
                    text.append(ch, start, length);
                }
            }

            @Override
            public void endElement(String uri, String localName, String qName) throws SAXException {
                String tag = local(qName);
                if (!inPoint) {
                    if (part != null && "name".equals(tag) && part.name == null && !text.toString().isBlank()) {
                        part.name = text.toString().strip();
                    } else if (part != null && ("trk".equals(tag) || "rte".equals(tag))) {
                        part = null;
                    }
                    text.setLength(0);
                    return;
                }
                Part into = part == null ? waypoints : part;
                switch (tag) {
                    case "time" -> {
                        try {
                            time = Timestamps.parse(text.toString(), options.zone());
                        } catch (IllegalArgumentException e) {
                            note(e.getMessage());
                        }
                    }
                    case "speed" -> {
                        String v = text.toString().trim();
                        try {
                            speed = Decimals.parse(v);
                            if (!Double.isNaN(speed) && !Speeds.usable(speed)) {
                                speedDropped = v;
                                speed = Double.NaN;
                            }
                        } catch (Decimals.TooLong e) {
                            note("<speed> " + e.getMessage());
                        } catch (NumberFormatException e) {
                            note("<speed> " + InputException.excerpt(v) + " is not a number");
                        }
                    }
                    default -> {
                        if (!tag.equals(pointTag)) {
                            break;
                        }
                        inPoint = false;
                        if (problem == null && time == null && into.untimed == 0) {
                            into.untimedLine = line;
                            into.untimedColumn = column;
                        }
                        if (problem == null && time == null) {
                            into.untimed++;
                        }
                        if (problem != null) {
                            if (!options.skipBadRows()) {
                                throw new SAXParseException(problem, locator,
                                        new InputException(file, line, column, problem,
                                                InputException.Remedy.SKIP_BAD_ROWS));
                            }
                            into.skipped++;
                        } else {
                            into.fixes.add(new GpsFix(into.fixes.size(), time, lat, lon, speed, line));
                            if (speedDropped != null) {
                                into.speeds.add(line, speedDropped);
                            }
                        }
                    }
                }
                text.setLength(0);
            }
        };
        try {
            SecureXml.newParser().parse(new ByteArrayInputStream(bytes), handler);
        } catch (SAXParseException e) {
            if (e.getException() instanceof InputException ie) {
                throw ie;
            }
            throw new InputException(file, e.getLineNumber(), e.getColumnNumber(),
                    "not a GPX file: " + SecureXml.describe(e.getMessage()), e);
        } catch (SAXException | IOException e) {
            throw new InputException(file, 0, 0, "not a GPX file: " + SecureXml.describe(e.getMessage()), e);
        }
        String name = file.getFileName() == null ? file.toString() : file.getFileName().toString();
        tracks.removeIf(t -> t.fixes.isEmpty() && t.skipped == 0);
        routes.removeIf(r -> r.fixes.isEmpty() && r.skipped == 0);
        List<Part> parts = !tracks.isEmpty() ? tracks : !routes.isEmpty() ? routes
                : waypoints.fixes.isEmpty() && waypoints.skipped == 0 ? List.of(new Part("trkpt")) : List.of(waypoints);
        List<Trajectory> out = new ArrayList<>();
        for (int k = 0; k < parts.size(); k++) {
            Part p = parts.get(k);
            String tripName = parts.size() == 1 ? name : p.name != null ? p.name
                    : ("trkpt".equals(p.kind) ? "track " : "route ") + (k + 1);
            List<String> warnings = new ArrayList<>();
            if ("rtept".equals(p.kind)) {
                warnings.add("no track (<trk>) in the file: its route" + (parts.size() == 1 ? " (<rte>) is" : "s (<rte>) are")
                        + " read as the trip" + (parts.size() == 1 ? "" : "s") + ", its <rtept> points as fixes");
            } else if ("wpt".equals(p.kind)) {
                warnings.add("no track (<trk>) nor route (<rte>) in the file: its " + p.fixes.size()
                        + " waypoints (<wpt>) are read as the trip, in file order");
            }
            out.add(trip(file, tripName, p, warnings));
        }
        return out;
    }

    /** One part as a trip: without times when no point has one; else those with one, or refused. */
    private Trajectory trip(Path file, String name, Part p, List<String> warnings) {
        String readAs = "GPX <" + p.kind + ">";
        if (p.speeds.warning() != null) {
            warnings.add(p.speeds.warning());
        }
        if (p.untimed == p.fixes.size() && !p.fixes.isEmpty()) {
            warnings.add(0, "no <time> in the " + ("trkpt".equals(p.kind) ? "track" : "rtept".equals(p.kind) ? "route"
                    : "waypoints") + ": only TP and nearest-road match a trip without times");
            return new Trajectory(file, name, p.fixes, p.skipped, readAs + "; no times", warnings);
        }
        List<GpsFix> fixes = p.fixes;
        int skipped = p.skipped;
        if (p.untimed > 0) {
            String problem = "<" + p.kind + "> without <time>, where " + (p.fixes.size() - p.untimed)
                    + " other points have one";
            if (!options.skipBadRows()) {
                throw new InputException(file, p.untimedLine, p.untimedColumn, problem,
                        InputException.Remedy.SKIP_BAD_ROWS);
            }
            fixes = new ArrayList<>();
            for (GpsFix f : p.fixes) {
                if (f.hasTime()) {
                    fixes.add(new GpsFix(fixes.size(), f.time(), f.latDeg(), f.lonDeg(), f.speedMps(), f.line()));
                }
            }
            skipped += p.untimed;
        }
        TimeChecks.order(fixes, warnings);
        return new Trajectory(file, name, fixes, skipped, readAs + "; times as given", warnings);
    }

    private static boolean isBlank(byte[] bytes) {
        for (byte b : bytes) {
            if (b != ' ' && b != '\t' && b != '\r' && b != '\n') {
                return false;
            }
        }
        return true;
    }
}
