package io.github.stpiwc.network;

import io.github.stpiwc.geo.LocalFrame;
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
 */
final class SegmentGrid {

    /** Bounds of the cell size, whatever the density of the map [m]. */
    private static final double MIN_CELL_M = 25;
    private static final double MAX_CELL_M = 2000;
    /** The grid holds at most this many cells. */
    private static final long MAX_CELLS = 1 << 22;

    /** The bounding box of every segment; empty (null) when there is none. */
    private final Envelope extent;
    private final double minLon;
    private final double minLat;
    private final double cellLon;
    private final double cellLat;
    private final int cols;
    private final int rows;
    private final int[] cellStart;
    /** The segment of each entry, cell after cell. */
    private final int[] items;
    /** Segment s's box {@code segmentBox[4s..4s+3]} (min lon, max lon, min lat, max lat), rounded outwards. */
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
        this.segmentBox = new float[4 * segments];
        double x0 = Double.POSITIVE_INFINITY;
        double y0 = Double.POSITIVE_INFINITY;
        double x1 = Double.NEGATIVE_INFINITY;
        double y1 = Double.NEGATIVE_INFINITY;
        for (int s = 0; s < segments; s++) {
            RoadEdge e = edges.get(s);
            double lon0 = minLon(e);
            double lon1 = maxLon(e);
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
            int cx0 = col(segmentBox[4 * s]);
            int cx1 = col(segmentBox[4 * s + 1]);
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
            int cx0 = col(segmentBox[4 * s]);
            int cx1 = col(segmentBox[4 * s + 1]);
            int cy1 = row(segmentBox[4 * s + 3]);
            for (int cy = row(segmentBox[4 * s + 2]); cy <= cy1; cy++) {
                for (int cx = cx0; cx <= cx1; cx++) {
                    items[fill[cy * cols + cx]++] = s;
                }
            }
        }
    }

    private static double minLon(RoadEdge e) {
        return Math.min(e.first().lonDeg(), e.second().lonDeg());
    }

    private static double maxLon(RoadEdge e) {
        return Math.max(e.first().lonDeg(), e.second().lonDeg());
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

    /** The bounding box of every segment, x longitude and y latitude [deg]; empty when there is none. */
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
     * Visits each segment whose bounding box meets the query box (degrees) once.
     *
     * @param edges the segments, at their indices
     */
    void query(double qMinLon, double qMinLat, double qMaxLon, double qMaxLat, List<RoadEdge> edges,
               Consumer<RoadEdge> visitor) {
        if (qMaxLon < qMinLon || qMaxLat < qMinLat) {
            return;
        }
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
                    double lon0 = minLon(e);
                    double lon1 = maxLon(e);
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
}
