package org.facefit.param;

import static org.facefit.linalg.TwoColumns.dot;

import org.ejml.data.DMatrixSparseCSC;
import org.facefit.linalg.TwoColumns;

/**
 * The last few solutions of the drag window ({@link LocalReflattener}) and the start they give the
 * next solve: x = x₁ + Σ c_i (x_i − x_{i+1}) (x₁ the last solution, the current values), the c_i
 * minimising the residual of the new system, per coordinate — a projection onto the recent
 * solutions (as Fischer 1998, "Projection techniques for iterative solution of Ax = b with successive
 * right-hand sides", for a matrix that changes slowly): a drag's smooth path gets its linear
 * extrapolation, a drag back and forth the solution of the nearby earlier frame. Costs one product
 * with A per difference (no LU solve).
 */
final class SolutionHistory {
    /** Solutions kept (the sweep of DragStepBenchmark: 0.5 iterations per step with 3, 0.2 with 4). */
    private static final int HISTORY = 4;

    private double[][] histU, histV;
    private int histCount;
    private double[][] projU, projV;

    /** Forgets every solution (a new window). */
    void clear() { histCount = 0; }

    /**
     * Moves x (the current values) to the projected start; also sets r = b − A x for it. Does nothing
     * and drops the history when x is not the last remembered solution (e.g. after the global solve
     * at the end of a drag), or when fewer than two solutions are known.
     *
     * @return whether x moved and r is current
     */
    boolean initialGuess(DMatrixSparseCSC a, double[] bu, double[] bv, double[] xu, double[] xv, double[] ru, double[] rv) {
        int n = xu.length;
        if (histCount == 0) return false;
        for (int i = 0; i < n; i++) if (xu[i] != histU[0][i] || xv[i] != histV[0][i]) { histCount = 0; return false; }
        int nd = histCount - 1;
        if (nd == 0) return false;
        TwoColumns.residual(a, bu, bv, xu, xv, ru, rv);
        if (projU == null || projU[0].length != n) { projU = new double[4 * (HISTORY - 1)][n]; projV = new double[4 * (HISTORY - 1)][n]; }
        double[][] du0 = new double[nd][], dv0 = new double[nd][], zu = new double[nd][], zv = new double[nd][];
        for (int k = 0; k < nd; k++) {
            du0[k] = projU[k]; dv0[k] = projV[k]; zu[k] = projU[nd + k]; zv[k] = projV[nd + k];
            for (int i = 0; i < n; i++) { du0[k][i] = histU[k][i] - histU[k + 1][i]; dv0[k][i] = histV[k][i] - histV[k + 1][i]; }
            TwoColumns.multiply(a, du0[k], dv0[k], zu[k], zv[k]);
        }
        project(du0, zu, ru, xu, nd, n);
        project(dv0, zv, rv, xv, nd, n);
        return true;
    }

    /** Pushes a solution into the history. */
    void remember(double[] xu, double[] xv) {
        int n = xu.length;
        if (histU == null || histU[0].length != n) { histU = new double[HISTORY][n]; histV = new double[HISTORY][n]; histCount = 0; }
        double[] lu = histU[HISTORY - 1], lv = histV[HISTORY - 1];
        System.arraycopy(histU, 0, histU, 1, HISTORY - 1);
        System.arraycopy(histV, 0, histV, 1, HISTORY - 1);
        histU[0] = lu; histV[0] = lv;
        System.arraycopy(xu, 0, lu, 0, n);
        System.arraycopy(xv, 0, lv, 0, n);
        histCount = Math.min(HISTORY, histCount + 1);
    }

    /**
     * Minimises |r − Σ c_k z_k| over c by modified Gram–Schmidt on the z_k (z_k = A d_k; a z nearly
     * dependent on the earlier ones is dropped), then x += Σ c_k d_k and r −= Σ c_k z_k (r stays
     * b − A x; the z_k and d_k are overwritten).
     */
    private static void project(double[][] d, double[][] z, double[] r, double[] x, int nd, int n) {
        double[][] q = new double[nd][];
        double[][] dq = new double[nd][];
        for (int k = 0; k < nd; k++) {
            double[] qk = z[k], dk = d[k];
            double z2 = dot(qk, qk, n);
            for (int j = 0; j < k; j++) {
                if (q[j] == null) continue;
                double c = dot(q[j], qk, n);
                for (int i = 0; i < n; i++) { qk[i] -= c * q[j][i]; dk[i] -= c * dq[j][i]; }
            }
            double nrm = Math.sqrt(dot(qk, qk, n));
            if (!(nrm > 1e-6 * Math.sqrt(z2)) || nrm == 0) continue;
            for (int i = 0; i < n; i++) { qk[i] /= nrm; dk[i] /= nrm; }
            q[k] = qk;
            dq[k] = dk;
            double c = dot(qk, r, n);
            for (int i = 0; i < n; i++) { r[i] -= c * qk[i]; x[i] += c * dk[i]; }
        }
    }
}
