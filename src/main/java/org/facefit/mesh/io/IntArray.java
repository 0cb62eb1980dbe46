package org.facefit.mesh.io;

import java.util.Arrays;

/** A growable primitive {@code int} array: readers fill it without boxing. */
final class IntArray {
    private int[] a;
    private int size;

    IntArray(int capacity) {
        a = new int[Math.max(16, capacity)];
    }

    void add(int v) {
        if (size == a.length) grow();
        a[size++] = v;
    }

    private void grow() {
        if (a.length >= Integer.MAX_VALUE - 16) throw new OutOfMemoryError("array of " + a.length + " ints cannot grow");
        a = Arrays.copyOf(a, (int) Math.min(Integer.MAX_VALUE - 16L, a.length + (a.length >> 1) + 16L)); // 1.5x: lower peak than doubling
    }

    int size() { return size; }
    int get(int i) { return a[i]; }
    void clear() { size = 0; }

    /** The contents, trimmed (the backing array itself when it is exactly full). */
    int[] toArray() {
        return size == a.length ? a : Arrays.copyOf(a, size);
    }
}
