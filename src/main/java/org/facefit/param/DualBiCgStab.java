package org.facefit.param;

import static org.facefit.linalg.TwoColumns.dot;

import java.util.Arrays;
import org.ejml.data.DMatrixSparseCSC;
import org.facefit.linalg.TwoColumns;

/**
 * BiCGSTAB (van der Vorst 1992, "Bi-CGSTAB: a fast and smoothly converging variant of Bi-CG") for
 * {@code A [xu xv] = [bu bv]}, preconditioned by an LU of a nearby matrix, for u and v in lockstep
 * (one two-column triangular solve of {@link DualLu} serves both). The drag window's solver
 * ({@link LocalReflattener}): plain defect correction with the drag-start LU stalls once the weights
 * have drifted a few steps from the factored ones, and each stall costs a refactorization (hundreds
 * of ms at 50k vertices); a Krylov method tolerates much larger drift. Keeps its work vectors
 * between calls.
 */
final class DualBiCgStab {
    private double[] hu, hv, pu, pv, vu, vv, su, sv, tu, tv, du, dv;

    /**
     * Iterates from x (in place) with r = b − A x given (and kept current) until the relative
     * residual of the recurrence reaches {@code tolerance} or {@code maxIterations} steps.
     *
     * @return the iterations done
     */
    int iterate(DMatrixSparseCSC a, DualLu m, double[] bu, double[] bv, double[] xu, double[] xv,
                double[] ru, double[] rv, double tolerance, int maxIterations) {
        int n = xu.length;
        work(n);
        System.arraycopy(ru, 0, hu, 0, n);
        System.arraycopy(rv, 0, hv, 0, n);
        double rhoU = 1, rhoV = 1, alU = 1, alV = 1, omU = 1, omV = 1;
        double bn2 = 0;
        for (int r = 0; r < n; r++) bn2 += bu[r] * bu[r] + bv[r] * bv[r];
        double scale = bn2 == 0 ? 1 : 1 / bn2;
        int it = 0;
        while (it < maxIterations) {
            double r1U = dot(hu, ru, n), r1V = dot(hv, rv, n);
            if (r1U == 0 && r1V == 0) break;
            double beU = rhoU == 0 || omU == 0 ? 0 : (r1U / rhoU) * (alU / omU);
            double beV = rhoV == 0 || omV == 0 ? 0 : (r1V / rhoV) * (alV / omV);
            for (int r = 0; r < n; r++) {
                pu[r] = ru[r] + beU * (pu[r] - omU * vu[r]);
                pv[r] = rv[r] + beV * (pv[r] - omV * vv[r]);
            }
            m.solve(pu, pv, du, dv);                  // p̂ = M⁻¹p
            TwoColumns.multiply(a, du, dv, vu, vv);   // v = A p̂
            double hvU = dot(hu, vu, n), hvV = dot(hv, vv, n);
            alU = hvU == 0 ? 0 : r1U / hvU;
            alV = hvV == 0 ? 0 : r1V / hvV;
            for (int r = 0; r < n; r++) {
                xu[r] += alU * du[r];
                xv[r] += alV * dv[r];
                su[r] = ru[r] - alU * vu[r];
                sv[r] = rv[r] - alV * vv[r];
            }
            rhoU = r1U;
            rhoV = r1V;
            it++;
            double s2 = dot(su, su, n) + dot(sv, sv, n);
            if (Math.sqrt(s2 * scale) <= tolerance) {
                System.arraycopy(su, 0, ru, 0, n);
                System.arraycopy(sv, 0, rv, 0, n);
                break;
            }
            m.solve(su, sv, du, dv);                  // ŝ = M⁻¹s
            TwoColumns.multiply(a, du, dv, tu, tv);   // t = A ŝ
            double ttU = dot(tu, tu, n), ttV = dot(tv, tv, n);
            omU = ttU == 0 ? 0 : dot(tu, su, n) / ttU;
            omV = ttV == 0 ? 0 : dot(tv, sv, n) / ttV;
            for (int r = 0; r < n; r++) {
                xu[r] += omU * du[r];
                xv[r] += omV * dv[r];
                ru[r] = su[r] - omU * tu[r];
                rv[r] = sv[r] - omV * tv[r];
            }
            double r2 = dot(ru, ru, n) + dot(rv, rv, n);
            if (Math.sqrt(r2 * scale) <= tolerance) break;
            if (omU == 0 && omV == 0) break; // breakdown: the caller refactors
        }
        return it;
    }

    /** Work vectors of length n, p and v zeroed. */
    private void work(int n) {
        if (hu == null || hu.length != n) {
            hu = new double[n]; hv = new double[n]; pu = new double[n]; pv = new double[n]; vu = new double[n];
            vv = new double[n]; su = new double[n]; sv = new double[n]; tu = new double[n]; tv = new double[n];
            du = new double[n]; dv = new double[n];
        }
        Arrays.fill(pu, 0); Arrays.fill(pv, 0);
        Arrays.fill(vu, 0); Arrays.fill(vv, 0);
    }
}
