package org.facefit.mesh.io;

import java.util.Arrays;

/** A growable primitive {@code double} array: readers fill it without boxing. */
final class DoubleArray {
    private double[] a;
    private int size;

    DoubleArray(int capacity) {
        a = new double[Math.max(16, capacity)];
    }

    void add(double d) {
        if (size == a.length) grow();
        a[size++] = d;
    }

    private void grow() {
        if (a.length >= Integer.MAX_VALUE - 16) throw new OutOfMemoryError("array of " + a.length + " doubles cannot grow");
        a = Arrays.copyOf(a, (int) Math.min(Integer.MAX_VALUE - 16L, a.length + (a.length >> 1) + 16L)); // 1.5x: lower peak than doubling
    }

    int size() { return size; }
    /** The backing array (valid in {@code [0, size)}); changes when the array grows. */
    double[] raw() { return a; }
    double get(int i) { return a[i]; }

    /** The contents, trimmed (the backing array itself when it is exactly full). */
    double[] toArray() {
        return size == a.length ? a : Arrays.copyOf(a, size);
    }
}
