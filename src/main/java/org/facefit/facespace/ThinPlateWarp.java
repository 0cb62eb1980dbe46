package org.facefit.facespace;

import org.ejml.data.DMatrixRMaj;
import org.ejml.dense.row.factory.LinearSolverFactory_DDRM;
import org.ejml.interfaces.linsol.LinearSolverDense;

/**
 * A regularised thin-plate radial basis function warp of 3D space (the paper's §2 aligns every face
 * with RBFs): f(x) = Σ_i w_i·φ(|x − c_i|) + A·x + b with the 3D biharmonic kernel φ(r) = r, centres c_i
 * (the reference landmarks) and f(c_i) ≈ y_i (the scan landmarks). The weights solve
 * <pre>  [K + λI  P] [w]   [y]
 *   [Pᵀ      0] [a] = [0],   K_ij = φ(|c_i − c_j|), P_i = (1, c_i)</pre>
 * λ = 0 interpolates; λ > 0 trades exactness for smoothness (units of φ: mesh units).
 * Calling order: construct (solves once), then {@link #apply} any number of points.
 */
public final class ThinPlateWarp {
    private final double[] centres;
    private final double[][] weights;
    private final double[][] affine;

    /**
     * @param centres #C by 3 source points (at least 4, not coplanar)
     * @param targets #C by 3 target points
     * @param lambda  regularisation λ ≥ 0
     */
    public ThinPlateWarp(double[] centres, double[] targets, double lambda) {
        int n = centres.length / 3;
        if (n < 4 || centres.length != targets.length) throw new IllegalArgumentException("need at least 4 matching centre/target pairs");
        if (!(lambda >= 0)) throw new IllegalArgumentException("lambda must be >= 0");
        this.centres = centres.clone();
        int m = n + 4;
        DMatrixRMaj a = new DMatrixRMaj(m, m), rhs = new DMatrixRMaj(m, 3), sol = new DMatrixRMaj(m, 3);
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < n; j++) a.set(i, j, dist(centres, i, centres, j) + (i == j ? lambda : 0));
            a.set(i, n, 1);
            a.set(n, i, 1);
            for (int k = 0; k < 3; k++) {
                a.set(i, n + 1 + k, centres[3 * i + k]);
                a.set(n + 1 + k, i, centres[3 * i + k]);
                rhs.set(i, k, targets[3 * i + k]);
            }
        }
        LinearSolverDense<DMatrixRMaj> solver = LinearSolverFactory_DDRM.lu(m);
        if (!solver.setA(a)) throw new IllegalArgumentException("the landmarks do not determine a warp (coplanar or repeated)");
        solver.solve(rhs, sol);
        weights = new double[n][3];
        affine = new double[4][3];
        for (int k = 0; k < 3; k++) {
            for (int i = 0; i < n; i++) weights[i][k] = sol.get(i, k);
            for (int r = 0; r < 4; r++) affine[r][k] = sol.get(n + r, k);
            if (!Double.isFinite(affine[0][k])) {
                throw new IllegalArgumentException("the landmarks do not determine a warp (coplanar or repeated)");
            }
        }
    }

    /** f(p) for point p[o..o+2], into out[q..q+2]. */
    public void apply(double[] p, int o, double[] out, int q) {
        double x = p[o], y = p[o + 1], z = p[o + 2];
        double fx = affine[0][0] + affine[1][0] * x + affine[2][0] * y + affine[3][0] * z;
        double fy = affine[0][1] + affine[1][1] * x + affine[2][1] * y + affine[3][1] * z;
        double fz = affine[0][2] + affine[1][2] * x + affine[2][2] * y + affine[3][2] * z;
        for (int i = 0; i < weights.length; i++) {
            double dx = x - centres[3 * i], dy = y - centres[3 * i + 1], dz = z - centres[3 * i + 2];
            double r = Math.sqrt(dx * dx + dy * dy + dz * dz);
            fx += weights[i][0] * r;
            fy += weights[i][1] * r;
            fz += weights[i][2] * r;
        }
        out[q] = fx;
        out[q + 1] = fy;
        out[q + 2] = fz;
    }

    private static double dist(double[] a, int i, double[] b, int j) {
        double dx = a[3 * i] - b[3 * j], dy = a[3 * i + 1] - b[3 * j + 1], dz = a[3 * i + 2] - b[3 * j + 2];
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }
}
