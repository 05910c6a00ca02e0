package io.github.stpiwc.network;

import java.util.Arrays;

/**
 * A set of longs in one open-addressing array (8 bytes an entry at most half full), without a
 * boxed {@code Long} per entry: the way ids of a map whose ways are not in id order.
 */
final class LongSet {

    private static final long EMPTY = Long.MIN_VALUE;

    private long[] table = new long[1 << 10];
    private int size;
    private boolean hasEmpty;

    /** Adds a value; whether it was not there. */
    boolean add(long v) {
        if (v == EMPTY) {
            boolean added = !hasEmpty;
            hasEmpty = true;
            return added;
        }
        if (2 * (size + 1) > table.length) {
            grow();
        }
        int mask = table.length - 1;
        for (int i = slot(v, mask); ; i = (i + 1) & mask) {
            if (table[i] == v) {
                return false;
            }
            if (table[i] == EMPTY) {
                table[i] = v;
                size++;
                return true;
            }
        }
    }

    private static int slot(long v, int mask) {
        long h = v * 0x9E3779B97F4A7C15L;
        return (int) (h ^ (h >>> 32)) & mask;
    }

    private void grow() {
        long[] old = table;
        table = new long[2 * old.length];
        Arrays.fill(table, EMPTY);
        int mask = table.length - 1;
        for (long v : old) {
            if (v != EMPTY) {
                int i = slot(v, mask);
                while (table[i] != EMPTY) {
                    i = (i + 1) & mask;
                }
                table[i] = v;
            }
        }
    }

    LongSet() {
        Arrays.fill(table, EMPTY);
    }
}
