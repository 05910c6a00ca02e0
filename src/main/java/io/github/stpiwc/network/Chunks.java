package io.github.stpiwc.network;

import java.util.Arrays;
import java.util.List;

/**
 * A list that grows by chunks and never copies its entries while it grows (an {@code ArrayList}
 * of a region's millions of segments copies them about three times over), then gives them as one
 * array of the exact size.
 */
final class Chunks<T> {

    private static final int SHIFT = 14;
    private static final int CHUNK = 1 << SHIFT;
    private static final int MASK = CHUNK - 1;

    private Object[][] chunks = new Object[8][];
    private int size;

    void add(T item) {
        int c = size >>> SHIFT;
        if (c == chunks.length) {
            chunks = Arrays.copyOf(chunks, 2 * c);
        }
        if (chunks[c] == null) {
            chunks[c] = new Object[CHUNK];
        }
        chunks[c][size & MASK] = item;
        size++;
    }

    @SuppressWarnings("unchecked")
    T get(int index) {
        return (T) chunks[index >>> SHIFT][index & MASK];
    }

    int size() {
        return size;
    }

    /** The entries in order, in an array of exactly their number; this list then only tells its size. */
    List<T> drain(T[] empty) {
        T[] out = Arrays.copyOf(empty, size);
        for (int c = 0, at = 0; at < size; c++, at += CHUNK) {
            System.arraycopy(chunks[c], 0, out, at, Math.min(CHUNK, size - at));
            chunks[c] = null;
        }
        return Arrays.asList(out);
    }
}
