package io.github.stpiwc.network;

import io.github.stpiwc.geo.LocalFrame;
import io.github.stpiwc.geo.Longitude;
import java.util.List;
import java.util.function.Consumer;
import org.locationtech.jts.geom.Envelope;

/**
 * A uniform grid over the segments' bounding boxes, in degrees, in compressed row storage: the
 * cell starts and per cell the indices of its segments, next to each segment's box in floats
 * rounded outwards, so that a query passes over most entries without touching a segment object
 * (about 26 bytes a segment in all). The box in floats only lets through a little more than the
 * exact box; the exact box, from the segment's nodes, then decides as it did with boxes in
 * doubles. Built in linear time, reading the segments' nodes. A query visits each segment once, in the
 * first cell where its box and the query box overlap, so it needs no per-query state and is safe
 * to share between threads.
 *
 * <p>Longitudes are unwrapped from a seam ({@link #unwrap}): a longitude west of it is moved a turn
 * east, so that a segment across the antimeridian has a box of its own length, not the world's. On a
 * map no segment of which crosses the antimeridian the seam is -180 and every longitude is its own
 * (the grid is what it was without a seam); on one that has such a segment it is in the middle of the
 * widest band of longitude no segment touches (1-degree bins). A map with no such band (the planet)
 * keeps the seam at -180 and puts each segment across it in every column of its rows. A query box
 * across the seam looks at every column of its rows, and tests boxes a turn apart too.
 */
final class SegmentGrid {

    /** Bounds of the cell size, whatever the density of the map [m]. */
    private static final double MIN_CELL_M = 25;
    private static final double MAX_CELL_M = 2000;
    /** The grid holds at most this many cells. */
    private static final long MAX_CELLS = 1 << 22;

    /** The bounding box of every segment, longitudes unwrapped; empty (null) when there is none. */
    private final Envelope extent;
    /** Longitudes west of this one are moved a turn east [deg]: -180 unless a segment crosses the antimeridian. */
    private final double seam;
    /** Whether a segment crosses the seam: only on a map that covers every longitude. */
    private final boolean anyAcrossSeam;
    /** Whether every longitude is its own (no segment crosses the antimeridian): a query's fast path. */
    private final boolean plainLongitudes;
    private final double minLon;
    private final double minLat;
    private final double cellLon;
    private final double cellLat;
    private final int cols;
    private final int rows;
    private final int[] cellStart;
    /** The segment of each entry, cell after cell. */
    private final int[] items;
    /** Segment s's box {@code segmentBox[4s..4s+3]} (min lon, max lon unwrapped, min lat, max lat), rounded outwards. */
    private final float[] segmentBox;

    /** The grid of the segments of a network, read from its lists. */
    static SegmentGrid of(List<RoadNode> nodes, List<RoadEdge> edges) {
        return new SegmentGrid(edges);
    }

    /**
     * The grid of segments, read from their nodes: no copy of the coordinates is made, so that a
     * region's grid is built in little more heap than it keeps.
     *
     * @param edges the segments, at their indices
     */
    SegmentGrid(List<RoadEdge> edges) {
        int segments = edges.size();
        this.seam = seamOf(edges);
        this.segmentBox = new float[4 * segments];
        double x0 = Double.POSITIVE_INFINITY;
        double y0 = Double.POSITIVE_INFINITY;
        double x1 = Double.NEGATIVE_INFINITY;
        double y1 = Double.NEGATIVE_INFINITY;
        boolean across = false;
        for (int s = 0; s < segments; s++) {
            RoadEdge e = edges.get(s);
            double lon0 = minLon(e);
            double lon1 = maxLon(e);
            across |= lon1 > seam + 360;
            double lat0 = minLat(e);
            double lat1 = maxLat(e);
            segmentBox[4 * s] = floatBelow(lon0);
            segmentBox[4 * s + 1] = floatAbove(lon1);
            segmentBox[4 * s + 2] = floatBelow(lat0);
            segmentBox[4 * s + 3] = floatAbove(lat1);
            x0 = Math.min(x0, lon0);
            x1 = Math.max(x1, lon1);
            y0 = Math.min(y0, lat0);
            y1 = Math.max(y1, lat1);
        }
        this.anyAcrossSeam = across;
        this.plainLongitudes = seam == -180 && !across;
        if (across) {
            // every longitude is covered: the grid's columns are the whole turn
            x0 = seam;
            x1 = seam + 360;
        }
        this.extent = segments == 0 ? new Envelope() : new Envelope(x0, x1, y0, y1);
        if (segments == 0) {
            x0 = y0 = x1 = y1 = 0;
        }
        LocalFrame centre = LocalFrame.at((y0 + y1) / 2, (x0 + x1) / 2);
        double widthM = Math.max(1, (x1 - x0) * centre.metresPerDegLon());
        double heightM = Math.max(1, (y1 - y0) * LocalFrame.METRES_PER_DEG_LAT);
        // about one segment a cell
        double cellM = Math.sqrt(widthM * heightM / Math.max(1, segments));
        cellM = Math.max(MIN_CELL_M, Math.min(MAX_CELL_M, cellM));
        while ((long) (widthM / cellM + 1) * (long) (heightM / cellM + 1) > MAX_CELLS) {
            cellM *= 2;
        }
        this.minLon = x0;
        this.minLat = y0;
        this.cellLon = cellM / centre.metresPerDegLon();
        this.cellLat = cellM / LocalFrame.METRES_PER_DEG_LAT;
        this.cols = (int) ((x1 - x0) / cellLon) + 1;
        this.rows = (int) ((y1 - y0) / cellLat) + 1;
        int cells = cols * rows;
        int[] count = new int[cells + 1];
        for (int s = 0; s < segments; s++) {
            int cx0 = firstCol(s);
            int cx1 = lastCol(s);
            int cy1 = row(segmentBox[4 * s + 3]);
            for (int cy = row(segmentBox[4 * s + 2]); cy <= cy1; cy++) {
                for (int cx = cx0; cx <= cx1; cx++) {
                    count[cy * cols + cx + 1]++;
                }
            }
        }
        for (int i = 0; i < cells; i++) {
            count[i + 1] += count[i];
        }
        this.cellStart = count.clone();
        this.items = new int[count[cells]];
        // a segment is entered in the cells of its box in floats, which hold the cells of its exact
        // box: a query visits it in the same cell and order as it would with exact boxes
        int[] fill = count;
        for (int s = 0; s < segments; s++) {
            int cx0 = firstCol(s);
            int cx1 = lastCol(s);
            int cy1 = row(segmentBox[4 * s + 3]);
            for (int cy = row(segmentBox[4 * s + 2]); cy <= cy1; cy++) {
                for (int cx = cx0; cx <= cx1; cx++) {
                    items[fill[cy * cols + cx]++] = s;
                }
            }
        }
    }

    /** The first column a segment is entered in: every column for one across the seam. */
    private int firstCol(int s) {
        return segmentBox[4 * s + 1] > seam + 360 ? 0 : col(segmentBox[4 * s]);
    }

    private int lastCol(int s) {
        return segmentBox[4 * s + 1] > seam + 360 ? cols - 1 : col(segmentBox[4 * s + 1]);
    }

    /**
     * The seam of a map's longitudes: -180 when no segment crosses the antimeridian, else the middle
     * of the widest run of 1-degree bins that no segment touches (-180 when there is none).
     */
    static double seamOf(List<RoadEdge> edges) {
        boolean crosses = false;
        for (int s = 0; s < edges.size() && !crosses; s++) {
            RoadEdge e = edges.get(s);
            crosses = Math.abs(e.second().lonDeg() - e.first().lonDeg()) > 180;
        }
        if (!crosses) {
            return -180;
        }
        boolean[] touched = new boolean[360];
        for (int s = 0; s < edges.size(); s++) {
            RoadEdge e = edges.get(s);
            double a = e.first().lonDeg();
            double d = Longitude.delta(a, e.second().lonDeg());
            double west = d >= 0 ? a : a + d;
            int from = (int) Math.floor(west + 180);
            int to = (int) Math.floor(west + Math.abs(d) + 180);
            for (int k = from; k <= to; k++) {
                touched[Math.floorMod(k, 360)] = true;
            }
        }
        int bestStart = -1;
        int bestLength = 0;
        for (int start = 0; start < 360; start++) {
            if (touched[start] || !touched[Math.floorMod(start - 1, 360)]) {
                continue;
            }
            int length = 0;
            while (length < 360 && !touched[(start + length) % 360]) {
                length++;
            }
            if (length > bestLength) {
                bestStart = start;
                bestLength = length;
            }
        }
        return bestLength == 0 ? -180 : Longitude.normalize(-180 + bestStart + bestLength / 2.0);
    }

    /** The seam of the grid's longitudes [deg] (see {@link #unwrap}). */
    double seam() {
        return seam;
    }

    /** Whether a segment crosses the seam (a map of every longitude). */
    boolean anyAcrossSeam() {
        return anyAcrossSeam;
    }

    /** A longitude unwrapped from the seam: moved a turn east when west of it, else its own [deg]. */
    double unwrap(double lonDeg) {
        return lonDeg < seam ? lonDeg + 360 : lonDeg;
    }

    /** A segment's west end, unwrapped [deg]. */
    double minLon(RoadEdge e) {
        double a = unwrap(e.first().lonDeg());
        double b = unwrap(e.second().lonDeg());
        return Math.abs(a - b) > 180 ? Math.max(a, b) : Math.min(a, b);
    }

    /** A segment's east end, unwrapped: past the seam's turn for a segment across the seam [deg]. */
    double maxLon(RoadEdge e) {
        double a = unwrap(e.first().lonDeg());
        double b = unwrap(e.second().lonDeg());
        return Math.abs(a - b) > 180 ? Math.min(a, b) + 360 : Math.max(a, b);
    }

    private static double minLat(RoadEdge e) {
        return Math.min(e.first().latDeg(), e.second().latDeg());
    }

    private static double maxLat(RoadEdge e) {
        return Math.max(e.first().latDeg(), e.second().latDeg());
    }

    /** The greatest float not above a value (of a finite float's magnitude). */
    private static float floatBelow(double v) {
        float f = (float) v;
        // one float step down: the bits of a float of either sign move by one
        return f > v ? (f > 0 ? Float.intBitsToFloat(Float.floatToRawIntBits(f) - 1)
                : f < 0 ? Float.intBitsToFloat(Float.floatToRawIntBits(f) + 1) : -Float.MIN_VALUE) : f;
    }

    /** The least float not below a value (of a finite float's magnitude). */
    private static float floatAbove(double v) {
        return -floatBelow(-v);
    }

    /**
     * The bounding box of every segment, x longitude and y latitude [deg]; empty when there is none.
     * Its longitudes are unwrapped: on a map across the antimeridian its east edge is past 180 (the
     * edge's longitude plus 360).
     */
    Envelope extent() {
        return new Envelope(extent);
    }

    private int col(double lonDeg) {
        return Math.max(0, Math.min(cols - 1, (int) Math.floor((lonDeg - minLon) / cellLon)));
    }

    private int row(double latDeg) {
        return Math.max(0, Math.min(rows - 1, (int) Math.floor((latDeg - minLat) / cellLat)));
    }

    /**
     * Visits each segment whose bounding box meets the query box (degrees) once. The box runs east
     * from {@code qMinLon} to {@code qMaxLon}: across the antimeridian when {@code qMaxLon} is the
     * smaller, and either may lie past ±180.
     *
     * @param edges the segments, at their indices
     */
    void query(double qMinLon, double qMinLat, double qMaxLon, double qMaxLat, List<RoadEdge> edges,
               Consumer<RoadEdge> visitor) {
        if (qMaxLat < qMinLat || Double.isNaN(qMinLon) || Double.isNaN(qMaxLon)) {
            return;
        }
        if (plainLongitudes && plain(qMinLon, qMaxLon)) {
            queryPlain(qMinLon, qMinLat, qMaxLon, qMaxLat, edges, visitor);
            return;
        }
        double q0 = queryWest(qMinLon, qMaxLon);
        double q1 = queryEast(qMinLon, qMaxLon);
        // a box past the seam, or a map with segments across it, is tested a turn either way too
        boolean pastSeam = q1 - q0 >= 360 || q1 > seam + 360;
        boolean turns = pastSeam || anyAcrossSeam;
        int qx0 = pastSeam ? 0 : col(q0);
        int qx1 = pastSeam ? cols - 1 : col(q1);
        int qy0 = row(qMinLat);
        int qy1 = row(qMaxLat);
        for (int cy = qy0; cy <= qy1; cy++) {
            for (int cx = qx0; cx <= qx1; cx++) {
                int cell = cy * cols + cx;
                for (int k = cellStart[cell]; k < cellStart[cell + 1]; k++) {
                    int seg = items[k];
                    int b = 4 * seg;
                    if (segmentBox[b + 3] < qMinLat || segmentBox[b + 2] > qMaxLat
                            || !overlaps(segmentBox[b], segmentBox[b + 1], q0, q1, turns)) {
                        continue;
                    }
                    RoadEdge e = edges.get(seg);
                    double lon0 = minLon(e);
                    double lon1 = maxLon(e);
                    double lat0 = minLat(e);
                    double lat1 = maxLat(e);
                    if (lat1 < qMinLat || lat0 > qMaxLat || !overlaps(lon0, lon1, q0, q1, turns)) {
                        continue;
                    }
                    // visit in the first cell of the overlap only
                    int first = lon1 > seam + 360 ? 0 : col(lon0);
                    if (cx == Math.max(qx0, first) && cy == Math.max(qy0, row(lat0))) {
                        visitor.accept(e);
                    }
                }
            }
        }
    }

    /**
     * {@link #query} on a map no segment of which crosses the antimeridian, for a box within
     * [-180, 180]: every longitude is its own, and the loop is the one of a grid without a seam.
     */
    private void queryPlain(double qMinLon, double qMinLat, double qMaxLon, double qMaxLat, List<RoadEdge> edges,
                            Consumer<RoadEdge> visitor) {
        int qx0 = col(qMinLon);
        int qx1 = col(qMaxLon);
        int qy0 = row(qMinLat);
        int qy1 = row(qMaxLat);
        for (int cy = qy0; cy <= qy1; cy++) {
            for (int cx = qx0; cx <= qx1; cx++) {
                int cell = cy * cols + cx;
                for (int k = cellStart[cell]; k < cellStart[cell + 1]; k++) {
                    int seg = items[k];
                    int b = 4 * seg;
                    if (segmentBox[b + 1] < qMinLon || segmentBox[b] > qMaxLon || segmentBox[b + 3] < qMinLat
                            || segmentBox[b + 2] > qMaxLat) {
                        continue;
                    }
                    RoadEdge e = edges.get(seg);
                    double lon0 = Math.min(e.first().lonDeg(), e.second().lonDeg());
                    double lon1 = Math.max(e.first().lonDeg(), e.second().lonDeg());
                    double lat0 = minLat(e);
                    double lat1 = maxLat(e);
                    if (lon1 < qMinLon || lon0 > qMaxLon || lat1 < qMinLat || lat0 > qMaxLat) {
                        continue;
                    }
                    // visit in the first cell of the overlap only
                    if (cx == Math.max(qx0, col(lon0)) && cy == Math.max(qy0, row(lat0))) {
                        visitor.accept(e);
                    }
                }
            }
        }
    }

    /**
     * The west edge of a query box, unwrapped [deg]: {@code qMinLon} itself when the box lies east
     * of the seam within a turn of it (always, off the antimeridian).
     */
    double queryWest(double qMinLon, double qMaxLon) {
        return plain(qMinLon, qMaxLon) ? qMinLon : unwrap(Longitude.normalize(qMinLon));
    }

    /** The east edge of a query box, unwrapped: at most a turn east of {@link #queryWest} [deg]. */
    double queryEast(double qMinLon, double qMaxLon) {
        if (plain(qMinLon, qMaxLon)) {
            return qMaxLon;
        }
        double width = qMaxLon - qMinLon;
        return queryWest(qMinLon, qMaxLon) + (width < 0 ? width + 360 : width);
    }

    private boolean plain(double qMinLon, double qMaxLon) {
        return qMaxLon >= qMinLon && qMinLon >= seam && qMaxLon <= seam + 360;
    }

    /** Whether [lon0, lon1] meets [q0, q1], or (with {@code turns}) does so a turn east or west. */
    static boolean overlaps(double lon0, double lon1, double q0, double q1, boolean turns) {
        return lon1 >= q0 && lon0 <= q1
                || turns && (lon1 + 360 >= q0 && lon0 + 360 <= q1 || lon1 - 360 >= q0 && lon0 - 360 <= q1);
    }
}
