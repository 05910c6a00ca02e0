package io.github.stpiwc.network;

import java.util.Arrays;

/**
 * The coordinates of every node of an extract, in primitive arrays (28 bytes a node: id, latitude,
 * longitude and the index of its graph vertex once the node is used by a segment), looked up by
 * OSM id: first at the slot the id would have if the ids ran without gaps, else with a binary
 * search. OSM files list nodes by ascending id; when one does not, the arrays are sorted once, on
 * the first look-up. A node id given twice is kept once when both copies have the same
 * coordinates (and counted, {@link #duplicates()}), and refused with a
 * {@link DuplicateNodeException} when they do not: as it is read when it follows its first copy,
 * else when the arrays are sorted.
 */
final class NodeCoordinates {

    private long[] ids = new long[1024];
    private double[] lat = new double[1024];
    private double[] lon = new double[1024];
    /** The vertex index of a slot plus one; 0 while the node is not a vertex. */
    private int[] vertexPlusOne = new int[1024];
    private int size;
    private boolean sorted = true;
    private long duplicates;

    /**
     * Adds a node.
     *
     * @throws DuplicateNodeException when the node before has the same id and other coordinates
     */
    void add(long id, double latDeg, double lonDeg) {
        if (size > 0 && id == ids[size - 1]) {
            check(id, lat[size - 1], lon[size - 1], latDeg, lonDeg);
            duplicates++;
            return;
        }
        if (size == ids.length) {
            int n = size * 2;
            ids = Arrays.copyOf(ids, n);
            lat = Arrays.copyOf(lat, n);
            lon = Arrays.copyOf(lon, n);
            vertexPlusOne = Arrays.copyOf(vertexPlusOne, n);
        }
        if (size > 0 && id < ids[size - 1]) {
            sorted = false;
        }
        ids[size] = id;
        lat[size] = latDeg;
        lon[size] = lonDeg;
        size++;
    }

    /**
     * Checks the nodes added since the last look-up for ids given twice, as a look-up would.
     *
     * @throws DuplicateNodeException when an id is given twice with other coordinates
     */
    void checkDuplicates() {
        if (!sorted) {
            sort();
        }
    }

    /** Node ids given more than once at the same coordinates, each extra copy counted, so far. */
    long duplicates() {
        return duplicates;
    }

    private static void check(long id, double lat1, double lon1, double lat2, double lon2) {
        if (lat1 != lat2 || lon1 != lon2) {
            throw new DuplicateNodeException(id, lat1, lon1, lat2, lon2);
        }
    }

    /**
     * The slot of a node id, or -1 when the node is unknown.
     *
     * @throws DuplicateNodeException when sorting the nodes finds an id given twice with other coordinates
     */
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
        return i < 0 ? -1 : i;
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
        // stable: of repeated ids, the one read first stays first
        Arrays.sort(order, (a, b) -> Long.compare(ids[a], ids[b]));
        long[] i2 = new long[ids.length];
        double[] la2 = new double[ids.length];
        double[] lo2 = new double[ids.length];
        int[] v2 = new int[ids.length];
        int n = 0;
        for (int k = 0; k < size; k++) {
            int from = order[k];
            if (n > 0 && ids[from] == i2[n - 1]) {
                // a repeated id: one copy kept (the vertex of either, as only one can be a vertex)
                check(ids[from], la2[n - 1], lo2[n - 1], lat[from], lon[from]);
                duplicates++;
                v2[n - 1] = Math.max(v2[n - 1], vertexPlusOne[from]);
                continue;
            }
            i2[n] = ids[from];
            la2[n] = lat[from];
            lo2[n] = lon[from];
            v2[n] = vertexPlusOne[from];
            n++;
        }
        size = n;
        ids = i2;
        lat = la2;
        lon = lo2;
        vertexPlusOne = v2;
        sorted = true;
    }
}
