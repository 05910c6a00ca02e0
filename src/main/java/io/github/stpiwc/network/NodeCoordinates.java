package io.github.stpiwc.network;

import java.util.Arrays;

/**
 * The coordinates of every node of an extract, in primitive arrays (28 bytes a node: id, latitude,
 * longitude and the index of its graph vertex once the node is used by a segment), looked up by
 * OSM id: first at the slot the id would have if the ids ran without gaps, else with a binary
 * search. OSM files list nodes by ascending id; when one does not, the arrays are sorted once, on
 * the first look-up.
 */
final class NodeCoordinates {

    private long[] ids = new long[1024];
    private double[] lat = new double[1024];
    private double[] lon = new double[1024];
    /** The vertex index of a slot plus one; 0 while the node is not a vertex. */
    private int[] vertexPlusOne = new int[1024];
    private int size;
    private boolean sorted = true;

    void add(long id, double latDeg, double lonDeg) {
        if (size == ids.length) {
            int n = size * 2;
            ids = Arrays.copyOf(ids, n);
            lat = Arrays.copyOf(lat, n);
            lon = Arrays.copyOf(lon, n);
            vertexPlusOne = Arrays.copyOf(vertexPlusOne, n);
        }
        if (size > 0 && id <= ids[size - 1]) {
            sorted = false;
        }
        ids[size] = id;
        lat[size] = latDeg;
        lon[size] = lonDeg;
        size++;
    }

    /** The slot of a node id, or -1 when the node is unknown. A repeated id keeps its last coordinates. */
    int slotOf(long id) {
        if (!sorted) {
            sort();
        }
        int i;
        // OSM ids are often dense: first try the slot the id would have if they were
        long guess = id - ids[0];
        if (guess >= 0 && guess < size && ids[(int) guess] == id) {
            i = (int) guess;
        } else {
            i = Arrays.binarySearch(ids, 0, size, id);
        }
        if (i < 0) {
            return -1;
        }
        while (i + 1 < size && ids[i + 1] == id) {
            i++;
        }
        return i;
    }

    double lat(int slot) {
        return lat[slot];
    }

    double lon(int slot) {
        return lon[slot];
    }

    /** The index of the graph vertex of a slot, or -1 when the node is not (yet) a vertex. */
    int vertex(int slot) {
        return vertexPlusOne[slot] - 1;
    }

    void setVertex(int slot, int vertexIndex) {
        vertexPlusOne[slot] = vertexIndex + 1;
    }

    private void sort() {
        Integer[] order = new Integer[size];
        for (int i = 0; i < size; i++) {
            order[i] = i;
        }
        // stable: of repeated ids, the one read last stays last
        Arrays.sort(order, (a, b) -> Long.compare(ids[a], ids[b]));
        long[] i2 = new long[ids.length];
        double[] la2 = new double[ids.length];
        double[] lo2 = new double[ids.length];
        int[] v2 = new int[ids.length];
        for (int k = 0; k < size; k++) {
            i2[k] = ids[order[k]];
            la2[k] = lat[order[k]];
            lo2[k] = lon[order[k]];
            v2[k] = vertexPlusOne[order[k]];
        }
        ids = i2;
        lat = la2;
        lon = lo2;
        vertexPlusOne = v2;
        sorted = true;
    }
}
