package org.facefit.paint;

import org.ddogleg.nn.alg.KdTreeDistance;

/** Squared Euclidean distance between float feature vectors, for DDogleg's kd-trees. */
final class FeatureDistance implements KdTreeDistance<float[]> {
    private final int length;

    FeatureDistance(int length) {
        this.length = length;
    }

    @Override
    public double distance(float[] a, float[] b) {
        return squared(a, b);
    }

    static double squared(float[] a, float[] b) {
        return squared(a, b, a.length);
    }

    /** The squared distance over the first {@code n} entries. */
    static double squared(float[] a, float[] b, int n) {
        double sum = 0;
        for (int i = 0; i < n; i++) {
            double d = a[i] - b[i];
            sum += d * d;
        }
        return sum;
    }

    @Override
    public double valueAt(float[] point, int index) {
        return point[index];
    }

    @Override
    public int length() {
        return length;
    }
}
