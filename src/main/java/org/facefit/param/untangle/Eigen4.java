package org.facefit.param.untangle;

/**
 * Eigen-decomposition of a symmetric 4 by 4 matrix by cyclic Jacobi rotations (Golub &amp; Van Loan,
 * "Matrix Computations", §8.5), for the per-triangle Hessian projection of {@link ProjectedNewton}.
 */
final class Eigen4 {
    /** Sweeps at most (Jacobi converges quadratically; 4 by 4 needs about five). */
    static final int MAX_SWEEPS = 12;
    /** Off-diagonal mass, relative to the whole, at which the iteration stops. */
    static final double TOL = 1e-15;

    private Eigen4() {}

    /**
     * @param m    row-major 4 by 4 symmetric (read only)
     * @param vals the 4 eigenvalues (out)
     * @param vecs row-major 4 by 4 (out): column k is the eigenvector of {@code vals[k]}
     */
    static void symmetric(double[] m, double[] vals, double[] vecs) {
        double[] a = m.clone();
        for (int i = 0; i < 16; i++) vecs[i] = i % 5 == 0 ? 1 : 0;
        double total = 0;
        for (double v : a) total += v * v;
        for (int sweep = 0; sweep < MAX_SWEEPS; sweep++) {
            double off = 0;
            for (int p = 0; p < 4; p++) for (int q = p + 1; q < 4; q++) off += a[4 * p + q] * a[4 * p + q];
            if (off <= TOL * TOL * total) break;
            for (int p = 0; p < 4; p++) for (int q = p + 1; q < 4; q++) {
                double apq = a[4 * p + q];
                if (apq == 0) continue;
                double theta = (a[4 * q + q] - a[4 * p + p]) / (2 * apq);
                double t = Math.signum(theta) / (Math.abs(theta) + Math.sqrt(theta * theta + 1));
                if (theta == 0) t = 1;
                double c = 1 / Math.sqrt(t * t + 1), s = t * c;
                for (int k = 0; k < 4; k++) { // A ← A·G
                    double akp = a[4 * k + p], akq = a[4 * k + q];
                    a[4 * k + p] = c * akp - s * akq;
                    a[4 * k + q] = s * akp + c * akq;
                }
                for (int k = 0; k < 4; k++) { // A ← Gᵀ·A
                    double apk = a[4 * p + k], aqk = a[4 * q + k];
                    a[4 * p + k] = c * apk - s * aqk;
                    a[4 * q + k] = s * apk + c * aqk;
                }
                for (int k = 0; k < 4; k++) { // V ← V·G
                    double vkp = vecs[4 * k + p], vkq = vecs[4 * k + q];
                    vecs[4 * k + p] = c * vkp - s * vkq;
                    vecs[4 * k + q] = s * vkp + c * vkq;
                }
            }
        }
        for (int k = 0; k < 4; k++) vals[k] = a[5 * k];
    }
}
