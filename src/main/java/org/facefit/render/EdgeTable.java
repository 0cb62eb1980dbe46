package org.facefit.render;

import java.util.Arrays;

/**
 * An open-addressing table from an undirected edge (two vertex ids) to an int, on primitive arrays:
 * the edge maps of a million-triangle mesh (three million edges) fit in about 50 MB and fill in well
 * under a second, where boxed {@code HashMap<Long, Integer>} entries took minutes of collection.
 */
final class EdgeTable {
    private static final long EMPTY = -1L;
    private final long[] keys;
    private final int[] values;
    private final int mask;

    /** A table for up to {@code capacity} edges. */
    EdgeTable(int capacity) {
        int n = Integer.highestOneBit(Math.max(4, capacity) * 2 - 1) << 1;
        keys = new long[n];
        values = new int[n];
        mask = n - 1;
        Arrays.fill(keys, EMPTY);
    }

    static long key(int a, int b) {
        int lo = Math.min(a, b), hi = Math.max(a, b);
        return ((long) lo << 32) | (hi & 0xFFFFFFFFL);
    }

    /** The slot of {@code key}: where it is, or the empty slot where it would go. */
    private int slot(long key) {
        int i = (int) mix(key) & mask;
        while (keys[i] != EMPTY && keys[i] != key) i = (i + 1) & mask;
        return i;
    }

    private static long mix(long k) {
        k ^= k >>> 33;
        k *= 0xff51afd7ed558ccdL;
        k ^= k >>> 33;
        return k;
    }

    /** The value of the edge, or {@code absent}. */
    int get(long key, int absent) {
        int i = slot(key);
        return keys[i] == EMPTY ? absent : values[i];
    }

    void put(long key, int value) {
        int i = slot(key);
        keys[i] = key;
        values[i] = value;
    }

    /** Adds {@code delta} to the edge's value (0 when new). */
    void add(long key, int delta) {
        int i = slot(key);
        if (keys[i] == EMPTY) {
            keys[i] = key;
            values[i] = 0;
        }
        values[i] += delta;
    }

    /** Calls {@code visitor} for every edge with its value. */
    void forEach(Visitor visitor) {
        for (int i = 0; i < keys.length; i++) if (keys[i] != EMPTY) visitor.visit((int) (keys[i] >>> 32), (int) keys[i], values[i]);
    }

    @FunctionalInterface
    interface Visitor {
        void visit(int a, int b, int value);
    }
}
