package org.facefit.mesh;

/**
 * An open-addressing map from {@code long} keys to non-negative {@code int} values, with no boxing:
 * the UV-pair index of {@link Subdivision} must handle millions of keys in well under a second,
 * which {@code HashMap<Long, Integer>} does not.
 * Linear probing; the table is a power of two at most half full.
 */
final class LongIntHashMap {
    /** Returned by {@link #get(long)} for a missing key. */
    static final int MISSING = -1;

    private long[] keys;
    private int[] values;
    private boolean[] used;
    private int size;
    private int mask;

    LongIntHashMap(int expected) {
        int cap = Integer.highestOneBit(Math.max(4, expected) * 2 - 1) << 1;
        keys = new long[cap];
        values = new int[cap];
        used = new boolean[cap];
        mask = cap - 1;
    }

    private static int mix(long key) {
        long h = key * 0x9E3779B97F4A7C15L;
        return (int) (h ^ (h >>> 29) ^ (h >>> 47));
    }

    int get(long key) {
        int i = mix(key) & mask;
        while (used[i]) {
            if (keys[i] == key) return values[i];
            i = (i + 1) & mask;
        }
        return MISSING;
    }

    /** Returns the value stored for {@code key}, or stores {@code value} and returns {@link #MISSING}. */
    int putIfAbsent(long key, int value) {
        int i = mix(key) & mask;
        while (used[i]) {
            if (keys[i] == key) return values[i];
            i = (i + 1) & mask;
        }
        used[i] = true;
        keys[i] = key;
        values[i] = value;
        if (++size * 2 > keys.length) grow();
        return MISSING;
    }

    int size() {
        return size;
    }

    private void grow() {
        long[] k = keys;
        int[] v = values;
        boolean[] u = used;
        keys = new long[k.length * 2];
        values = new int[k.length * 2];
        used = new boolean[k.length * 2];
        mask = keys.length - 1;
        for (int i = 0; i < k.length; i++) {
            if (!u[i]) continue;
            int j = mix(k[i]) & mask;
            while (used[j]) j = (j + 1) & mask;
            used[j] = true;
            keys[j] = k[i];
            values[j] = v[i];
        }
    }
}
