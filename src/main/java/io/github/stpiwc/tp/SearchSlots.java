package io.github.stpiwc.tp;

import io.github.stpiwc.network.RoutingGraph;
import java.lang.ref.WeakReference;
import java.util.Arrays;

/**
 * The nodes (or arcs) one search has reached, each given a slot, and per slot the distance reached
 * at and two links (the arc came by, the slot before); emptied in constant time by a new search
 * number. Two layouts: on a network of at most {@link #DENSE_KEYS} keys, the slot of a key is the key
 * itself, in arrays the size of the network (24 bytes a key, read without hashing); on a larger one,
 * an open-addressing table from key to slot, 0, 1, 2 ... in the order reached, whose arrays grow with
 * the most a search has reached. Either way one set per thread and network ({@link #ofThread}), which
 * every router on that thread uses in turn, so that a matcher holds no search buffer of its own.
 */
final class SearchSlots {

    /** Networks up to this many nodes (arcs, for the edge-based search) get the dense layout: 96 MB a thread at most. */
    static final int DENSE_KEYS = 1 << 22;

    /** The slots of this thread, for the network searched last. */
    private static final ThreadLocal<ThreadSlots> THREAD = new ThreadLocal<>();

    private record ThreadSlots(WeakReference<RoutingGraph> graph, SearchSlots slots, int keys) {
    }

    /**
     * This thread's slots for a graph: for its arcs for the edge-based search (turns restricted or
     * priced), else for its nodes; the same set for both where it holds keys enough.
     */
    static SearchSlots ofThread(RoutingGraph graph, boolean edgeBased) {
        ThreadSlots t = THREAD.get();
        int keys = edgeBased ? graph.arcs() : graph.nodes();
        boolean same = t != null && t.graph().get() == graph;
        if (!same || t.keys() < keys) {
            int n = same ? Math.max(keys, t.keys()) : keys;
            t = new ThreadSlots(new WeakReference<>(graph), new SearchSlots(n), n);
            THREAD.set(t);
        }
        return t.slots();
    }

    /** Whether the slot of a key is the key (the dense layout). */
    private final boolean dense;
    /** Dense: per key, the search that reached it. */
    private final int[] keyStamp;
    private int[] tableKey = new int[128];
    private int[] tableSlot = new int[128];
    private int[] tableStamp = new int[128];
    private int mask = 127;
    private int search = 1;
    private int size;

    /** Per slot: its key, distance [m], the arc it was reached by, the slot before (-1: none). */
    int[] key = new int[64];
    double[] dist = new double[64];
    int[] arc = new int[64];
    int[] before = new int[64];

    /** Slots for the keys 0 .. keys - 1 of a network: dense up to {@link #DENSE_KEYS}, hashed above. */
    SearchSlots(int keys) {
        dense = keys <= DENSE_KEYS;
        if (dense) {
            int n = Math.max(1, keys);
            keyStamp = new int[n];
            key = new int[n];
            for (int i = 0; i < n; i++) {
                key[i] = i;
            }
            dist = new double[n];
            arc = new int[n];
            before = new int[n];
        } else {
            keyStamp = null;
        }
    }

    /** Hashed slots, whatever the network's size. */
    SearchSlots() {
        dense = false;
        keyStamp = null;
    }

    /** Forgets every key: a new search starts. */
    void clear() {
        size = 0;
        if (++search == Integer.MAX_VALUE) {
            Arrays.fill(dense ? keyStamp : tableStamp, 0);
            search = 1;
        }
    }

    /** The slot of a key; -1 when this search has not reached it. */
    int slotOf(int k) {
        if (dense) {
            return keyStamp[k] == search ? k : -1;
        }
        for (int i = mix(k) & mask; tableStamp[i] == search; i = (i + 1) & mask) {
            if (tableKey[i] == k) {
                return tableSlot[i];
            }
        }
        return -1;
    }

    /**
     * Where a key is in the table: its position (then {@link #slotAt} gives its slot), or, when
     * this search has not reached it, {@code ~position} of the free place for it ({@link #add}).
     */
    int find(int k) {
        if (dense) {
            return keyStamp[k] == search ? k : ~k;
        }
        int i = mix(k) & mask;
        for (; tableStamp[i] == search; i = (i + 1) & mask) {
            if (tableKey[i] == k) {
                return i;
            }
        }
        return ~i;
    }

    /** The slot at a position {@link #find} gave. */
    int slotAt(int position) {
        return dense ? position : tableSlot[position];
    }

    /** The slot of a key, a new one (its fields unset) when this search has not reached it. */
    int slotFor(int k) {
        int i = find(k);
        return i >= 0 ? slotAt(i) : add(k, ~i);
    }

    /** Gives a key not reached yet a new slot (its fields unset), at the free place {@code ~find(k)}. */
    int add(int k, int free) {
        if (dense) {
            keyStamp[k] = search;
            size++;
            return k;
        }
        int s = size++;
        if (s == key.length) {
            int n = 2 * s;
            key = Arrays.copyOf(key, n);
            dist = Arrays.copyOf(dist, n);
            arc = Arrays.copyOf(arc, n);
            before = Arrays.copyOf(before, n);
        }
        key[s] = k;
        if (2 * size > mask) {
            grow();
        } else {
            tableStamp[free] = search;
            tableKey[free] = k;
            tableSlot[free] = s;
        }
        return s;
    }

    /** Doubles the table and puts back every slot of this search (the last one included). */
    private void grow() {
        int cap = 2 * (mask + 1);
        tableKey = new int[cap];
        tableSlot = new int[cap];
        tableStamp = new int[cap];
        mask = cap - 1;
        search = 1;
        for (int s = 0; s < size; s++) {
            int i = mix(key[s]) & mask;
            while (tableStamp[i] == search) {
                i = (i + 1) & mask;
            }
            tableStamp[i] = search;
            tableKey[i] = key[s];
            tableSlot[i] = s;
        }
    }

    private static int mix(int k) {
        int h = k * 0x9E3779B9;
        return h ^ (h >>> 16);
    }
}
