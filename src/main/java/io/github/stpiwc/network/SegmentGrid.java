package io.github.stpiwc.network;

import io.github.stpiwc.geo.LocalFrame;
import java.util.List;
import java.util.function.Consumer;

/**
 * A uniform grid over the segments' bounding boxes, in degrees, held in two int arrays (cell starts
 * and the segment indices of each cell, compressed row storage): built in linear time with no
 * object per segment. A query visits each segment once, in the first cell where its box and the
 * query box overlap, so it needs no per-query state and is safe to share between threads.
 */
final class SegmentGrid {

    /** Bounds of the cell size, whatever the density of the map [m]. */
    private static final double MIN_CELL_M = 25;
    private static final double MAX_CELL_M = 2000;
    /** The grid holds at most this many cells. */
    private static final long MAX_CELLS = 1 << 22;

    private final List<RoadEdge> edges;
    private final double minLon;
    private final double minLat;
    private final double cellLon;
    private final double cellLat;
    private final int cols;
    private final int rows;
    private final int[] cellStart;
    private final int[] items;

    SegmentGrid(List<RoadEdge> edges) {
        this.edges = edges;
        double x0 = Double.POSITIVE_INFINITY;
        double y0 = Double.POSITIVE_INFINITY;
        double x1 = Double.NEGATIVE_INFINITY;
        double y1 = Double.NEGATIVE_INFINITY;
        for (RoadEdge e : edges) {
            x0 = Math.min(x0, Math.min(e.first().lonDeg(), e.second().lonDeg()));
            x1 = Math.max(x1, Math.max(e.first().lonDeg(), e.second().lonDeg()));
            y0 = Math.min(y0, Math.min(e.first().latDeg(), e.second().latDeg()));
            y1 = Math.max(y1, Math.max(e.first().latDeg(), e.second().latDeg()));
        }
        if (edges.isEmpty()) {
            x0 = y0 = x1 = y1 = 0;
        }
        LocalFrame centre = LocalFrame.at((y0 + y1) / 2, (x0 + x1) / 2);
        double widthM = Math.max(1, (x1 - x0) * centre.metresPerDegLon());
        double heightM = Math.max(1, (y1 - y0) * LocalFrame.METRES_PER_DEG_LAT);
        // about one segment a cell
        double cellM = Math.sqrt(widthM * heightM / Math.max(1, edges.size()));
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
        int[] count = new int[cols * rows + 1];
        for (RoadEdge e : edges) {
            forEachCell(e, cell -> count[cell + 1]++);
        }
        for (int i = 0; i < cols * rows; i++) {
            count[i + 1] += count[i];
        }
        this.cellStart = count.clone();
        this.items = new int[count[cols * rows]];
        int[] fill = count;
        for (RoadEdge e : edges) {
            forEachCell(e, cell -> items[fill[cell]++] = e.index());
        }
    }

    @FunctionalInterface
    private interface CellVisitor {
        void visit(int cell);
    }

    private void forEachCell(RoadEdge e, CellVisitor v) {
        int cx0 = col(Math.min(e.first().lonDeg(), e.second().lonDeg()));
        int cx1 = col(Math.max(e.first().lonDeg(), e.second().lonDeg()));
        int cy0 = row(Math.min(e.first().latDeg(), e.second().latDeg()));
        int cy1 = row(Math.max(e.first().latDeg(), e.second().latDeg()));
        for (int cy = cy0; cy <= cy1; cy++) {
            for (int cx = cx0; cx <= cx1; cx++) {
                v.visit(cy * cols + cx);
            }
        }
    }

    private int col(double lon) {
        return Math.max(0, Math.min(cols - 1, (int) Math.floor((lon - minLon) / cellLon)));
    }

    private int row(double lat) {
        return Math.max(0, Math.min(rows - 1, (int) Math.floor((lat - minLat) / cellLat)));
    }

    /** Visits each segment whose bounding box meets the query box (degrees) once. */
    void query(double qMinLon, double qMinLat, double qMaxLon, double qMaxLat, Consumer<RoadEdge> visitor) {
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
                    RoadEdge e = edges.get(items[k]);
                    double eMinLon = Math.min(e.first().lonDeg(), e.second().lonDeg());
                    double eMaxLon = Math.max(e.first().lonDeg(), e.second().lonDeg());
                    double eMinLat = Math.min(e.first().latDeg(), e.second().latDeg());
                    double eMaxLat = Math.max(e.first().latDeg(), e.second().latDeg());
                    if (eMaxLon < qMinLon || eMinLon > qMaxLon || eMaxLat < qMinLat || eMinLat > qMaxLat) {
                        continue;
                    }
                    // visit in the first cell of the overlap only
                    if (cx == Math.max(qx0, col(eMinLon)) && cy == Math.max(qy0, row(eMinLat))) {
                        visitor.accept(e);
                    }
                }
            }
        }
    }
}
