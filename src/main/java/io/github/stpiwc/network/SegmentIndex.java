package io.github.stpiwc.network;

import java.util.Locale;

/** How the segments of a window are found. */
public enum SegmentIndex {
    /** A uniform grid of the segments' bounding boxes (the default: fastest to build and to query here). */
    GRID,
    /** A JTS STR-tree of the segments' bounding boxes, built on first use. */
    STRTREE,
    /** No index: every segment of the graph, for every point, as the thesis does (Algorithm 1, lines 14-20). */
    NONE;

    /** The CLI name: grid, strtree or none. */
    public String cliName() {
        return name().toLowerCase(Locale.ROOT);
    }
}
