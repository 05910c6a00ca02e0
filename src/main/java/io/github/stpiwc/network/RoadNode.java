package io.github.stpiwc.network;

/**
 * A vertex of the road graph: an OSM node used by a kept way (spec section 2).
 *
 * @param index  dense index of the node in its {@link RoadNetwork}, from 0
 * @param osmId  the OSM node id
 * @param latDeg latitude [deg]
 * @param lonDeg longitude [deg]
 */
public record RoadNode(int index, long osmId, double latDeg, double lonDeg) {

    /** By OSM id alone: the graph hashes vertices on every insertion, and equal nodes share it. */
    @Override
    public int hashCode() {
        return Long.hashCode(osmId);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof RoadNode n && n.osmId == osmId && n.index == index && n.latDeg == latDeg
                && n.lonDeg == lonDeg;
    }
}
