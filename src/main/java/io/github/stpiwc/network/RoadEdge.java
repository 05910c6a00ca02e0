package io.github.stpiwc.network;

/**
 * A road segment: the edge between two consecutive nodes of a kept OSM way (spec section 2).
 * Equality is identity, as JGraphT needs for the parallel edges of a {@code Multigraph}. The tags
 * of its way are shared with every segment of the same tags, so that a segment costs 40 bytes of
 * heap: a region's millions of segments are all in memory. It is no JGraphT {@code DefaultEdge}
 * (8 bytes more a segment); the graph, built only when asked for ({@link RoadNetwork#graph()}),
 * keeps the ends itself.
 */
public final class RoadEdge {

    private final int index;
    private final long wayId;
    private final int segmentIndex;
    private final RoadNode first;
    private final RoadNode second;
    private final WayTags way;

    /**
     * @param index        dense index of the segment in its network, from 0
     * @param wayId        the OSM way id
     * @param segmentIndex position of the segment in the way: it joins way nodes i and i+1
     * @param first        the node the way lists first
     * @param second       the node the way lists second
     * @param highway      the way's {@code highway} value
     * @param name         the way's {@code name}, or an empty string
     * @param oneway       which directions may be driven
     */
    public RoadEdge(int index, long wayId, int segmentIndex, RoadNode first, RoadNode second,
                    String highway, String name, Oneway oneway) {
        this(index, wayId, segmentIndex, first, second, new WayTags(highway, name, oneway));
    }

    /** A segment whose tags other segments share. */
    RoadEdge(int index, long wayId, int segmentIndex, RoadNode first, RoadNode second, WayTags way) {
        this.index = index;
        this.wayId = wayId;
        this.segmentIndex = segmentIndex;
        this.first = first;
        this.second = second;
        this.way = way;
    }

    public int index() {
        return index;
    }

    public long wayId() {
        return wayId;
    }

    public int segmentIndex() {
        return segmentIndex;
    }

    /** The node the way lists first. */
    public RoadNode first() {
        return first;
    }

    /** The node the way lists second. */
    public RoadNode second() {
        return second;
    }

    public String highway() {
        return way.highway();
    }

    public String name() {
        return way.name();
    }

    public Oneway oneway() {
        return way.oneway();
    }

    /** Whether only one direction may be driven. */
    public boolean isOneway() {
        return way.oneway() != Oneway.NO;
    }

    /** The node a oneway road is entered at; way order for a two-way road. */
    public RoadNode drivingSource() {
        return way.oneway() == Oneway.BACKWARD ? second : first;
    }

    /** The node a oneway road is left at; way order for a two-way road. */
    public RoadNode drivingTarget() {
        return way.oneway() == Oneway.BACKWARD ? first : second;
    }

    /** Deterministic order for ties (spec section 8): lower (way id, segment index) first. */
    public int compareTieOrder(RoadEdge other) {
        int c = Long.compare(wayId, other.wayId);
        return c != 0 ? c : Integer.compare(segmentIndex, other.segmentIndex);
    }

    @Override
    public String toString() {
        return "way " + wayId + " segment " + segmentIndex + " (" + first.osmId() + "-" + second.osmId() + ")";
    }
}
