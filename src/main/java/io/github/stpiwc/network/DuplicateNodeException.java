package io.github.stpiwc.network;

/**
 * A node id given twice with other coordinates: which of the two is right cannot be told (a map
 * merged from extracts of different dates, a tool that renumbered one), and keeping either would
 * move every road through it, so the builder refuses the map. A node given twice at the same
 * coordinates is read once and counted ({@link RoadNetworkBuilder#duplicateNodes()}).
 */
public final class DuplicateNodeException extends IllegalArgumentException {

    private final long nodeId;
    private final double firstLat;
    private final double firstLon;
    private final double secondLat;
    private final double secondLon;

    /** The node's id, then its coordinates as given first and as given later [deg]. */
    public DuplicateNodeException(long nodeId, double firstLat, double firstLon, double secondLat, double secondLon) {
        super("node " + nodeId + " is given twice with other coordinates, at " + firstLat + ", " + firstLon
                + " and at " + secondLat + ", " + secondLon + " (lat, lon): the map is refused, as either may be "
                + "wrong (keep one copy of the node)");
        this.nodeId = nodeId;
        this.firstLat = firstLat;
        this.firstLon = firstLon;
        this.secondLat = secondLat;
        this.secondLon = secondLon;
    }

    public long nodeId() {
        return nodeId;
    }

    /** The latitude given first [deg]. */
    public double firstLat() {
        return firstLat;
    }

    /** The longitude given first [deg]. */
    public double firstLon() {
        return firstLon;
    }

    /** The latitude given later [deg]. */
    public double secondLat() {
        return secondLat;
    }

    /** The longitude given later [deg]. */
    public double secondLon() {
        return secondLon;
    }
}
