package io.github.stpiwc.osm;

/**
 * What reading an OSM file kept and dropped, so that nothing is dropped silently.
 *
 * @param nodesSeen          {@code <node>} elements read
 * @param waysSeen           {@code <way>} elements read
 * @param waysKept           ways kept by the road profile
 * @param waysCut            kept ways cut at one or more nodes missing from the extract
 * @param waysWithoutNodes   kept ways that yield no segment because fewer than two of their nodes
 *                           are in the file
 * @param roadNodes          vertices of the road graph
 * @param segments           segments (edges) of the road graph
 * @param bytesRead          bytes of the file as stored (compressed size for .gz)
 * @param waysWithoutSegment kept ways that yield no segment, those of {@code waysWithoutNodes}
 *                           included (the others name two known nodes that are never consecutive,
 *                           or one node repeated)
 * @param unknownBlocks      PBF blocks of a type the reader does not know, skipped (0 for XML)
 * @param tagValuesCut       values of the tags the reader looks at that were longer than OSM's 255
 *                           characters, cut there (a value is counted each time it is read)
 * @param duplicateNodes     node ids given more than once at the same coordinates, each extra copy
 *                           counted (read once; other coordinates refuse the map)
 * @param duplicateWays      ids of kept ways given more than once, each later copy counted (the
 *                           first copy is kept, the later ones dropped)
 */
public record OsmLoadReport(long nodesSeen, long waysSeen, long waysKept, long waysCut, long waysWithoutNodes,
                            int roadNodes, int segments, long bytesRead, long waysWithoutSegment,
                            long unknownBlocks, long tagValuesCut, long duplicateNodes, long duplicateWays) {

    /** A report where every way without a segment lacked known nodes, and no block was skipped. */
    public OsmLoadReport(long nodesSeen, long waysSeen, long waysKept, long waysCut, long waysWithoutNodes,
                         int roadNodes, int segments, long bytesRead) {
        this(nodesSeen, waysSeen, waysKept, waysCut, waysWithoutNodes, roadNodes, segments, bytesRead,
                waysWithoutNodes, 0);
    }

    /** A report where no tag value was cut and no id given twice. */
    public OsmLoadReport(long nodesSeen, long waysSeen, long waysKept, long waysCut, long waysWithoutNodes,
                         int roadNodes, int segments, long bytesRead, long waysWithoutSegment, long unknownBlocks) {
        this(nodesSeen, waysSeen, waysKept, waysCut, waysWithoutNodes, roadNodes, segments, bytesRead,
                waysWithoutSegment, unknownBlocks, 0, 0, 0);
    }

    /**
     * What the map line adds about ways without a segment for other reasons, skipped blocks, tag
     * values cut and ids given twice: empty when there are none, else {@code ", 1 more without a
     * segment (...); 2 blocks of unknown type skipped; 1 tag value cut to OSM's 255 characters; 1
     * duplicate node id (same coordinates, read once); 1 duplicate way id (the first copy kept)"}.
     */
    public String dropped() {
        StringBuilder sb = new StringBuilder();
        long other = waysWithoutSegment - waysWithoutNodes;
        if (other > 0) {
            sb.append(", ").append(other).append(" more without a segment (")
                    .append(other == 1 ? "its" : "their").append(" known nodes never consecutive)");
        }
        if (unknownBlocks > 0) {
            sb.append("; ").append(unknownBlocks).append(unknownBlocks == 1 ? " block" : " blocks")
                    .append(" of unknown type skipped");
        }
        if (tagValuesCut > 0) {
            sb.append("; ").append(tagValuesCut).append(tagValuesCut == 1 ? " tag value" : " tag values")
                    .append(" cut to OSM's ").append(TagValues.MAX_CHARS).append(" characters");
        }
        if (duplicateNodes > 0) {
            sb.append("; ").append(duplicateNodes).append(duplicateNodes == 1 ? " duplicate node id" : " duplicate node ids")
                    .append(" (same coordinates, read once)");
        }
        if (duplicateWays > 0) {
            sb.append("; ").append(duplicateWays).append(duplicateWays == 1 ? " duplicate way id" : " duplicate way ids")
                    .append(" (the first copy kept)");
        }
        return sb.toString();
    }
}
