package io.github.stpiwc.osm;

import io.github.stpiwc.network.RoadNetwork;

/**
 * A road network as read from an OSM file, with what reading it kept and dropped.
 *
 * @param network the road network
 * @param report  counts of what the reader kept and dropped, so that nothing is dropped silently
 */
public record LoadedNetwork(RoadNetwork network, OsmLoadReport report) {
}
