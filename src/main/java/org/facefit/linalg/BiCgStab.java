package org.facefit.linalg;

/**
 * Right-preconditioned BiCGSTAB (van der Vorst 1992; Saad, "Iterative Methods for Sparse Linear
 * Systems", 2nd ed., Algorithm 7.7 with right preconditioning): two preconditioner applications and
 * two products with A per iteration and no growing basis, for the non-symmetric systems of
 * {@link MultigridSolver}. The recurrence's residual is checked against the true one at the end;
 * the iteration restarts from the true residual if they differ. One workspace per thread.
 */
final class BiCgStab {
    private final int n;
    private final double[] r, rh, p, v, ph, s, sh, t;
    private double lastResidual;

    BiCgStab(int n) {
        this.n = n;
        r = new double[n];
        rh = new double[n];
        p = new double[n];
        v = new double[n];
        ph = new double[n];
        s = new double[n];
        sh = new double[n];
        t = new double[n];
    }

    /**
     * Iterates on {@code A x = b} from x (in place) until {@code ‖b − A x‖ ≤ tolerance·‖b‖} (the
     * true residual) or {@code maxIterations} iterations (each two preconditioned products).
     *
     * @return the iterations done
     */
    int solve(CsrMatrix a, SmoothedAggregation.Cycle pre, double[] b, double[] x, double tolerance, int maxIterations) {
        double bn = Math.sqrt(dot(b, b));
        if (bn == 0) {
            java.util.Arrays.fill(x, 0);
            lastResidual = 0;
            return 0;
        }
        double goal = tolerance * bn;
        int it = 0;
        while (true) {
            a.residual(b, x, r);
            double rn = Math.sqrt(dot(r, r));
            lastResidual = rn / bn;
            if (rn <= goal || it >= maxIterations) return it;
            System.arraycopy(r, 0, rh, 0, n);
            java.util.Arrays.fill(p, 0);
            java.util.Arrays.fill(v, 0);
            double rho = 1, alpha = 1, omega = 1;
            while (it < maxIterations) {
                double rho1 = dot(rh, r);
                if (rho1 == 0 || omega == 0) break;
                double beta = (rho1 / rho) * (alpha / omega);
                rho = rho1;
                for (int i = 0; i < n; i++) p[i] = r[i] + beta * (p[i] - omega * v[i]);
                pre.apply(p, ph);
                a.multiply(ph, v);
                double rv = dot(rh, v);
                if (rv == 0) break;
                alpha = rho1 / rv;
                for (int i = 0; i < n; i++) s[i] = r[i] - alpha * v[i];
                it++;
                if (Math.sqrt(dot(s, s)) <= goal) {
                    for (int i = 0; i < n; i++) x[i] += alpha * ph[i];
                    break;
                }
                pre.apply(s, sh);
                a.multiply(sh, t);
                double tt = dot(t, t);
                omega = tt == 0 ? 0 : dot(t, s) / tt;
                double rr = 0;
                for (int i = 0; i < n; i++) {
                    x[i] += alpha * ph[i] + omega * sh[i];
                    double ri = s[i] - omega * t[i];
                    r[i] = ri;
                    rr += ri * ri;
                }
                if (Math.sqrt(rr) <= goal) break;
            }
        }
    }

    /** The true relative residual at the end of the last {@link #solve}. */
    double lastResidual() { return lastResidual; }

    private double dot(double[] a, double[] b) {
        double sum = 0;
        for (int i = 0; i < n; i++) sum += a[i] * b[i];
        return sum;
    }
}
