package io.github.stpiwc.osm;

/**
 * The bound on a tag value that a reader keeps: OSM's own, 255 characters (Unicode code points), as
 * the OSM API refuses longer values. A longer value, which no map exported from OSM holds, is cut
 * there rather than refused, and the reader counts it for the map's load line: a way whose
 * {@code name} is 200 kB would otherwise be copied into every row of {@code matches.csv} it is
 * matched on.
 */
final class TagValues {

    /** The longest value OSM allows, and the longest a reader keeps [characters]. */
    static final int MAX_CHARS = 255;

    private TagValues() {
    }

    /**
     * The value cut after {@link #MAX_CHARS} code points (never inside a surrogate pair); the same
     * instance when it is not longer, so that a caller tells a cut by identity. Null stays null.
     */
    static String bounded(String value) {
        if (value == null || value.length() <= MAX_CHARS || value.codePointCount(0, value.length()) <= MAX_CHARS) {
            return value;
        }
        return value.substring(0, value.offsetByCodePoints(0, MAX_CHARS));
    }
}
