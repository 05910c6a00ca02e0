package io.github.stpiwc.osm;

/**
 * What reading an OSM file kept and dropped, so that nothing is dropped silently.
 *
 * @param nodesSeen        {@code <node>} elements read
 * @param waysSeen         {@code <way>} elements read
 * @param waysKept         ways kept by the road profile
 * @param waysCut          kept ways cut at one or more nodes missing from the extract
 * @param waysWithoutNodes kept ways that yield no segment (all or all but one node missing)
 * @param roadNodes        vertices of the road graph
 * @param segments         segments (edges) of the road graph
 * @param bytesRead        bytes of the file as stored (compressed size for .gz)
 */
public record OsmLoadReport(long nodesSeen, long waysSeen, long waysKept, long waysCut, long waysWithoutNodes,
                            int roadNodes, int segments, long bytesRead) {
}
