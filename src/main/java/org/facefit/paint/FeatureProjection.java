package org.facefit.paint;

import java.util.ArrayList;
import java.util.List;
import org.ejml.data.DMatrixRMaj;
import org.ejml.dense.row.factory.DecompositionFactory_DDRM;
import org.ejml.interfaces.decomposition.EigenDecomposition_F64;

/**
 * Principal-component projection of feature vectors for the approximate nearest-neighbour search (Hertzmann et al.
 * 2001, §3.3: the search runs on PCA-reduced vectors, the match is then judged on full ones). Built from the
 * example's features; the mean is removed and the {@code dims} strongest eigenvectors of their covariance kept.
 */
final class FeatureProjection {
    private final float[] mean;
    private final float[][] axes;

    private FeatureProjection(float[] mean, float[][] axes) {
        this.mean = mean;
        this.axes = axes;
    }

    /** The projection onto the {@code dims} principal axes of {@code points} (all of one length). */
    static FeatureProjection fit(List<float[]> points, int dims) {
        int n = points.get(0).length;
        int k = Math.min(dims, n);
        double[] mu = new double[n];
        for (float[] p : points) for (int i = 0; i < n; i++) mu[i] += p[i];
        for (int i = 0; i < n; i++) mu[i] /= points.size();
        DMatrixRMaj cov = new DMatrixRMaj(n, n);
        double[] c = cov.data;
        double[] d = new double[n];
        for (float[] p : points) {
            for (int i = 0; i < n; i++) d[i] = p[i] - mu[i];
            for (int i = 0; i < n; i++) {
                double di = d[i];
                int row = i * n;
                for (int j = i; j < n; j++) c[row + j] += di * d[j];
            }
        }
        for (int i = 0; i < n; i++) for (int j = 0; j < i; j++) c[i * n + j] = c[j * n + i];
        EigenDecomposition_F64<DMatrixRMaj> eig = DecompositionFactory_DDRM.eig(n, true, true);
        if (!eig.decompose(cov)) throw new IllegalStateException("feature covariance eigen-decomposition failed");
        List<Integer> order = new ArrayList<>();
        for (int i = 0; i < n; i++) order.add(i);
        order.sort((x, y) -> Double.compare(eig.getEigenvalue(y).real, eig.getEigenvalue(x).real));
        float[][] axes = new float[k][n];
        for (int a = 0; a < k; a++) {
            DMatrixRMaj v = eig.getEigenVector(order.get(a));
            for (int i = 0; i < n; i++) axes[a][i] = (float) v.data[i];
        }
        float[] mean = new float[n];
        for (int i = 0; i < n; i++) mean[i] = (float) mu[i];
        return new FeatureProjection(mean, axes);
    }

    int dims() {
        return axes.length;
    }

    /** Writes the projection of {@code v} into {@code out} (length {@link #dims()}). */
    void project(float[] v, float[] out) {
        for (int a = 0; a < axes.length; a++) {
            float[] ax = axes[a];
            float s = 0;
            for (int i = 0; i < v.length; i++) s += (v[i] - mean[i]) * ax[i];
            out[a] = s;
        }
    }
}
