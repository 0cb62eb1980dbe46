package org.facefit.linalg;

import java.util.Arrays;
import org.ejml.data.DMatrixSparseCSC;

/**
 * Products and residuals of a square CSC matrix with two vectors at once — the u and v columns of
 * a flattening, which share one matrix — in one pass over the matrix. Every sum runs in column
 * order, so the results are the same to the last bit wherever they are used.
 */
public final class TwoColumns {
    private TwoColumns() {
    }

    /** {@code y1 = A x1, y2 = A x2} (length n = A's columns; y may not alias x). */
    public static void multiply(DMatrixSparseCSC a, double[] x1, double[] x2, double[] y1, double[] y2) {
        int n = a.numCols;
        Arrays.fill(y1, 0, n, 0);
        Arrays.fill(y2, 0, n, 0);
        for (int c = 0; c < n; c++) {
            double p = x1[c], q = x2[c];
            for (int k = a.col_idx[c]; k < a.col_idx[c + 1]; k++) {
                int r = a.nz_rows[k];
                double val = a.nz_values[k];
                y1[r] += val * p;
                y2[r] += val * q;
            }
        }
    }

    /**
     * {@code ru = bu − A xu, rv = bv − A xv}, and the combined relative residual
     * {@link #relativeResidual}.
     */
    public static double residual(DMatrixSparseCSC a, double[] bu, double[] bv, double[] xu, double[] xv, double[] ru, double[] rv) {
        int n = a.numCols;
        System.arraycopy(bu, 0, ru, 0, n);
        System.arraycopy(bv, 0, rv, 0, n);
        for (int c = 0; c < n; c++) {
            double xc = xu[c], yc = xv[c];
            for (int k = a.col_idx[c]; k < a.col_idx[c + 1]; k++) {
                int r = a.nz_rows[k];
                double val = a.nz_values[k];
                ru[r] -= val * xc;
                rv[r] -= val * yc;
            }
        }
        return relativeResidual(bu, bv, ru, rv, n);
    }

    /** {@code sqrt((|ru|² + |rv|²) / (|bu|² + |bv|²))} over the first n entries, or the plain norm when b = 0. */
    public static double relativeResidual(double[] bu, double[] bv, double[] ru, double[] rv, int n) {
        double num = 0, den = 0;
        for (int r = 0; r < n; r++) {
            num += ru[r] * ru[r] + rv[r] * rv[r];
            den += bu[r] * bu[r] + bv[r] * bv[r];
        }
        return den == 0 ? Math.sqrt(num) : Math.sqrt(num / den);
    }

    /** The dot product of the first n entries. */
    public static double dot(double[] a, double[] b, int n) {
        double s = 0;
        for (int i = 0; i < n; i++) s += a[i] * b[i];
        return s;
    }
}
