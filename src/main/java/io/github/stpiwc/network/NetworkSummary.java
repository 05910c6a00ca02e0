package io.github.stpiwc.network;

import java.util.Collections;
import java.util.List;
import java.util.Set;
import java.util.SortedMap;
import java.util.TreeMap;
import org.jgrapht.alg.connectivity.ConnectivityInspector;
import org.locationtech.jts.geom.Envelope;

/**
 * What a user needs to trust a map before matching on it: its segments by highway class, its
 * oneways, its bounding box, and how it falls apart into connected components (JGraphT's
 * {@link ConnectivityInspector} over {@link RoadNetwork#graph()}, which this builds): a match can
 * only follow roads of one component, so a map cut into many pieces, or with a largest piece far
 * smaller than the map, is cut wrongly or filtered too hard.
 *
 * @param profile           the road profile the network was read with
 * @param segments          every segment
 * @param nodes             every vertex
 * @param byHighway         per highway class, its segments and its oneway segments, by class name
 * @param onewaySegments    segments driven one way only
 * @param extent            the bounding box, x longitude and y latitude [deg]; empty without segments
 * @param components        connected components, isolated vertices none (every vertex has a segment)
 * @param largestSegments   segments of the largest component (by segments; 0 without segments)
 * @param largestNodes      vertices of that component
 * @param islands           components other than the largest with fewer than {@link #ISLAND_SEGMENTS} segments
 * @param islandSegments    the segments of those islands
 */
public record NetworkSummary(String profile, int segments, int nodes, SortedMap<String, HighwayCount> byHighway,
                             int onewaySegments, Envelope extent, int components, int largestSegments,
                             int largestNodes, int islands, int islandSegments) {

    /** A component of fewer segments than this, other than the largest, is an island. */
    public static final int ISLAND_SEGMENTS = 50;

    /**
     * @param segments the class's segments
     * @param oneway   of them, those driven one way only
     */
    public record HighwayCount(int segments, int oneway) {
    }

    public NetworkSummary {
        byHighway = Collections.unmodifiableSortedMap(new TreeMap<>(byHighway));
        extent = new Envelope(extent);
    }

    /** Summarises a network; builds its JGraphT graph, if not yet built, to find the components. */
    public static NetworkSummary of(RoadNetwork network) {
        List<RoadEdge> edges = network.edges();
        TreeMap<String, int[]> classes = new TreeMap<>();
        int oneway = 0;
        for (RoadEdge e : edges) {
            int[] c = classes.computeIfAbsent(e.highway(), h -> new int[2]);
            c[0]++;
            if (e.isOneway()) {
                c[1]++;
                oneway++;
            }
        }
        SortedMap<String, HighwayCount> byHighway = new TreeMap<>();
        classes.forEach((h, c) -> byHighway.put(h, new HighwayCount(c[0], c[1])));

        List<Set<RoadNode>> sets = new ConnectivityInspector<>(network.graph()).connectedSets();
        int[] componentOf = new int[network.nodes().size()];
        for (int c = 0; c < sets.size(); c++) {
            for (RoadNode n : sets.get(c)) {
                componentOf[n.index()] = c;
            }
        }
        int[] segmentsOf = new int[sets.size()];
        for (RoadEdge e : edges) {
            segmentsOf[componentOf[e.first().index()]]++;
        }
        int largest = -1;
        for (int c = 0; c < sets.size(); c++) {
            if (largest < 0 || segmentsOf[c] > segmentsOf[largest]) {
                largest = c;
            }
        }
        int islands = 0;
        int islandSegments = 0;
        for (int c = 0; c < sets.size(); c++) {
            if (c != largest && segmentsOf[c] < ISLAND_SEGMENTS) {
                islands++;
                islandSegments += segmentsOf[c];
            }
        }
        return new NetworkSummary(network.profile(), edges.size(), network.nodes().size(), byHighway, oneway,
                network.extent(), sets.size(), largest < 0 ? 0 : segmentsOf[largest],
                largest < 0 ? 0 : sets.get(largest).size(), islands, islandSegments);
    }
}
