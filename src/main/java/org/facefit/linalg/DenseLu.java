package org.facefit.linalg;

/**
 * LU with partial pivoting of a small dense matrix, {@code P A = L U} (Golub and Van Loan,
 * "Matrix Computations", 4th ed., Algorithm 3.4.1): the coarsest level of {@link SmoothedAggregation}.
 * Immutable after construction; {@link #solve} needs no workspace, so threads may share it.
 */
final class DenseLu {
    private final int n;
    private final double[] lu;
    private final int[] piv;

    /** Factors the n by n matrix given row-major. */
    DenseLu(double[] a, int n) {
        this.n = n;
        this.lu = a.clone();
        this.piv = new int[n];
        for (int k = 0; k < n; k++) {
            int p = k;
            double best = Math.abs(lu[k * n + k]);
            for (int i = k + 1; i < n; i++) {
                double v = Math.abs(lu[i * n + k]);
                if (v > best) { best = v; p = i; }
            }
            if (!(best > 0)) throw new IllegalStateException("coarsest multigrid level is singular at column " + k);
            piv[k] = p;
            if (p != k) {
                for (int j = 0; j < n; j++) {
                    double t = lu[k * n + j];
                    lu[k * n + j] = lu[p * n + j];
                    lu[p * n + j] = t;
                }
            }
            double d = lu[k * n + k];
            for (int i = k + 1; i < n; i++) {
                double l = lu[i * n + k] / d;
                lu[i * n + k] = l;
                if (l == 0) continue;
                for (int j = k + 1; j < n; j++) lu[i * n + j] -= l * lu[k * n + j];
            }
        }
    }

    /** The dense copy of a CSR matrix, factored. */
    static DenseLu of(CsrMatrix a) {
        int n = a.rows;
        double[] d = new double[n * n];
        for (int i = 0; i < n; i++) for (int q = a.start[i]; q < a.start[i + 1]; q++) d[i * n + a.col[q]] += a.val[q];
        return new DenseLu(d, n);
    }

    /** Solves {@code A x = b} in place (b becomes x). */
    void solve(double[] b) {
        for (int k = 0; k < n; k++) {
            int p = piv[k];
            if (p != k) { double t = b[k]; b[k] = b[p]; b[p] = t; }
        }
        for (int i = 1; i < n; i++) {
            double s = b[i];
            for (int j = 0; j < i; j++) s -= lu[i * n + j] * b[j];
            b[i] = s;
        }
        for (int i = n - 1; i >= 0; i--) {
            double s = b[i];
            for (int j = i + 1; j < n; j++) s -= lu[i * n + j] * b[j];
            b[i] = s / lu[i * n + i];
        }
    }
}
